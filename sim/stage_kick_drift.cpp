#include "sim/stage_kick_drift.hpp"

#include <algorithm>

#include "sim/half_kick_drift.hpp"

namespace chainscope::sim {

double kick_drift_range(WorldState& s, bool all, int tid, int threads, std::int64_t begin, std::int64_t end) {
  GrainStore& g = s.grains;
  const HalfKickDriftArrays arrays{.x = g.x.data(),
                                   .y = g.y.data(),
                                   .vx = g.vx.data(),
                                   .vy = g.vy.data(),
                                   .omega = g.omega.data(),
                                   .angle = g.angle.data(),
                                   .fx = g.fx.data(),
                                   .fy = g.fy.data(),
                                   .torque = g.torque.data(),
                                   .inv_mass = g.inv_mass.data(),
                                   .inv_inertia = g.inv_inertia.data(),
                                   .x_ref = g.x_ref.data(),
                                   .y_ref = g.y_ref.data()};
  double max_disp2 = 0.0;
  WorkSplit::walk(tid, threads, begin, end, [&](std::int64_t b, std::int64_t e, bool down) {
    max_disp2 = std::max(max_disp2, half_kick_drift(arrays, all ? nullptr : s.sets.awake().data(), b, e, 0.5 * s.dt, s.dt, down));
  });
  return max_disp2;
}

void turn_spinners(WorldState& s) {
  GrainStore& g = s.grains;
  for (const std::uint32_t k : s.sets.spinners())
    if (g.asleep[k]) g.angle[k] += s.dt * g.omega[k];
}

}  // namespace chainscope::sim
