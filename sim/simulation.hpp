// A whole run (docs/scene.md, section 5; docs/run_file.md; docs/cli.md, section 2): builds
// the grains (grain file, or packing + relaxation with the intruder at rest), then steps
// from time 0 to the end, publishing frames, drag samples and contact events to an
// EventSink on their schedule, and stops with RuntimeFailure on numerical blow-up (frames
// already delivered stay valid).
#pragma once
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "sim/model/event_sink.hpp"
#include "sim/packing.hpp"
#include "sim/run_progress.hpp"
#include "sim/stop_request.hpp"
#include "sim/world.hpp"

namespace chainscope::sim {

struct ProgressInfo {
  const char* phase;     // "packing", "relaxing", "running"
  double sim_time;       // s
  double sim_end;        // s
  std::int64_t steps;    // done in this phase
  double steps_per_second;
  double eta_seconds;    // wall time left, s (negative if unknown)
};
using ProgressFn = std::function<void(const ProgressInfo&)>;
// Stores a checkpoint (sim/run_state.hpp) of the run at `progress`, between two blocks of steps.
using CheckpointFn = std::function<void(const RunProgress& progress)>;

struct RunSummary {
  std::int64_t steps = 0;
  std::size_t grains = 0;
  std::size_t frames = 0;
  double wall_seconds = 0.0;         // stepping only (not packing or relaxation)
  double ns_per_grain_step = 0.0;
  double mean_drag = 0.0;            // time mean of |F_D| over the drag samples, N
  std::int64_t neighbour_builds = 0;
  double mean_held_fraction = 0.0;   // grains held by static friction, averaged over frames
  double awake_fraction = 1.0;       // integrated grain-steps over all grain-steps (1 without sleeping)
  std::int64_t wakes = 0;            // sleepers woken
  std::int64_t walked_steps = 0;     // steps whose loops ran over every grain while some slept (this process)
  StepWork work;                     // the work of this process's steps (World::work)
  // speed.frame_skip = false: frames built on steps no frame was due, and dropped, and the
  // contacts they held
  std::int64_t idle_frames = 0;
  std::size_t idle_frame_contacts = 0;
  std::size_t memory_bytes = 0;      // simulator state at the end (grains, pairs, lists)
};

struct PrepareSummary {
  bool packed = false;
  PackingReport packing;
  double packing_seconds = 0.0;
  double relax_time = 0.0;  // simulated, s
  std::int64_t relax_steps = 0;
  double relax_seconds = 0.0;
  bool at_rest = false;
};

class Simulation {
 public:
  // `threads` <= 0: OMP_NUM_THREADS if set, else every processor; `parallel_min`: see Threading (tests lower it to run the
  // parallel paths on small scenes). Throws InputError for scenes that cannot run.
  Simulation(const Scene& scene, std::string scene_toml, int threads,
             std::int64_t parallel_min = Threading{}.parallel_min);

  // Grains from grains.file, or a packing relaxed with basal friction for at most
  // run.relax_time (it stops once every grain is at rest).
  PrepareSummary prepare(const ProgressFn& progress = {});
  // The run info for the sink (valid after prepare).
  const RunInfo& info() const { return info_; }
  std::int64_t total_steps() const { return total_steps_; }
  double rayleigh_time() const { return rayleigh_time_; }
  // Instead of prepare(), for a run resumed from a checkpoint (docs/run_file.md, section 6):
  // a world of `grains` (positions and radii) at time step `dt`, then `restore` puts the
  // checkpoint's state into it; run() goes on from `progress`. The run info keeps the
  // creation time and run id of `run`, the run being resumed.
  void resume(const std::vector<GrainInit>& grains, double dt, const RunInfo& run,
              const std::function<void(World&)>& restore, const RunProgress& progress);
  // Steps from time 0 (or from where resume() left the run) to the end. Throws
  // RuntimeFailure on blow-up after delivering what was complete.
  RunSummary run(EventSink& sink, const ProgressFn& progress = {});
  // Calls `fn` between blocks of steps once `interval` seconds of wall time have passed
  // since the run began or the last call (0: between any two blocks), and before a
  // requested stop ends the run. Only reads the state: results do not depend on it.
  void checkpoint_every(double interval, CheckpointFn fn) {
    checkpoint_interval_ = interval;
    checkpoint_ = std::move(fn);
  }

  // Checked between blocks of steps (at most 1024 apart), during relaxation and while
  // packing: once requested, prepare() and run() throw Stopped after delivering every step
  // done (a run file then holds every frame up to that step).
  void stop_on(const StopRequest* stop) { stop_ = stop; }

  World& world() { return *world_; }
  const Scene& scene() const { return scene_; }
  int threads() const { return threads_; }
  // Frames the run will write: one every frame_interval (at least every step), the first
  // at t = 0.
  std::int64_t planned_frames() const { return total_steps_ / frame_every_ + 1; }

 private:
  // The run's steps, the relaxation's (`packed` scenes) and those between records, from
  // dt; InputError when the run or the relaxation is too long to count (sim/step_count.hpp).
  void plan_steps(bool packed);
  // The run info for the sink, of the world just built.
  void fill_info(const std::string& created, const std::string& run_id);
  // InputError naming grains.packing_fraction if the packing cannot start a run.
  void check_packing(const std::vector<GrainInit>& grains) const;
  // Throws Stopped if a stop was requested; `phase` names the preparation phase, empty
  // while running (then `step` is the last step done).
  void stop_if_asked(std::string_view phase, std::int64_t step) const;
  [[noreturn]] void fail_blow_up();

  Scene scene_;
  std::string scene_toml_;
  int threads_;
  std::int64_t parallel_min_;
  double dt_ = 0.0;
  double rayleigh_time_ = 0.0;
  std::int64_t total_steps_ = 0;
  std::int64_t relax_steps_ = 0;
  std::int64_t frame_every_ = 1, drag_every_ = 1;
  std::unique_ptr<World> world_;
  RunInfo info_;
  const StopRequest* stop_ = nullptr;
  RunProgress start_;  // where run() begins
  bool resumed_ = false;
  double checkpoint_interval_ = 0.0;
  CheckpointFn checkpoint_;
};

}  // namespace chainscope::sim
