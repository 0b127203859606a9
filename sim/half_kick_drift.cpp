#include "sim/half_kick_drift.hpp"

#include <algorithm>

namespace chainscope::sim {

namespace {

template <bool All, bool Down>
[[gnu::always_inline]] inline double kick_drift_loop(const HalfKickDriftArrays& a, const std::uint32_t* __restrict list,
                                                     std::int64_t begin, std::int64_t end, double h, double dt) {
  double* __restrict x = a.x;
  double* __restrict y = a.y;
  double* __restrict vx = a.vx;
  double* __restrict vy = a.vy;
  double* __restrict om = a.omega;
  double* __restrict ang = a.angle;
  const double* __restrict fx = a.fx;
  const double* __restrict fy = a.fy;
  const double* __restrict tq = a.torque;
  const double* __restrict im = a.inv_mass;
  const double* __restrict ii = a.inv_inertia;
  const double* __restrict xr = a.x_ref;
  const double* __restrict yr = a.y_ref;
  double max_disp2 = 0.0;
  const std::int64_t count = end - begin;
#pragma omp simd reduction(max : max_disp2)
  for (std::int64_t i = 0; i < count; ++i) {
    const std::int64_t q = Down ? end - 1 - i : begin + i;
    const std::int64_t k = All ? q : list[q];
    vx[k] += h * fx[k] * im[k];
    vy[k] += h * fy[k] * im[k];
    om[k] += h * tq[k] * ii[k];
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    ang[k] += dt * om[k];
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    max_disp2 = std::max(max_disp2, dx * dx + dy * dy);
  }
  return max_disp2;
}

}  // namespace

// Compiled for AVX2 and the x86-64 baseline, and chosen at load time for the CPU: the AVX2
// loop takes the kick of the base case's 7,925 grains in 11.5 us on one thread, the
// baseline one in 15.4 us (docs/performance.md, section 6). No multiply-add is fused
// (-ffp-contract=off), so both variants give the same bits.
__attribute__((target_clones("avx2", "default")))
double half_kick_drift(const HalfKickDriftArrays& a, const std::uint32_t* list, std::int64_t begin,
                       std::int64_t end, double half_dt, double dt, bool descending) {
  if (list == nullptr)
    return descending ? kick_drift_loop<true, true>(a, list, begin, end, half_dt, dt)
                      : kick_drift_loop<true, false>(a, list, begin, end, half_dt, dt);
  return descending ? kick_drift_loop<false, true>(a, list, begin, end, half_dt, dt)
                    : kick_drift_loop<false, false>(a, list, begin, end, half_dt, dt);
}

}  // namespace chainscope::sim
