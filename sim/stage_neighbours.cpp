#include "sim/stage_neighbours.hpp"

namespace chainscope::sim {

void count_contacts(WorldState& s) {
  const GrainPairs& p = s.neighbours.pairs();
  const BoundaryPairs& bp = s.neighbours.boundary();
  s.contacts.assign(s.grains.size(), 0);
  for (std::size_t k = 0; k < p.size(); ++k)
    if (p.touching[k]) {
      ++s.contacts[p.i[k]];
      ++s.contacts[p.j[k]];
    }
  for (std::size_t k = 0; k < bp.size(); ++k)
    if (bp.touching[k]) ++s.contacts[bp.grain[k]];
}

void rebuild_neighbours(WorldState& s) {
  s.neighbours.build(s.grains, s.walls, s.intruder);
  count_contacts(s);
  s.sets.rebuild(s.grains, s.neighbours.pairs(), s.neighbours.boundary());
}

}  // namespace chainscope::sim
