// Checkpoints of a run (docs/run_file.md, section 6): the state file `RUN.h5.state` beside
// the `.part`, rewritten as the run goes, from which `chainscope simulate --resume`
// continues a run that was killed, stopped or failed for disk space so that its datasets
// end as an uninterrupted run's. It holds the world's state (WorldState::visit_state), the
// run loop's progress (RunProgress) and the rows of each run-file series at that moment,
// with what names the run it belongs to (its run id and scene).
#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sim/io/grain_file.hpp"
#include "sim/run_progress.hpp"
#include "sim/io/run_writer.hpp"
#include "sim/world.hpp"

namespace chainscope::sim {

struct RunCheckpoint {
  std::string run_id;      // the run file's root attribute run_id
  std::string scene_toml;  // the run's resolved scene
  std::string chainscope_version;
  RunProgress progress;
  RunFileRows rows;  // rows of each run-file series that belong to the state
};

// `RUN.h5` -> `RUN.h5.state`.
std::filesystem::path run_state_path(const std::filesystem::path& run_file);
// `RUN.h5.part` -> `RUN.h5`, the run file an unfinished run becomes; empty for a name that
// does not end in ".part".
std::filesystem::path run_file_of_part(const std::filesystem::path& part);

// Writes the checkpoint and the world's state to `<path>.tmp`, then renames it over `path`,
// so that the file is always a whole checkpoint. Throws RuntimeFailure naming the file.
void write_run_state(const std::filesystem::path& path, const RunCheckpoint& checkpoint, World& world);

class RunStateFile {
 public:
  // Opens and reads the checkpoint; InputError naming the file if it is missing, not a
  // state file, or of another version.
  explicit RunStateFile(const std::filesystem::path& path);
  ~RunStateFile();
  RunStateFile(const RunStateFile&) = delete;
  RunStateFile& operator=(const RunStateFile&) = delete;

  const RunCheckpoint& checkpoint() const;
  // The grains' positions and radii, to build the World that restore() fills.
  std::vector<GrainInit> grains() const;
  // Puts the stored state into `world`; InputError if the file does not fit it.
  void restore(World& world) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chainscope::sim
