// The simulated cell: grains, four walls, the kinematic intruder, and the velocity-Verlet
// step (as LIGGGHTS `nve/sphere`; docs/physics.md, "The step, in order" and section 6) with
// the basal rule applied at the velocity update. World holds the state (sim/world_state.hpp)
// and offers the API; the step's stages are sim/stage_*.hpp, run by sim/step_runner.hpp.
// Threads never change results: forces are written per contact, then gathered per grain in
// a fixed order.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/model/frame.hpp"
#include "sim/io/grain_file.hpp"
#include "sim/scene/scene.hpp"
#include "sim/world_state.hpp"

namespace chainscope::sim {

class World {
 public:
  // Checks the grains against the cell (InputError naming the grain) and sets up the bodies.
  World(const Scene& scene, const std::vector<GrainInit>& grains, double dt);

  // The threads the step may use (one by default); results are the same for any setting.
  void set_threading(const Threading& t) { s_.threading = t; }
  const Threading& threading() const { return s_.threading; }

  // Intruder at rest at its start (relaxation) or moving from start to end at V0.
  void set_intruder_moving(bool moving) {
    s_.intruder_moving = moving;
    s_.sets.mark_dirty();
    s_.update_intruder();
    // A driven intruder's acceleration from the forces of the last evaluation.
    s_.finish_intruder(0.0);
  }
  // Restart the clock: time 0, step 0 (the end of relaxation).
  void reset_clock() {
    s_.step = 0;
    s_.update_intruder();
  }

  // First force evaluation (applies the basal rule, no kick); call once before step().
  void initialize(bool record = true);
  // One velocity-Verlet step. `record`: keep per-contact forces for make_frame().
  void step(bool record) { advance(1, record); }
  // `steps` velocity-Verlet steps, the last one recorded when `record_last`: the same
  // results as as many calls of step() (sim/step_runner.hpp says how blocks of steps run
  // and what a blow-up leaves). Returns the steps done, and step_records() holds one entry
  // per step done.
  std::int64_t advance(std::int64_t steps, bool record_last);
  using StepRecord = sim::StepRecord;
  const std::vector<StepRecord>& step_records() const { return s_.step_records; }

  double time() const { return s_.time(); }
  std::int64_t step_index() const { return s_.step; }
  double dt() const { return s_.dt; }
  const BlowUp& blow_up() const { return s_.blow_up; }

  // The current state as stored in the run file (forces of the last recorded evaluation).
  Frame make_frame(std::size_t index) const;
  // Resultant force of the grains on the intruder at the last evaluation, N.
  double drag_x() const { return s_.drag_x; }
  double drag_y() const { return s_.drag_y; }

  // Contact events since the last clear, in a fixed order.
  const std::vector<ContactEvent>& events() const { return s_.events; }
  void clear_events() { s_.events.clear(); }

  // True when every awake grain is below v' (held by static friction, or stopped) and none
  // turns faster than `max_speed` (|omega| r, m/s) or, under "stop" and "creep", creeps
  // faster on average (|F_c| creep_time / m).
  bool at_rest(double max_speed) const;
  // A constant in-plane force on a grain (N), added to its contact force F_c on every step
  // from now on (for probes and tests: a grain pushed by a known force).
  void apply_force(std::size_t grain, double fx, double fy);

  const GrainStore& grains() const { return s_.grains; }
  GrainStore& grains() { return s_.grains; }
  const WallBox& walls() const { return s_.walls; }
  const IntruderState& intruder() const { return s_.intruder; }
  const NeighbourList& neighbours() const { return s_.neighbours; }
  Bodies bodies() const;
  std::size_t memory_bytes() const;
  double kinetic_energy() const;  // translational + rotational of the grains, J
  std::size_t contact_count() const;
  std::size_t held_count() const;
  // Sleeping (docs/performance.md, section 1.1): grains asleep now, and grain-steps
  // integrated since the start (awake grains summed over steps), for the awake fraction of
  // a run.
  std::size_t asleep_count() const;
  std::int64_t awake_grain_steps() const { return s_.awake_grain_steps; }
  std::int64_t wake_count() const { return s_.wakes; }
  std::int64_t walked_steps() const { return s_.walked_steps; }
  const StepWork& work() const { return s_.work; }  // what the steps of this process did

  // Wakes a sleeping grain (before its state is changed from outside, e.g. by a test).
  void wake(std::size_t grain);

  // Everything that carries over between blocks of steps, for checkpoints
  // (WorldState::visit_state, sim/run_state.hpp).
  template <class V>
  void visit_state(V& v) {
    s_.visit_state(v);
  }

  // The laws in force (for tests and reports).
  const PairLaw& grain_grain_law() const { return s_.grain_grain; }
  const PairLaw& grain_wall_law() const { return s_.grain_wall; }
  const PairLaw& grain_intruder_law() const { return s_.grain_intruder; }
  const BasalLaw& basal_law() const { return s_.basal; }
  double intruder_mass() const { return s_.intruder_mass; }

 private:
  WorldState s_;
};

}  // namespace chainscope::sim
