// The checkpoints of a run in `RUN.h5.state` (sim/run_state.hpp; docs/run_file.md,
// section 6), for `simulate` and `sweep`: given to Simulation::checkpoint_every, each call
// writes what waits in the run writer and stores the state. One that cannot be written is
// said once on stderr: the run goes on, and a resume starts from the one before.
#pragma once
#include <filesystem>

#include "sim/io/run_writer.hpp"
#include "sim/simulation.hpp"

namespace chainscope::apps {

class RunCheckpoints {
 public:
  RunCheckpoints(sim::RunWriter& writer, sim::Simulation& simulation);
  // Calls from `simulation` every scene.output.checkpoint_interval of wall time.
  void attach(double interval);
  void operator()(const sim::RunProgress& progress);
  // The state file; removed once the run is whole.
  const std::filesystem::path& path() const { return path_; }
  void remove() const;

 private:
  sim::RunWriter& writer_;
  sim::Simulation& simulation_;
  std::filesystem::path path_;
  bool warned_ = false;
};

}  // namespace chainscope::apps
