// The first half of a velocity-Verlet step for a range of grains: the half kick
// v += (dt/2) F/m, omega += (dt/2) tau/I, then the drift x += dt v, angle += dt omega
// (docs/physics.md, section 6). A held grain has v = 0 and F = 0, so its position is
// unchanged to the last bit without a special case.
#pragma once
#include <cstdint>

namespace chainscope::sim {

// The grain arrays the kick reads and writes, indexed by grain.
struct HalfKickDriftArrays {
  double* x;
  double* y;
  double* vx;
  double* vy;
  double* omega;
  double* angle;
  const double* fx;
  const double* fy;
  const double* torque;
  const double* inv_mass;
  const double* inv_inertia;
  const double* x_ref;  // positions at the last neighbour-list build
  const double* y_ref;
};

// Grains [begin, end), or list[begin], ..., list[end - 1] when `list` is not null, walked
// from end - 1 down to begin when `descending` (each grain is updated on its own, so the
// order changes no bit; see WorkSplit::walk for why a thread walks down). Returns
// the largest squared displacement from the reference positions among them.
double half_kick_drift(const HalfKickDriftArrays& a, const std::uint32_t* list, std::int64_t begin,
                       std::int64_t end, double half_dt, double dt, bool descending = false);

}  // namespace chainscope::sim
