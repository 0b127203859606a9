// The one runner of the step (docs/physics.md, "The step, in order"): it executes the stages
// of sim/stage_*.hpp in order, for a block of steps, on one thread or inside one parallel
// region whose threads meet at spinning barriers between the stages. The stages and their
// arithmetic are the same for any thread count; the threads only split each stage's loop
// into contiguous ranges whose outputs are gathered in thread order, so results never
// depend on the thread count.
#pragma once
#include <cstdint>

#include "sim/world_state.hpp"

namespace chainscope::sim {

// `steps` velocity-Verlet steps, the last one recorded when `record_last`. Blocks of steps
// end at each sleep check (every sleep_check_every steps, a recorded step), where still
// grains fall asleep. Returns the steps done; s.step_records holds one entry per step done.
// Stops after a step that detects a blow-up (a first one: a world that had one steps on).
// On several threads with every grain awake, the finish of a step and the first half kick
// of the next run back to back, so after a non-finite grain the grains have also taken the
// next step's first half kick (s.step and s.time() are those of the step that blew up).
std::int64_t advance_steps(WorldState& s, std::int64_t steps, bool record_last);

// The first force evaluation of a world (as LAMMPS' setup): the forces of the state as it
// is, the shear history not advanced, the basal rule applied, no kick.
void evaluate_first_forces(WorldState& s, bool record);

}  // namespace chainscope::sim
