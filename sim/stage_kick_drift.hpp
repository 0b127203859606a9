// Stage 1 of the step (docs/physics.md, "The step, in order"): the first half kick and the
// drift of the awake grains, v += dt/2 F/m, omega += dt/2 tau/I, x += dt v, angle += dt omega.
#pragma once
#include <cstdint>

#include "sim/world_state.hpp"

namespace chainscope::sim {

// Items [begin, end) of the loop over every grain (`all`) or over the awake list, walked as
// WorkSplit::walk says for thread `tid` of `threads`. Returns the largest squared
// displacement since the last neighbour build among them.
double kick_drift_range(WorldState& s, bool all, int tid, int threads, std::int64_t begin, std::int64_t end);
// Sleeping free spinners turn on: the same update as an awake held grain with no torque.
void turn_spinners(WorldState& s);

}  // namespace chainscope::sim
