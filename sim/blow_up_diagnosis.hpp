// What a blow-up (a step the simulator cannot trust, docs/physics.md, section 12) was, and
// what would help. After the step that detected it the world is stepped on for a short
// probe, watching the overlap that tripped run.max_overlap and the grains' kinetic energy:
// - an overload: the overlap is driven up smoothly (by the intruder, or by grains that meet
//   fast), the kinetic energy does not grow, nothing oscillates at the scale of the step.
//   A smaller dt cannot help; a slower drive, looser packing, larger run.max_overlap or a
//   stiffer material can;
// - a numerical instability: non-finite values, kinetic energy growing many-fold, or the
//   overlap oscillating within a few steps. A smaller dt helps, and the one suggested is
//   never above kDtWarnFraction of the Rayleigh time (sim/time_step.hpp).
#pragma once
#include <string>

#include "sim/scene/scene.hpp"
#include "sim/world.hpp"

namespace chainscope::sim {

struct BlowUpDiagnosis {
  bool instability = false;
  std::string evidence;  // what the probe measured, in words and numbers
  std::string advice;    // what to change
};

// Steps `world`, which has just detected a blow-up, for the probe; `rayleigh_time` is the
// smallest grain's t_R.
BlowUpDiagnosis diagnose_blow_up(World& world, const Scene& scene, double rayleigh_time);

}  // namespace chainscope::sim
