// Basal (floor) friction of a grain, after Carlevaro et al., PRE 101, 012909 (2020), as in
// the reference study, under one of three rules (docs/physics.md, section 6). Evaluated
// once per step at the velocity update, from the half-step centre velocity and the
// resultant contact force of that step.
#pragma once
#include <cmath>

#include "sim/scene/scene.hpp"

namespace chainscope::sim {

struct BasalLaw {
  double dynamic_force = 0.0;  // mu_d g (times the grain's mass gives N): per unit mass, m/s^2
  double static_force = 0.0;   // mu_s g, m/s^2
  double threshold_speed = 0.0;  // v', m/s
  BasalRule rule = BasalRule::kCoulomb;
  // "stop": the time step; "creep": basal.creep_time. A grain below v' then moves over the
  // next step at (F_c + F_b) creep_time / m (docs/physics.md, section 6.2), s.
  double creep_time = 0.0;
  bool enabled() const { return dynamic_force > 0.0 || static_force > 0.0; }
  // Velocity of a stopped grain at the end of the step, as a multiple of (F_c + F_b) / m:
  // the next half kick (dt/2) brings it to (F_c + F_b) creep_time / m. Under "stop",
  // creep_time = dt and this is dt/2: the second half kick of the stopped grain. In the
  // first force evaluation, where no step ends, it is the same, as if the grain had been
  // stopped in a step before.
  double stop_kick(double dt) const { return rule == BasalRule::kCoulomb ? 0.0 : creep_time - 0.5 * dt; }
};

struct BasalOutcome {
  double fx, fy;  // total in-plane force on the grain: contact + basal, N
  // Below v': the velocity is reset to zero before the second half kick. "coulomb": held
  // (F = 0 too); "stop" and "creep": stopped, then kicked by F (docs/physics.md, section 6).
  bool held;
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
  if (law.rule != BasalRule::kCoulomb) {
    // Static friction -mu_s m g u/|u| against the velocity u; at u = 0 exactly, against the
    // contact force (the motion it would start); none without either.
    if (speed2 > 0.0) {
      const double s = limit / std::sqrt(speed2);
      return {cx - s * vx, cy - s * vy, true};
    }
    if (c2 == 0.0) return {cx, cy, true};
    const double s = limit / std::sqrt(c2);
    return {cx - s * cx, cy - s * cy, true};
  }
  if (c2 <= limit * limit) return {0.0, 0.0, true};
  const double s = limit / std::sqrt(c2);
  return {cx - s * cx, cy - s * cy, false};
}

}  // namespace chainscope::sim
