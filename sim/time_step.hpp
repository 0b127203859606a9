// Time step from the Rayleigh time (docs/physics.md, section 7):
// t_R = pi r sqrt(rho / G) / (0.163 nu + 0.8766), the time a Rayleigh wave takes to cross a
// grain; "auto" takes a safety factor of the smallest t_R of the grains (LIGGGHTS and EDEM
// use the same estimate), at most the largest step the dt ladder vouches for under the
// basal rule.
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "sim/scene/material.hpp"
#include "sim/scene/scene.hpp"

namespace chainscope::sim {

// Above this fraction of the smallest Rayleigh time a step resolves contacts poorly: the
// restitution of a head-on grain-grain collision (e = 0.3) is off by 2 % at 1 cm/s and
// 3.4 % at 10 cm/s at 0.2 t_R, growing about linearly to 5 and 9 % at 0.5 t_R
// (docs/physics.md, section 7). `simulate` warns above it; "auto" (run.dt_safety = 0.1)
// stays below it.
inline constexpr double kDtWarnFraction = 0.2;

inline double rayleigh_time(double radius, const Material& m) {
  return M_PI * radius * std::sqrt(m.density / m.shear_modulus()) / (0.163 * m.poisson_ratio + 0.8766);
}

// Smallest Rayleigh time of the scene's grains (the small diameter), s.
inline double scene_rayleigh_time(const Scene& scene, double smallest_radius) {
  return rayleigh_time(smallest_radius, scene.material(scene.grains.material));
}

// Under "creep" the time step enters through the floor's crossings of v' (docs/physics.md,
// section 6.3). The dt ladder's ensembles (docs/validation.md, section 3) keep the crossing
// "path" inside their bars up to this many creep times, and "step" at none above one.
inline constexpr double kCreepVouchedSteps = 4.0;

// The largest time step the dt ladder vouches for under the scene's basal rule
// (docs/physics.md, section 7): under "creep" with basal friction on, creep_time with the
// crossing "step" and kCreepVouchedSteps creep times with "path"; no limit (infinity) under
// "coulomb", whose floor has no time scale of its own (its ladder does not vouch for the
// stability choice either: ROI Z 0.011 low there), and under "stop", whose drag depends on
// the time step by design.
inline double vouched_time_step(const Scene& scene) {
  const auto& b = scene.basal;
  if (b.rule != BasalRule::kCreep || !(b.scale > 0.0) || !(b.creep_time > 0.0))
    return std::numeric_limits<double>::infinity();
  return (b.creep_crossing == CreepCrossing::kStep ? 1.0 : kCreepVouchedSteps) * b.creep_time;
}

// run.dt, or for "auto" run.dt_safety times the smallest Rayleigh time (the stability
// choice), at most the rule's vouched_time_step unless run.dt_rule_limit is off.
inline double resolve_time_step(const Scene& scene, double smallest_radius) {
  if (scene.run.dt) return *scene.run.dt;
  const double stable = scene.run.dt_safety * scene_rayleigh_time(scene, smallest_radius);
  return scene.run.dt_rule_limit ? std::min(stable, vouched_time_step(scene)) : stable;
}

}  // namespace chainscope::sim
