// Everything a step reads and writes, in one place: the grains, the boundaries, the laws,
// the neighbour list, the active sets, and what the threads report. World owns one and
// offers the public API; the stages of the step (sim/stage_*.hpp) and the runner that
// executes them (sim/step_runner.hpp) work on it (docs/physics.md, "The step, in order").
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/active_sets.hpp"
#include "sim/basal_friction.hpp"
#include "sim/contact_lanes.hpp"
#include "sim/contact_law.hpp"
#include "sim/model/frame.hpp"
#include "sim/grain_store.hpp"
#include "sim/scene/intruder_path.hpp"
#include "sim/neighbour_list.hpp"
#include "sim/parallel/work_split.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// Why a step could not be trusted (docs/cli.md, section 2): the first offending body,
// lowest index first.
struct BlowUp {
  bool detected = false;
  std::string what;  // "non-finite velocity", "overlap ..."
  std::int64_t body = -1;
  std::int64_t other = 0;   // an overlap's other body: a grain, the intruder (its body index) or a wall id
  bool non_finite = false;  // a non-finite position or velocity, not an overlap
};

// Keeps the lowest-index offender, so the report does not depend on the thread count.
inline void note_blow_up(BlowUp& b, std::string what, std::int64_t body, std::int64_t other, bool non_finite = false) {
  if (b.detected && b.body <= body) return;
  b.detected = true;
  b.what = std::move(what);
  b.body = body;
  b.other = other;
  b.non_finite = non_finite;
}

// How many threads a world's step may use. A loop of fewer than `parallel_min` items, and a
// block of steps with fewer awake grains, runs on one thread: a parallel region with its
// barriers costs more than a few thousand items of work (at 256 or 1,024, two threads are
// slower than one on the sleeping base case; docs/performance.md, section 6). Results are
// the same for any setting; tests lower `parallel_min` to run the parallel paths on small
// scenes.
struct Threading {
  int threads = 1;
  std::int64_t parallel_min = 4096;
  // Threads for n items. Every parallel loop gives each of its threads a range, so the team
  // must have exactly that many: with OpenMP's dynamic adjustment on (OMP_DYNAMIC=true) it
  // could get fewer, so the loops run on one thread.
  int for_items(std::int64_t n) const {
    return n >= parallel_min && threads > 1 && !omp_get_dynamic() ? std::min(threads, omp_get_thread_limit()) : 1;
  }
};

// What each thread of a parallel loop reports, on cache lines of its own: a line that two
// cores write in turn crosses between them each time (0.07-0.27 us on the benchmark
// machine).
struct alignas(64) ThreadSlot {
  std::vector<ContactEvent> events;  // the pair loop's events, in pair order
  BlowUp blow;
  std::vector<ContactEvent> boundary_events;  // the boundary loop's, in pair order
  BlowUp boundary_blow;
  double max_disp2 = 0.0;  // largest grain displacement^2 of the thread's kick range
  std::int64_t bad = 0;    // lowest non-finite grain of the thread's finish range
  std::int64_t woke = 0;   // sleepers woken in the thread's finish range
  std::int64_t contacts = 0;  // contacts the thread's pair ranges evaluated in the last block
  // Empties the pair outputs, writing only what is not empty already: then in a step
  // without events the lines that the other threads read stay in every cache.
  void clear_pair_output() {
    if (!events.empty()) events.clear();
    if (blow.detected) blow.detected = false;
    if (!boundary_events.empty()) boundary_events.clear();
    if (boundary_blow.detected) boundary_blow.detected = false;
  }
};

// The work of the steps, summed over them: grains the finish took (awake grains and the
// sleepers they touch, or every grain), candidate grain pairs the pair loop tested, and
// touching grain pairs the contact law evaluated. A statistic of this process, not state
// (a resumed run counts afresh), as WorldState::walked_steps.
struct StepWork {
  std::int64_t steps = 0;
  std::int64_t grains_finished = 0;
  std::int64_t pairs_tested = 0;
  std::int64_t contacts_evaluated = 0;
  StepWork& operator+=(const StepWork& o) {
    steps += o.steps;
    grains_finished += o.grains_finished;
    pairs_tested += o.pairs_tested;
    contacts_evaluated += o.contacts_evaluated;
    return *this;
  }
  friend StepWork operator-(StepWork a, const StepWork& b) {
    a.steps -= b.steps;
    a.grains_finished -= b.grains_finished;
    a.pairs_tested -= b.pairs_tested;
    a.contacts_evaluated -= b.contacts_evaluated;
    return a;
  }
};

// What a step left: its time, the drag on the intruder, and where its events end.
struct StepRecord {
  double time;
  double drag_x, drag_y;
  std::size_t events_end;
};

struct WorldState {
  double dt = 0.0;
  std::int64_t step = 0;
  GrainStore grains;
  WallBox walls;
  IntruderState intruder;
  double intruder_mass = 0.0;
  IntruderPath intruder_path;
  bool intruder_moving = false;
  // A spring- or force-driven intruder (docs/physics.md, section 1): its motion along the
  // path (position from start, velocity and acceleration, velocity Verlet as the grains'),
  // guided along the line; its floor friction (mu_iw, static and dynamic alike) by the
  // "coulomb" rule. `at_end`: it reached `end`, where it stays.
  IntruderDrive drive = IntruderDrive::kSpeed;
  double spring_stiffness = 0.0, drive_constant_force = 0.0;  // N/m, N
  BasalLaw intruder_floor;
  double along = 0.0, along_v = 0.0, along_a = 0.0;  // m, m/s, m/s^2
  bool at_end = false;
  double along_before = 0.0, along_v_before = 0.0;  // before the last kick (a blow-up takes a step back)
  // The force the drive exerted along the path at the last evaluation, N: the spring's, the
  // constant force, or under "speed" what holds the intruder to V0 against the grains and
  // its floor friction.
  double drive_force = 0.0;
  PairLaw grain_grain, grain_wall, grain_intruder;
  BasalLaw basal;
  double max_overlap = 0.2;
  Scene::Speed speed;
  Threading threading;
  std::int64_t sleep_delay_steps = 1;
  // Sleep decisions are taken every this many steps (on a recorded step, so the forces
  // frozen with a sleeping pair are the ones its records show).
  std::int64_t sleep_check_every = 128;
  NeighbourList neighbours;
  // Contacts per grain (grain pairs and boundaries), counted afresh at every neighbour build
  // and kept up where contacts are made and broken: a grain without any has zero contact
  // force, and its gather is skipped (exact: every force slot of a pair that does not touch
  // is zero).
  std::vector<std::uint32_t> contacts;
  ActiveSets sets;
  std::int64_t awake_grain_steps = 0;
  std::int64_t wakes = 0;
  // Steps whose loops ran over every grain while some slept (step_runner.cpp,
  // walk_every_grain): a statistic of this process, not state (a resumed run counts afresh).
  std::int64_t walked_steps = 0;
  StepWork work;
  // False in the first force evaluation: forces from the shear history as it is, not advanced.
  bool update_history = true;
  double drag_x = 0.0, drag_y = 0.0;
  std::vector<ContactEvent> events;
  std::vector<StepRecord> step_records;
  std::vector<ThreadSlot> slots;
  std::vector<ContactLanes> lanes;  // the pair loop's contact lanes, one block per thread
  // How the grain loops (kick and finish: the same ranges, so each core keeps its grains
  // in its cache) and the pair loop are split among threads, following their speed.
  WorkSplit grain_split, pair_split;
  BlowUp blow_up;
  std::vector<double> applied_fx, applied_fy;  // World::apply_force; empty when none was applied

  double time() const { return static_cast<double>(step) * dt; }

  // Calls v(name, member) for everything that carries over from one block of steps to the
  // next, in a fixed order, with v.enter(group) / v.leave() around each part: what a
  // checkpoint stores and restores (sim/run_state.hpp), so that a resumed run continues to
  // the last bit. The laws, the walls, the intruder's path and the threading are set from
  // the scene; events, step records, thread slots, lanes and splits are scratch of a block.
  template <class V>
  void visit_state(V& v) {
    v("dt", dt);
    v("step", step);
    v("intruder_moving", intruder_moving);
    v("intruder_x", intruder.x);
    v("intruder_y", intruder.y);
    v("intruder_vx", intruder.vx);
    v("intruder_vy", intruder.vy);
    v("along", along);
    v("along_v", along_v);
    v("along_a", along_a);
    v("at_end", at_end);
    v("along_before", along_before);
    v("along_v_before", along_v_before);
    v("drive_force", drive_force);
    v("contacts", contacts);
    v("awake_grain_steps", awake_grain_steps);
    v("wakes", wakes);
    v("update_history", update_history);
    v("drag_x", drag_x);
    v("drag_y", drag_y);
    v("applied_fx", applied_fx);
    v("applied_fy", applied_fy);
    v.enter("grains");
    grains.visit_state(v);
    v.leave();
    v.enter("neighbours");
    neighbours.visit_state(v);
    v.leave();
    v.enter("sets");
    sets.visit_state(v);
    v.leave();
  }
  bool all_awake() const { return sets.all_awake(grains.size()); }
  // Slots and lanes for `threads` threads.
  void reserve_thread_slots(int threads) {
    if (slots.size() < static_cast<std::size_t>(threads)) {
      slots.resize(static_cast<std::size_t>(threads));
      lanes.resize(static_cast<std::size_t>(threads));
    }
  }
  bool driven() const { return drive != IntruderDrive::kSpeed; }
  // Puts the intruder where it is at time(): at its start until it moves, then along its
  // path at V0 ("speed"), or where its own motion took it (a driven intruder).
  void update_intruder() {
    if (!intruder.present) return;
    if (driven()) {
      intruder.x = intruder_path.start_x + along * intruder_path.dir_x;
      intruder.y = intruder_path.start_y + along * intruder_path.dir_y;
      intruder.vx = along_v * intruder_path.dir_x;
      intruder.vy = along_v * intruder_path.dir_y;
      return;
    }
    const IntruderPath::State p = intruder_path.at(intruder_moving ? time() : 0.0);
    const bool moving = intruder_moving && p.moving;
    intruder.vx = moving ? intruder_path.speed * intruder_path.dir_x : 0.0;
    intruder.vy = moving ? intruder_path.speed * intruder_path.dir_y : 0.0;
    intruder.x = p.x;
    intruder.y = p.y;
  }
  // The first half of a step for the intruder, after the clock has moved on: a driven one
  // is kicked by half a step and drifts; then update_intruder().
  void kick_drift_intruder() {
    if (driven() && intruder.present && intruder_moving && !at_end) {
      along_before = along;
      along_v_before = along_v;
      along_v += 0.5 * dt * along_a;
      along += dt * along_v;
      if (along >= intruder_path.travel) {  // the end of its guide
        along = intruder_path.travel;
        along_v = along_a = 0.0;
        at_end = true;
      }
    }
    update_intruder();
  }
  // Takes back the last kick_drift_intruder() (with the step it belonged to).
  void undo_kick_drift_intruder() {
    if (driven() && intruder.present && intruder_moving) {
      along = along_before;
      along_v = along_v_before;
      at_end = along < intruder_path.travel ? false : at_end;
    }
    update_intruder();
  }
  // The end of a step for the intruder, once the drag of the step is known: the drive's
  // force, and for a driven intruder the floor friction, its acceleration and the second
  // half kick (`h` = dt/2; 0 in the first evaluation).
  void finish_intruder(double h) {
    if (!intruder.present) return;
    const double ex = intruder_path.dir_x, ey = intruder_path.dir_y;
    const double from_grains = drag_x * ex + drag_y * ey;  // the grains' force along the path
    if (!driven()) {
      const bool moving = intruder.vx != 0.0 || intruder.vy != 0.0;
      drive_force = -from_grains + (moving ? intruder_floor.dynamic_force * intruder_mass : 0.0);
      return;
    }
    drive_force = drive == IntruderDrive::kSpring
                      ? spring_stiffness * ((intruder_moving ? intruder_path.speed * time() : 0.0) - along)
                      : drive_constant_force;
    if (!intruder_moving || at_end) {
      along_v = along_a = 0.0;
      update_intruder();
      return;
    }
    const BasalOutcome o = apply_basal(intruder_floor, intruder_mass, along_v, 0.0, from_grains + drive_force, 0.0);
    if (o.held) {
      along_v = along_a = 0.0;
    } else {
      along_a = o.fx / intruder_mass;
      along_v += h * along_a;
    }
    update_intruder();
  }
};

}  // namespace chainscope::sim
