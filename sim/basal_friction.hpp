// Basal (floor) friction of a grain, after Carlevaro et al., PRE 101, 012909 (2020), as in
// the reference study (docs/physics.md, section 6). Evaluated once per step at the velocity
// update, from the centre velocity and the resultant contact force of that step.
#pragma once
#include <cmath>

namespace chainscope::sim {

struct BasalLaw {
  double dynamic_force = 0.0;  // mu_d g (times the grain's mass gives N): per unit mass, m/s^2
  double static_force = 0.0;   // mu_s g, m/s^2
  double threshold_speed = 0.0;  // v', m/s
  bool enabled() const { return dynamic_force > 0.0 || static_force > 0.0; }
};

struct BasalOutcome {
  double fx, fy;  // total in-plane force on the grain: contact + basal, N
  bool held;      // static friction holds the grain: its velocity is set to zero
};

// `mass` in kg, (vx, vy) the centre velocity, (cx, cy) the resultant contact force.
inline BasalOutcome apply_basal(const BasalLaw& law, double mass, double vx, double vy,
                                double cx, double cy) {
  const double speed2 = vx * vx + vy * vy;
  const double v_t = law.threshold_speed;
  if (speed2 > v_t * v_t) {
    const double s = law.dynamic_force * mass / std::sqrt(speed2);
    return {cx - s * vx, cy - s * vy, false};
  }
  const double limit = law.static_force * mass;
  const double c2 = cx * cx + cy * cy;
  if (c2 <= limit * limit) return {0.0, 0.0, true};
  const double s = limit / std::sqrt(c2);
  return {cx - s * cx, cy - s * cy, false};
}

}  // namespace chainscope::sim
