// A run to continue from its last checkpoint (docs/run_file.md, section 6), for
// `simulate --resume` and `sweep`: the `.part` a run left and the state file beside it,
// checked to belong together and to be resumable.
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>

#include "sim/io/run_reader.hpp"
#include "sim/run_state.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

class ResumableRun {
 public:
  // Throws InputError naming why the run cannot be resumed (docs/errors.md, section 5.6):
  // not a `.part`, finished, failed with a blow-up, no checkpoint, another run's or another
  // version's checkpoint.
  explicit ResumableRun(const std::filesystem::path& part);

  // The run's scene as stored in the `.part` (grains.file cleared: the grains are in the state).
  const sim::Scene& scene() const { return source_.scene(); }
  const std::filesystem::path& run_file() const { return run_file_; }
  const sim::RunCheckpoint& checkpoint() const { return state_->checkpoint(); }
  // The last step done at the checkpoint.
  std::int64_t step() const { return checkpoint().progress.next_step - 1; }

  // The writer that continues the `.part` (locks it: InputError if another writer holds it).
  std::unique_ptr<sim::RunWriter> writer(const sim::RunWriterOptions& options) const;
  // The simulation at the checkpoint, on `threads` threads (results do not depend on it).
  std::unique_ptr<sim::Simulation> simulation(int threads) const;

 private:
  std::filesystem::path part_, run_file_;
  sim::RunReader source_;
  std::unique_ptr<sim::RunStateFile> state_;
};

}  // namespace chainscope::apps
