#include "sim/active_sets.hpp"

namespace chainscope::sim {

void ActiveSets::rebuild(const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp) {
  const std::size_t n = g.size();
  dirty_ = false;
  unsorted_ = false;
  awake_.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (!g.asleep[k]) awake_.push_back(static_cast<std::uint32_t>(k));
  active_pairs_.clear();
  active_boundary_.clear();
  active_.clear();
  if (all_awake(n)) return;  // the loops run over everything directly
  in_awake_.assign(n, 0);
  in_active_.assign(n, 0);
  in_active_pair_.assign(p.size(), 0);
  for (const std::uint32_t k : awake_) in_awake_[k] = in_active_[k] = 1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::uint32_t a = p.i[k], b = p.j[k];
    if (g.asleep[a] && g.asleep[b]) continue;
    active_pairs_.push_back(static_cast<std::uint32_t>(k));
    in_active_pair_[k] = 1;
    if (p.touching[k]) in_active_[a] = in_active_[b] = 1;
  }
  for (std::size_t k = 0; k < bp.size(); ++k) {
    const std::uint32_t a = bp.grain[k];
    if (g.asleep[a] && bp.other[k] < 0) continue;
    active_boundary_.push_back(static_cast<std::uint32_t>(k));
    in_active_[a] = 1;
  }
  for (std::size_t k = 0; k < n; ++k)
    if (in_active_[k]) active_.push_back(static_cast<std::uint32_t>(k));
  spinners_.clear();
  for (std::size_t k = 0; k < n; ++k)
    if (g.asleep[k] && g.omega[k] != 0.0) spinners_.push_back(static_cast<std::uint32_t>(k));
}

void ActiveSets::add_active(std::uint32_t k) {
  if (in_active_[k]) return;
  in_active_[k] = 1;
  active_.push_back(k);
}

void ActiveSets::add_awake(std::uint32_t k, const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp) {
  if (dirty_ || in_awake_.size() != g.size()) return;  // the next full rebuild includes it
  in_awake_[k] = 1;
  awake_.push_back(k);
  add_active(k);
  unsorted_ = true;
  // Its frozen pairs are computed from now on, and the sleepers it touches finished. (A
  // flag per pair, not the partner's state: two sleepers woken on the same step share a
  // pair that neither may skip.)
  const auto pair = [&](std::uint32_t s, std::uint32_t other) {
    if (!in_active_pair_[s]) {
      in_active_pair_[s] = 1;
      active_pairs_.push_back(s);
    }
    if (p.touching[s] && g.asleep[other]) add_active(other);
  };
  for (std::uint32_t s = p.first_begin[k]; s < p.first_begin[k + 1]; ++s) pair(s, p.j[s]);
  for (std::uint32_t s = p.second_begin[k]; s < p.second_begin[k + 1]; ++s) pair(p.second_pair[s], p.i[p.second_pair[s]]);
  for (std::uint32_t s = bp.grain_begin[k]; s < bp.grain_begin[k + 1]; ++s)
    if (bp.other[s] < 0) active_boundary_.push_back(s);
  if (all_awake(g.size())) dirty_ = true;  // back to the direct loops
}

bool ActiveSets::wake(std::uint32_t k, GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp) {
  if (!g.asleep[k]) return false;
  g.asleep[k] = 0;
  g.still_steps[k] = 0;
  add_awake(k, g, p, bp);
  return true;
}

std::int64_t ActiveSets::wake_from_events(GrainStore& g, const std::vector<ContactEvent>& events, std::size_t first,
                                          const GrainPairs& p, const BoundaryPairs& bp) {
  const auto n = static_cast<std::int64_t>(g.size());
  std::int64_t woke = 0;
  for (std::size_t e = first; e < events.size(); ++e)
    for (const std::int64_t body : {static_cast<std::int64_t>(events[e].body_a), static_cast<std::int64_t>(events[e].body_b)})
      if (body >= 0 && body < n && wake(static_cast<std::uint32_t>(body), g, p, bp)) ++woke;
  return woke;
}

void ActiveSets::add_woken(const GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp) {
  // add_awake appends to active_: index it afresh (no reference into it survives).
  const std::size_t n = active_.size();
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint32_t k = active_[q];
    if (!g.asleep[k] && !in_awake_[k]) add_awake(k, g, p, bp);
  }
}

void ActiveSets::fall_asleep(GrainStore& g, const GrainPairs& p, const BoundaryPairs& bp, std::uint32_t delay,
                             bool intruder_moving) {
  const std::size_t n = g.size();
  // A touching neighbour must be still too (asleep, or still on this step).
  const auto still = [&](std::uint32_t k) { return g.asleep[k] || g.still_steps[k] > 0; };
  mark_.assign(n, 0);
  for (const std::uint32_t k : awake_) {
    if (g.still_steps[k] < delay) continue;
    bool ok = true;
    for (std::uint32_t s = p.first_begin[k]; ok && s < p.first_begin[k + 1]; ++s) ok = !p.touching[s] || still(p.j[s]);
    for (std::uint32_t s = p.second_begin[k]; ok && s < p.second_begin[k + 1]; ++s) {
      const std::uint32_t c = p.second_pair[s];
      ok = !p.touching[c] || still(p.i[c]);
    }
    // The moving intruder is never still.
    for (std::uint32_t s = bp.grain_begin[k]; ok && s < bp.grain_begin[k + 1]; ++s)
      ok = !(bp.touching[s] && bp.other[s] >= 0 && intruder_moving);
    mark_[k] = ok;
  }
  bool any = false;
  for (const std::uint32_t k : awake_) {
    if (!mark_[k]) continue;
    // Asleep: v = 0 (held), omega and the torque that would turn it set to zero; a grain
    // without any contact load keeps spinning (its angle is still advanced every step).
    g.asleep[k] = 1;
    g.vx[k] = g.vy[k] = 0.0;
    g.fx[k] = g.fy[k] = 0.0;
    const bool free = g.cfx[k] == 0.0 && g.cfy[k] == 0.0 && g.torque[k] == 0.0;
    if (!free) g.omega[k] = 0.0;
    g.torque[k] = 0.0;
    any = true;
  }
  if (any) dirty_ = true;
}

std::size_t ActiveSets::memory_bytes() const {
  return (awake_.capacity() + active_.capacity() + active_pairs_.capacity() + active_boundary_.capacity()) *
             sizeof(std::uint32_t) +
         mark_.capacity() + in_awake_.capacity() + in_active_.capacity() + in_active_pair_.capacity() +
         spinners_.capacity() * sizeof(std::uint32_t);
}

}  // namespace chainscope::sim
