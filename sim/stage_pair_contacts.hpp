// Stage 4 of the step (docs/physics.md, "The step, in order"; sections 2-4): the contact
// forces of the grain pairs, their events and the overlap check.
#pragma once
#include <cstdint>

#include "sim/world_state.hpp"

namespace chainscope::sim {

// One contact more or less for a grain (atomic: pairs of one grain may be on two threads).
inline void count_contact(WorldState& s, std::uint32_t grain, int change) {
  std::uint32_t& c = s.contacts[grain];
#pragma omp atomic
  c += static_cast<std::uint32_t>(change);
}

// Pairs [begin, end) of the loop over every candidate pair (All) or over the active list:
// forces, torques and shear history of each pair's slot, events and overlap blow-ups to
// the calling thread's slot (in pair order), `lanes` the thread's contact lanes. Pairs
// that touch get the contact law of sim/contact_lanes.hpp; pairs that stop touching lose
// their history and forces. `record` keeps the normal and tangential force for a frame.
// Returns how many touching pairs the contact law evaluated.
template <bool All>
std::int64_t pair_contacts_range(WorldState& s, std::int64_t begin, std::int64_t end, bool record, ThreadSlot& slot,
                         ContactLanes& lanes);
// Candidate pairs of the loop: every pair, or the active ones.
inline std::int64_t pair_count(const WorldState& s, bool all) {
  return static_cast<std::int64_t>(all ? s.neighbours.pairs().size() : s.sets.active_pairs().size());
}

}  // namespace chainscope::sim
