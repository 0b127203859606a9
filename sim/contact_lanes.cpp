#include "sim/contact_lanes.hpp"

#include <cmath>

#include "sim/contact_geometry.hpp"

namespace chainscope::sim {

namespace {

template <bool Tangential>
[[gnu::always_inline]] inline void contact_lanes_loop(const PairLaw& law, ContactLanes& l, double history_dt) {
  const int n = l.count;
#pragma omp simd
  for (int c = 0; c < n; ++c) {
    const PairGeometry geo = grain_pair_geometry(l.dx[c], l.dy[c], l.d2[c], l.r_sum[c], l.ra[c], l.rb[c]);
    const double nx = geo.nx, ny = geo.ny;
    const double overlap = geo.overlap;
    const double ca = geo.lever_a, cb = geo.lever_b;
    ContactKinematics kin;
    kin.overlap = overlap;
    kin.nx = nx;
    kin.ny = ny;
    kin.approach_rate = l.dvx[c] * nx + l.dvy[c] * ny;
    kin.slip_rate = -l.dvx[c] * ny + l.dvy[c] * nx + l.om_a[c] * ca + l.om_b[c] * cb;
    kin.r_star = l.r_star[c];
    kin.m_star = l.m_star[c];
    ShearHistory hist{l.hx[c], l.hy[c]};
    const ContactForce f = contact_force<Tangential>(law, kin, hist, history_dt);
    l.hx[c] = hist.x;
    l.hy[c] = hist.y;
    l.fx[c] = -f.normal * nx - f.tangential * ny;
    l.fy[c] = -f.normal * ny + f.tangential * nx;
    l.torque_a[c] = ca * f.tangential;
    l.torque_b[c] = cb * f.tangential;
    l.fn[c] = f.normal;
    l.ft[c] = f.tangential;
    l.overlap[c] = overlap;
  }
}

}  // namespace

// Compiled for AVX-512, AVX2 and the x86-64 baseline, and chosen at load time for the CPU
// (square roots and a division are most of its cost). No multiply-add is fused
// (-ffp-contract=off), so every variant gives the same bits.
__attribute__((target_clones("avx512f", "avx2", "default")))
void contact_lanes(const PairLaw& law, ContactLanes& l, double history_dt) {
  if (law.frictionless())
    contact_lanes_loop<false>(law, l, history_dt);
  else
    contact_lanes_loop<true>(law, l, history_dt);
}


}  // namespace chainscope::sim
