#include "sim/stage_pair_contacts.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "sim/contact_lanes.hpp"

namespace chainscope::sim {

template <bool All>
std::int64_t pair_contacts_range(WorldState& s, std::int64_t begin, std::int64_t end, bool record, ThreadSlot& slot,
                         ContactLanes& l) {
  std::vector<ContactEvent>& ev = slot.events;
  BlowUp& blow = slot.blow;
  GrainStore& g = s.grains;
  GrainPairs& p = s.neighbours.pairs();
  const std::uint32_t* __restrict list = s.sets.active_pairs().data();
  const PairLaw law = s.grain_grain;
  const double max_overlap = s.max_overlap;
  const double now = s.time();
  const std::int64_t step_now = s.step;
  const bool update_history = s.update_history;
  // Setup evaluation (initialize): forces from the history as it is, not advanced.
  const double history_dt = update_history ? s.dt : 0.0;
  const double* __restrict x = g.x.data();
  const double* __restrict y = g.y.data();
  const double* __restrict vx = g.vx.data();
  const double* __restrict vy = g.vy.data();
  const double* __restrict om = g.omega.data();
  const double* __restrict rad = g.radius.data();
  const std::uint32_t* __restrict pi = p.i.data();
  const std::uint32_t* __restrict pj = p.j.data();
  const double* __restrict rstar = p.r_star.data();
  const double* __restrict mstar = p.m_star.data();
  std::uint8_t* __restrict touching = p.touching.data();
  ShearHistory* __restrict history = p.history.data();
  double* __restrict pfx = p.fx.data();
  double* __restrict pfy = p.fy.data();
  double* __restrict pti = p.torque_i.data();
  double* __restrict ptj = p.torque_j.data();
  std::int64_t evaluated = 0;
  // Blocks of pairs in three passes: (1) the distance test, contact events, and the
  // touching pairs' inputs gathered into lanes; (2) the contact law on the lanes;
  // (3) the results scattered to the pairs. Every pair gets the same operations, in the
  // same order, as in one scalar loop.
  for (std::int64_t block = begin; block < end; block += ContactLanes::kSize) {
    const std::int64_t block_end = std::min<std::int64_t>(end, block + ContactLanes::kSize);
    int c = 0;
    for (std::int64_t q = block; q < block_end; ++q) {
      const std::int64_t k = All ? q : list[q];
      const std::uint32_t a = pi[k], b = pj[k];
      const double dx = x[b] - x[a], dy = y[b] - y[a];
      const double d2 = dx * dx + dy * dy;
      const double rs = rad[a] + rad[b];
      if (d2 >= rs * rs) {
        if (touching[k]) {
          ev.push_back({now, step_now, ContactEventKind::kBroken, a, static_cast<std::int32_t>(b)});
          count_contact(s, a, -1);
          count_contact(s, b, -1);
          touching[k] = 0;
          history[k] = {};
          pfx[k] = pfy[k] = pti[k] = ptj[k] = 0.0;
        }
        if (record) p.normal_force[k] = p.tangential_force[k] = 0.0f;
        continue;
      }
      if (!touching[k]) {
        ev.push_back({now, step_now, ContactEventKind::kMade, a, static_cast<std::int32_t>(b)});
        count_contact(s, a, 1);
        count_contact(s, b, 1);
        touching[k] = 1;
      }
      l.pair[c] = static_cast<std::uint32_t>(k);
      l.dx[c] = dx;
      l.dy[c] = dy;
      l.d2[c] = d2;
      l.r_sum[c] = rs;
      l.ra[c] = rad[a];
      l.rb[c] = rad[b];
      l.dvx[c] = vx[a] - vx[b];
      l.dvy[c] = vy[a] - vy[b];
      l.om_a[c] = om[a];
      l.om_b[c] = om[b];
      l.r_star[c] = rstar[k];
      l.m_star[c] = mstar[k];
      l.hx[c] = history[k].x;
      l.hy[c] = history[k].y;
      ++c;
    }
    if (c == 0) continue;
    l.count = c;
    evaluated += c;
    contact_lanes(law, l, history_dt);
    for (c = 0; c < l.count; ++c) {
      const std::uint32_t k = l.pair[c];
      if (update_history) history[k] = {l.hx[c], l.hy[c]};
      pfx[k] = l.fx[c];
      pfy[k] = l.fy[c];
      pti[k] = l.torque_a[c];
      ptj[k] = l.torque_b[c];
      if (record) {
        p.normal_force[k] = static_cast<float>(std::max(0.0, l.fn[c]));
        p.tangential_force[k] = static_cast<float>(-l.ft[c]);
      }
      const double r_min = std::min(l.ra[c], l.rb[c]);
      if (l.overlap[c] > max_overlap * r_min) {
        const std::uint32_t a = pi[k], b = pj[k];
        note_blow_up(blow, fmt::format("overlap of grains {} and {} is {:.3g} of the smaller radius (limit run.max_overlap = {})",
                                       a, b, l.overlap[c] / r_min, max_overlap),
                     a, b);
      }
    }
  }
  return evaluated;
}

template std::int64_t pair_contacts_range<true>(WorldState&, std::int64_t, std::int64_t, bool, ThreadSlot&, ContactLanes&);
template std::int64_t pair_contacts_range<false>(WorldState&, std::int64_t, std::int64_t, bool, ThreadSlot&, ContactLanes&);

}  // namespace chainscope::sim
