// Stage 3 of the step (docs/physics.md, "The step, in order"): neighbour upkeep. The Verlet
// list is rebuilt when some grain or the intruder has moved more than half the skin since
// the last build (or on every step with speed.skin_rebuild = false); the contact counts and
// the active sets follow it.
#pragma once

#include "sim/world_state.hpp"

namespace chainscope::sim {

// Whether a rebuild is due before this step's forces, from the intruder's motion and the
// rule; the grains' own displacement (the kick's largest, m^2) is added by the caller with
// NeighbourList::moved_too_far, once every thread's kick is known.
inline bool neighbour_rebuild_due(const WorldState& s) {
  return !s.speed.skin_rebuild || s.neighbours.needs_rebuild(s.grains, s.intruder, 0.0);
}
// Rebuilds the list, counts each grain's contacts afresh and rebuilds the active sets.
void rebuild_neighbours(WorldState& s);
// Contacts per grain from the touching flags of the list.
void count_contacts(WorldState& s);

}  // namespace chainscope::sim
