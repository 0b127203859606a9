// Basal friction under "coulomb" (docs/physics.md, sections 6.1 and 6.4): sliding to rest, static hold, breaking loose.
#include <gtest/gtest.h>

#include <cmath>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"
#include "sim/basal_friction.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;

TEST(BasalFriction, RuleBranches) {
  sim::BasalLaw law{0.4 * 9.81, 0.7 * 9.81, 5e-4};
  const double m = 1e-4;
  // Fast: dynamic friction against the velocity.
  auto o = sim::apply_basal(law, m, 0.01, 0.0, 0.0, 0.0);
  EXPECT_FALSE(o.held);
  EXPECT_REL(o.fx, -0.4 * 9.81 * m, 1e-12);
  // Slow and weakly loaded: held, the static force cancels the load.
  o = sim::apply_basal(law, m, 1e-4, 0.0, 0.5 * 0.7 * 9.81 * m, 0.0);
  EXPECT_TRUE(o.held);
  EXPECT_EQ(o.fx, 0.0);
  // Slow but loaded above mu_s m g: breaks loose, friction mu_s m g against the load.
  const double load = 2.0 * 0.7 * 9.81 * m;
  o = sim::apply_basal(law, m, 0.0, 0.0, 0.0, load);
  EXPECT_FALSE(o.held);
  EXPECT_REL(o.fy, load - 0.7 * 9.81 * m, 1e-12);
}

class SlidingToRest : public ::testing::TestWithParam<double> {};

// A lone grain launched at v0 decelerates at mu_d g and stops after (v0^2 - v'^2) / (2 mu_d g).
TEST_P(SlidingToRest, StopsAfterTheKinematicDistance) {
  const double dt = GetParam();
  sim::Scene s = isolated_scene(0.2);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;  // the rule of docs/physics.md, section 6.1
  const double v0 = 0.05, r = 0.002;
  sim::World w(s, {{-0.08, 0.0, r, v0, 0.0}}, dt);
  w.initialize();
  chainscope::testing::step_until(w, 10'000'000, [](const sim::World& x) { return x.grains().held[0] != 0; });
  ASSERT_TRUE(w.grains().held[0]);
  const double mu_g = 0.4 * 9.81, vt = 5e-4;
  const double distance = (v0 * v0 - vt * vt) / (2 * mu_g);
  EXPECT_REL(w.grains().x[0] + 0.08, distance, 2e-3);
  EXPECT_REL(w.time(), (v0 - vt) / mu_g, 2e-3);
  EXPECT_EQ(w.grains().vx[0], 0.0);
}

INSTANTIATE_TEST_SUITE_P(TimeSteps, SlidingToRest, ::testing::Values(3.2e-6, 1.28e-5));

// A grain pressed lightly against the left wall: the contact force is below mu_s m g, so it
// is held and its position does not change at all, step after step.
TEST(BasalFriction, HeldGrainDoesNotMoveAtAll) {
  sim::Scene s = isolated_scene();
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;  // the rule of docs/physics.md, section 6.1
  const double r = 0.002;
  const double x0 = -0.05 + r - 5e-7;  // 0.5 um overlap: about 1.2e-4 N < mu_s m g = 3.5e-4 N
  const double y0 = 0.0123;
  sim::World w(s, {{x0, y0, r}}, 3.2e-6);
  w.initialize();
  const double load = std::fabs(w.grains().cfx[0]);
  EXPECT_GT(load, 0.0);
  EXPECT_LT(load, 0.7 * 9.81 * w.grains().mass[0]);
  for (int k = 0; k < 20000; ++k) {
    w.step(false);
    ASSERT_TRUE(w.grains().held[0]) << "step " << k;
    ASSERT_EQ(w.grains().x[0], x0);
    ASSERT_EQ(w.grains().y[0], y0);
  }
}

TEST(BasalFriction, GrainLoadedAboveStaticLimitBreaksLoose) {
  sim::Scene s = isolated_scene();
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;  // the rule of docs/physics.md, section 6.1
  const double r = 0.002;
  const double x0 = -0.05 + r - 3e-6;  // about 1.7e-3 N > mu_s m g
  sim::World w(s, {{x0, 0.0, r}}, 3.2e-6);
  w.initialize();
  EXPECT_GT(std::fabs(w.grains().cfx[0]), 0.7 * 9.81 * w.grains().mass[0]);
  EXPECT_FALSE(w.grains().held[0]);
  for (int k = 0; k < 200; ++k) w.step(false);
  EXPECT_GT(w.grains().x[0], x0);  // pushed away from the wall
}

TEST(BasalFriction, ScaleZeroTurnsItOff) {
  sim::Scene s = isolated_scene();
  s.basal.scale = 0.0;
  sim::World w(s, {{0.0, 0.0, 0.002, 0.01, 0.0}}, 3.2e-6);
  w.initialize();
  EXPECT_FALSE(w.basal_law().enabled());
  for (int k = 0; k < 1000; ++k) w.step(false);
  EXPECT_EQ(w.grains().vx[0], 0.01);  // no force at all: the velocity is untouched
}
