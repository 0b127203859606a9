// The contact law over many grain pairs at once (the pair loop's inner kernel;
// docs/performance.md, section 6): the touching pairs of a block gathered into contiguous
// lanes, and the law evaluated on all of them by one loop without branches or indirection,
// which the compiler vectorises.
#pragma once
#include <cstdint>

#include "sim/contact_law.hpp"

namespace chainscope::sim {

// The touching pairs of one block of the pair loop, gathered into contiguous lanes: the
// inputs of the contact law (centre offset b - a, its square, the radii, relative
// velocities, effective radius and mass, shear history) and its outputs.
struct ContactLanes {
  static constexpr int kSize = 128;
  alignas(64) double dx[kSize], dy[kSize], d2[kSize], r_sum[kSize], ra[kSize], rb[kSize];
  alignas(64) double dvx[kSize], dvy[kSize], om_a[kSize], om_b[kSize], r_star[kSize], m_star[kSize];
  alignas(64) double hx[kSize], hy[kSize];  // shear history in, advanced history out
  alignas(64) double fx[kSize], fy[kSize], torque_a[kSize], torque_b[kSize], fn[kSize], ft[kSize], overlap[kSize];
  std::uint32_t pair[kSize];
  int count = 0;
};

// Evaluates the law on lanes [0, count): reads the inputs, writes the forces, torques,
// overlaps and (advanced by history_dt) the shear history. Each lane gets the operations
// of evaluate_contact in the same order, so the results are those of a scalar loop to the
// last bit.
void contact_lanes(const PairLaw& law, ContactLanes& lanes, double history_dt);

}  // namespace chainscope::sim
