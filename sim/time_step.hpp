// Time step from the Rayleigh time (docs/physics.md, section 7):
// t_R = pi r sqrt(rho / G) / (0.163 nu + 0.8766), the time a Rayleigh wave takes to cross a
// grain; "auto" takes a safety factor of the smallest t_R of the grains (LIGGGHTS and EDEM
// use the same estimate).
#pragma once
#include <cmath>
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

// run.dt, or run.dt_safety times the smallest Rayleigh time for "auto".
inline double resolve_time_step(const Scene& scene, double smallest_radius) {
  if (scene.run.dt) return *scene.run.dt;
  return scene.run.dt_safety * scene_rayleigh_time(scene, smallest_radius);
}

}  // namespace chainscope::sim
