// One run of a sweep in its folder DIR/<case>/seed-<k> (docs/sweep.md): the simulation with
// the drag, fabric and chain reports in-situ (the files `simulate --analyze` writes there),
// then metrics.csv, written last: a run is finished once its metrics.csv is there. A run
// that was killed is resumed from its last checkpoint when it has one.
#pragma once
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "apps/run_metrics.hpp"
#include "apps/sweep_plan.hpp"

namespace chainscope::apps {

// True if the run in `folder` finished. Throws InputError if the folder holds a run of
// another scene (the sweep file changed under it), naming the folder.
bool sweep_run_finished(const std::filesystem::path& folder, const std::string& scene_toml);

// True if `folder` holds a killed attempt of the run to continue: run.h5.part with its
// checkpoint run.h5.state (docs/run_file.md, section 6), of this scene.
bool resumable_attempt(const std::filesystem::path& folder, const std::string& scene_toml);
// Before a resume: removes what the killed attempt's in-situ reports left (they are made
// again from the finished run file), keeping the scene, the `.part` and its checkpoint.
void clear_for_resume(const std::filesystem::path& folder);
// Readies the folder of a run that starts from scratch: empty, created.
void prepare_run_folder(const std::filesystem::path& folder);

// Runs `run` of `plan` under `root` as rank `rank`. Never throws: a run that fails leaves
// failed.txt with the message in its folder. Returns "" when the run finished, else the
// message.
std::string run_sweep_run(const SweepPlan& plan, const SweepRun& run, const std::filesystem::path& root, int rank);

// The metrics of a finished run by name (named_metrics' order), from its metrics.csv.
// InputError naming the file if it cannot be read or lacks one.
std::vector<std::pair<std::string, Measured>> read_metrics_file(const std::filesystem::path& folder);

}  // namespace chainscope::apps
