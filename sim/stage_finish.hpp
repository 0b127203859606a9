// Stage 6 of the step (docs/physics.md, "The step, in order"; sections 4 and 6): each grain
// gathers its contact force and torque in a fixed order, a sleeper next to awake grains
// tests its wake-up, the basal rule sets the total force, the second half kick, and the
// stillness test of sleeping.
#pragma once
#include <cstdint>

#include "sim/world_state.hpp"

namespace chainscope::sim {

// Items [begin, end) of the loop over every grain (All; sleepers among them are passed
// over) or over the active list, walked as
// WorkSplit::walk says for thread `tid` of `threads`; `h` is the half step (0 in the first
// force evaluation). Returns the lowest grain with a non-finite state (or the largest
// int64); adds the sleepers that woke to `woke`.
template <bool All>
std::int64_t finish_range(WorldState& s, int tid, int threads, std::int64_t begin, std::int64_t end, double h,
                          std::int64_t& woke);

}  // namespace chainscope::sim
