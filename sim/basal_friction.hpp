// Basal (floor) friction of a grain, after Carlevaro et al., PRE 101, 012909 (2020), as in
// the reference study, under one of three rules (docs/physics.md, section 6). Evaluated
// once per step at the velocity update, from the half-step centre velocity and the
// resultant contact force of that step.
#pragma once
#include <algorithm>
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
  // "creep" with basal.creep_crossing = "path" (docs/physics.md, section 6.3): the grain is
  // stopped where its velocity's path over the step comes below v', and only while the creep
  // velocity it would then get stays at or below v'.
  bool along_path = false;
};

struct BasalOutcome {
  double fx, fy;  // total in-plane force on the grain: contact + basal, N
  // Below v': the velocity is reset to zero before the second half kick. "coulomb": held
  // (F = 0 too); "stop" and "creep": stopped, then kicked by F (docs/physics.md, section 6).
  bool held;
};

namespace basal_detail {

// Dynamic friction -mu_d m g u/|u| on a grain moving at u = (vx, vy) != 0.
inline BasalOutcome sliding(const BasalLaw& law, double mass, double vx, double vy, double cx, double cy) {
  const double s = law.dynamic_force * mass / std::sqrt(vx * vx + vy * vy);
  return {cx - s * vx, cy - s * vy, false};
}

// "stop" and "creep": static friction -mu_s m g u/|u| against the velocity u; at u = 0
// exactly, against the contact force (the motion it would start); none without either.
inline BasalOutcome stopped(const BasalLaw& law, double mass, double vx, double vy, double cx, double cy) {
  const double limit = law.static_force * mass;
  const double speed2 = vx * vx + vy * vy;
  if (speed2 > 0.0) {
    const double s = limit / std::sqrt(speed2);
    return {cx - s * vx, cy - s * vy, true};
  }
  const double c2 = cx * cx + cy * cy;
  if (c2 == 0.0) return {cx, cy, true};
  const double s = limit / std::sqrt(c2);
  return {cx - s * cx, cy - s * cy, true};
}

}  // namespace basal_detail

// `mass` in kg, (vx, vy) the centre velocity, (cx, cy) the resultant contact force.
inline BasalOutcome apply_basal(const BasalLaw& law, double mass, double vx, double vy,
                                double cx, double cy) {
  const double speed2 = vx * vx + vy * vy;
  const double v_t = law.threshold_speed;
  if (speed2 > v_t * v_t) return basal_detail::sliding(law, mass, vx, vy, cx, cy);
  if (law.rule != BasalRule::kCoulomb) return basal_detail::stopped(law, mass, vx, vy, cx, cy);
  const double limit = law.static_force * mass;
  const double c2 = cx * cx + cy * cy;
  if (c2 <= limit * limit) return {0.0, 0.0, true};
  const double s = limit / std::sqrt(c2);
  return {cx - s * cx, cy - s * cy, false};
}

// Where the straight path from velocity p to velocity u first comes within v' of zero, for
// |p| > v' (the path enters the disc |w| <= v' at most once from outside): true and that
// point in (ex, ey), or false when the whole path stays outside.
inline bool threshold_entry(double px, double py, double ux, double uy, double v_t, double& ex, double& ey) {
  const double dx = ux - px, dy = uy - py;
  const double a = dx * dx + dy * dy;
  if (a == 0.0) return false;
  // |p + s d|^2 = v'^2: a s^2 + 2 b s + c = 0, c > 0; the path enters at the smaller root.
  const double b = px * dx + py * dy;
  const double c = px * px + py * py - v_t * v_t;
  const double disc = b * b - a * c;
  if (b >= 0.0 || disc < 0.0) return false;
  const double s = c / (-b + std::sqrt(disc));  // the smaller root, without cancellation
  if (s > 1.0) return false;
  ex = px + s * dx;
  ey = py + s * dy;
  return true;
}

// The outcome of "creep" along the path: the basal outcome, and for a grain that breaks out
// of creep on this step, the velocity it ends the step with. Flat, not a BasalOutcome member:
// a nested struct copied through the stack in the finish loop stalled its loads.
struct CreepPathOutcome {
  double fx, fy;  // as BasalOutcome
  bool held;
  bool broke_out;
  double end_vx, end_vy;  // m/s, when broke_out
};

inline CreepPathOutcome with_basal(const BasalOutcome& o) { return {o.fx, o.fy, o.held, false, 0.0, 0.0}; }

// "creep" along the path (BasalLaw::along_path) on a step of length dt: (vx, vy) this step's
// half-step velocity, (kx, ky) the kicks of the last step's force since the last step's
// half-step velocity, dt F / m, `was_stopped` whether the grain was stopped on the last step
// (then its velocity was reset: (vx, vy) is the creep velocity that step gave it, and there
// is no path). A grain whose
// velocity is below v', or whose path over the step came below it, is stopped with static
// friction against the velocity it had there, unless the creep velocity (F_c + F_b) t_c / m it
// would then get exceeds v': then it slides, with dynamic friction. A stopped grain that so
// breaks out crossed v' within the step, at the fraction theta of it where its creep speed,
// linear between the last step's and this one's, reached v': it ends the step at v' along
// its creep plus (1 - theta) dt of the sliding acceleration, not at the creep speed it had.
[[gnu::always_inline]] inline CreepPathOutcome apply_creep_along_path(const BasalLaw& law, double mass, double vx,
                                                                      double vy, double kx, double ky, bool was_stopped,
                                                                      double cx, double cy, double dt) {
  const double v_t = law.threshold_speed;
  const double speed2 = vx * vx + vy * vy;
  double ex = vx, ey = vy;
  if (speed2 > v_t * v_t) {
    const double px = vx - kx, py = vy - ky;  // the last step's half-step velocity
    if (was_stopped || !(px * px + py * py > v_t * v_t && threshold_entry(px, py, vx, vy, v_t, ex, ey)))
      return with_basal(basal_detail::sliding(law, mass, vx, vy, cx, cy));
  }
  const BasalOutcome stop = basal_detail::stopped(law, mass, ex, ey, cx, cy);
  const double stop_force = std::sqrt(stop.fx * stop.fx + stop.fy * stop.fy);
  const double creep_speed = law.creep_time * stop_force / mass;
  if (creep_speed <= v_t) return with_basal(stop);
  const BasalOutcome slide = speed2 > 0.0 ? basal_detail::sliding(law, mass, vx, vy, cx, cy)
                                          : basal_detail::sliding(law, mass, cx, cy, cx, cy);  // from rest
  if (!was_stopped) return with_basal(slide);
  const double last = std::sqrt(speed2);
  const double theta = std::clamp((v_t - last) / (creep_speed - last), 0.0, 1.0);
  const double along = v_t / stop_force, late = (1.0 - theta) * dt / mass;
  return {slide.fx, slide.fy, false, true, along * stop.fx + late * slide.fx, along * stop.fy + late * slide.fy};
}

}  // namespace chainscope::sim
