// The time step "auto" chooses (docs/physics.md, section 7): a safety factor of the smallest
// Rayleigh time, computed here by hand for the base case's polyurethane, at most the step
// the dt ladder vouches for under the basal rule.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/scene/scene_loader.hpp"
#include "sim/time_step.hpp"

namespace chainscope {
namespace {

constexpr double kSmallRadius = 0.002;

sim::Scene scene_with(const std::vector<std::string>& sets) {
  std::vector<std::string> all{"run.dt=auto"};
  all.insert(all.end(), sets.begin(), sets.end());
  return sim::load_scene_string("", "test", ".", all);
}

// t_R = pi r sqrt(rho / G) / (0.163 nu + 0.8766), G = E / (2 (1 + nu)), for the default
// material of the grains (polyurethane: E = 4.14e6 Pa, nu = 0.5, rho = 1060 kg/m^3).
double hand_rayleigh_time(const sim::Scene& s) {
  const sim::Material& m = s.material(s.grains.material);
  const double g = m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio));
  return M_PI * kSmallRadius * std::sqrt(m.density / g) / (0.163 * m.poisson_ratio + 0.8766);
}

TEST(TimeStep, AutoIsTheSafetyFactorOfTheRayleighTimeUnderCoulombAndStop) {
  for (const char* rule : {"basal.rule=coulomb", "basal.rule=stop"}) {
    const sim::Scene s = scene_with({rule});
    const double t_r = hand_rayleigh_time(s);
    EXPECT_NEAR(t_r, 1.997e-4, 1e-7) << rule;  // docs/physics.md, section 7
    EXPECT_DOUBLE_EQ(sim::resolve_time_step(s, kSmallRadius), 0.1 * t_r) << rule;
    EXPECT_EQ(sim::vouched_time_step(s), std::numeric_limits<double>::infinity()) << rule;
  }
}

TEST(TimeStep, AutoUnderCreepIsAtMostTheStepTheLadderVouchesFor) {
  // The crossing "step": one creep time; "path": four (docs/validation.md, section 3).
  const sim::Scene step = scene_with({"basal.rule=creep", "basal.creep_crossing=step"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(step, kSmallRadius), 3.2e-6);
  const sim::Scene path = scene_with({"basal.rule=creep", "basal.creep_crossing=path"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(path, kSmallRadius), 4 * 3.2e-6);
  // run.dt_rule_limit = false: the stability choice alone.
  const sim::Scene unlimited =
      scene_with({"basal.rule=creep", "basal.creep_crossing=path", "run.dt_rule_limit=false"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(unlimited, kSmallRadius), 0.1 * hand_rayleigh_time(unlimited));
  // A creep time whose four lie above the stability choice leaves that choice.
  const sim::Scene slow = scene_with({"basal.rule=creep", "basal.creep_crossing=path", "basal.creep_time=1e-5"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(slow, kSmallRadius), 0.1 * hand_rayleigh_time(slow));
  // Without basal friction the floor has no crossings, and so no limit.
  const sim::Scene frictionless = scene_with({"basal.rule=creep", "basal.scale=0"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(frictionless, kSmallRadius), 0.1 * hand_rayleigh_time(frictionless));
  // A number is taken as it is.
  const sim::Scene given =
      sim::load_scene_string("", "test", ".", {"run.dt=2e-5", "basal.rule=creep", "basal.creep_crossing=step"});
  EXPECT_DOUBLE_EQ(sim::resolve_time_step(given, kSmallRadius), 2e-5);
}

}  // namespace
}  // namespace chainscope
