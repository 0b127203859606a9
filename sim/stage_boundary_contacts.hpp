// Stage 5 of the step (docs/physics.md, "The step, in order"; section 5): the contact forces
// of the grains against the four walls and the intruder, their events and the overlap
// check; then the drag on the intruder.
#pragma once
#include <cstddef>

#include "sim/world_state.hpp"

namespace chainscope::sim {

// Boundary pairs [begin, end) of their loop (every pair when `all`, else the active list);
// events and blow-ups go to `slot` (boundary_events, boundary_blow).
void boundary_contacts_range(WorldState& s, bool all, std::size_t begin, std::size_t end, bool record, ThreadSlot& slot);
// Boundary pairs of the loop: every pair, or the active ones.
inline std::size_t boundary_count(const WorldState& s, bool all) {
  return all ? s.neighbours.boundary().size() : s.sets.active_boundary().size();
}
// The drag F_D = minus the sum of the intruder contacts' forces on the grains, summed in
// pair order, so it does not depend on how the loop was split (every pair when `all`, else
// the active ones, which hold every intruder pair in the same order).
void sum_drag(WorldState& s, bool all);

}  // namespace chainscope::sim
