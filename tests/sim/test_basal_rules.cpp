// The three basal rules (docs/physics.md, section 6) on a lone grain pushed by a constant
// force, against hand computation: below its rule's break-out force it stays ("coulomb") or
// creeps at the predicted speed ("stop", "creep"); above it, it slides.
#include <gtest/gtest.h>

#include <cmath>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"
#include "sim/basal_friction.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;

namespace {

constexpr double kG = 9.81, kMuS = 0.7, kMuD = 0.4, kVt = 5e-4;
constexpr double kDt = 3.2e-6;  // the study's time step and the default creep time
constexpr double kR = 0.002;

sim::Scene rule_scene(sim::BasalRule rule, double creep_time = kDt) {
  sim::Scene s = isolated_scene(0.2);
  s.basal.scale = 1.0;
  s.basal.rule = rule;
  s.basal.creep_time = creep_time;
  s.speed.sleep = false;
  return s;
}

// A lone grain at the centre of a large cell, pushed along +x by `force` (N).
struct Pushed {
  sim::World world;
  double mass;
  Pushed(const sim::Scene& s, double dt, double force) : world(s, {{0.0, 0.0, kR}}, dt), mass(0.0) {
    world.apply_force(0, force, 0.0);
    world.initialize();
    mass = world.grains().mass[0];
  }
  void steps(long n) {
    for (long k = 0; k < n; ++k) world.step(false);
  }
  double x() const { return world.grains().x[0]; }
};

// Mean speed along x over `n` steps after `settle` steps.
double creep_speed(Pushed& p, double dt, long settle, long n) {
  p.steps(settle);
  const double x0 = p.x();
  p.steps(n);
  return (p.x() - x0) / (static_cast<double>(n) * dt);
}

double static_limit(double m) { return kMuS * m * kG; }

}  // namespace

TEST(BasalRules, StopAndCreepFrictionOpposesTheVelocity) {
  const double m = 1e-4;
  for (const auto rule : {sim::BasalRule::kStop, sim::BasalRule::kCreep}) {
    sim::BasalLaw law{kMuD * kG, kMuS * kG, kVt, rule, kDt};
    // Slow: stopped, with -mu_s m g u/|u| whatever the load.
    auto o = sim::apply_basal(law, m, 0.0, -1e-4, 3.0 * static_limit(m), 0.0);
    EXPECT_TRUE(o.held);
    EXPECT_REL(o.fx, 3.0 * static_limit(m), 1e-15);
    EXPECT_REL(o.fy, static_limit(m), 1e-12);
    // Exactly at rest: against the contact force; without one, no friction at all.
    o = sim::apply_basal(law, m, 0.0, 0.0, 3e-5, -4e-5);
    EXPECT_TRUE(o.held);
    EXPECT_REL(o.fx, 3e-5 - 0.6 * static_limit(m), 1e-12);
    EXPECT_REL(o.fy, -4e-5 + 0.8 * static_limit(m), 1e-12);
    o = sim::apply_basal(law, m, 0.0, 0.0, 0.0, 0.0);
    EXPECT_TRUE(o.held);
    EXPECT_EQ(o.fx, 0.0);
    EXPECT_EQ(o.fy, 0.0);
    // Fast: dynamic friction, as under "coulomb".
    o = sim::apply_basal(law, m, 0.01, 0.0, 0.0, 0.0);
    EXPECT_FALSE(o.held);
    EXPECT_REL(o.fx, -kMuD * kG * m, 1e-12);
  }
}

// "coulomb": below mu_s m g the grain does not move at all; above it, it slides and keeps
// accelerating at (F - mu_d m g) / m once faster than v'.
TEST(BasalRules, CoulombHoldsBelowTheStaticLimitAndSlidesAbove) {
  const sim::Scene s = rule_scene(sim::BasalRule::kCoulomb);
  const double m = chainscope::testing::grain_mass(s, kR);
  Pushed below(s, kDt, 0.99 * static_limit(m));
  below.steps(20000);
  EXPECT_EQ(below.x(), 0.0);
  EXPECT_TRUE(below.world.grains().held[0]);

  const double f = 1.01 * static_limit(m);
  Pushed above(s, kDt, f);
  above.steps(20000);
  ASSERT_FALSE(above.world.grains().held[0]);
  const double v0 = above.world.grains().vx[0];
  EXPECT_GT(v0, kVt);
  above.steps(10000);
  const double accel = (above.world.grains().vx[0] - v0) / (10000 * kDt);
  EXPECT_REL(accel, (f - kMuD * m * kG) / m, 1e-9);
}

class CreepRules : public ::testing::TestWithParam<sim::BasalRule> {};

// Loaded above mu_s m g but below the break-out force mu_s m g + m v' / t_c (t_c: the time
// step under "stop", basal.creep_time under "creep"), the grain creeps along the force at
// (F - mu_s m g) t_c / m; just above the break-out force it slides (faster than v', then
// accelerating at (F - mu_d m g) / m).
TEST_P(CreepRules, CreepsBelowTheBreakOutForceAndSlidesAbove) {
  const sim::Scene s = rule_scene(GetParam());
  const double m = chainscope::testing::grain_mass(s, kR);
  const double break_out = static_limit(m) + m * kVt / kDt;
  EXPECT_REL(break_out, 8.39e-3, 1e-2);  // 24 times mu_s m g for a 4 mm grain

  const double f_below = 0.99 * break_out;
  Pushed below(s, kDt, f_below);
  const double v = creep_speed(below, kDt, 10, 20000);
  EXPECT_REL(v, (f_below - static_limit(m)) * kDt / m, 1e-9);
  EXPECT_LT(v, kVt);
  EXPECT_TRUE(below.world.grains().held[0]);
  EXPECT_EQ(below.world.grains().y[0], 0.0);

  const double f_above = 1.01 * break_out;
  Pushed above(s, kDt, f_above);
  above.steps(3);
  ASSERT_FALSE(above.world.grains().held[0]);
  const double v0 = above.world.grains().vx[0];
  EXPECT_GT(v0, kVt);
  above.steps(1000);
  ASSERT_FALSE(above.world.grains().held[0]);
  EXPECT_REL((above.world.grains().vx[0] - v0) / (1000 * kDt), (f_above - kMuD * m * kG) / m, 1e-9);
}

// Below mu_s m g the friction flips with the velocity on every step: the grain creeps at
// F t_c / m on average, around which it alternates by mu_s g t_c.
TEST_P(CreepRules, WeakLoadCreepsAtTheFullMobility) {
  const sim::Scene s = rule_scene(GetParam());
  const double m = chainscope::testing::grain_mass(s, kR);
  const double f = 0.5 * static_limit(m);
  Pushed p(s, kDt, f);
  p.steps(10);
  const double v = creep_speed(p, kDt, 0, 20000);
  EXPECT_REL(v, f * kDt / m, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(StopAndCreep, CreepRules, ::testing::Values(sim::BasalRule::kStop, sim::BasalRule::kCreep),
                         [](const auto& param_info) { return std::string(sim::basal_rule_name(param_info.param)); });

// "creep" takes the time step out: the same creep speed and break-out force at dt = t_c,
// t_c / 2, 2 t_c and 6 t_c. "stop" creeps in proportion to dt.
TEST(BasalRules, CreepSpeedDoesNotDependOnTheTimeStep) {
  const double m = chainscope::testing::grain_mass(rule_scene(sim::BasalRule::kCreep), kR);
  const double f = 4.0 * static_limit(m);
  const double expected = (f - static_limit(m)) * kDt / m;
  for (const double dt : {kDt, 0.5 * kDt, 2.0 * kDt, 6.0 * kDt}) {
    Pushed creep(rule_scene(sim::BasalRule::kCreep), dt, f);
    EXPECT_REL(creep_speed(creep, dt, 10, 4000), expected, 1e-9) << "dt = " << dt;
    Pushed stop(rule_scene(sim::BasalRule::kStop), dt, f);
    EXPECT_REL(creep_speed(stop, dt, 10, 4000), expected * dt / kDt, 1e-9) << "dt = " << dt;
  }
  // Just below the break-out force, "creep" stays below v' at every dt.
  const double f_edge = 0.98 * (static_limit(m) + m * kVt / kDt);
  for (const double dt : {0.5 * kDt, 2.0 * kDt, 6.0 * kDt}) {
    Pushed creep(rule_scene(sim::BasalRule::kCreep), dt, f_edge);
    EXPECT_REL(creep_speed(creep, dt, 10, 4000), (f_edge - static_limit(m)) * kDt / m, 1e-9) << "dt = " << dt;
    EXPECT_TRUE(creep.world.grains().held[0]) << "dt = " << dt;
  }
}

// At dt = creep_time, "creep" is "stop" to the last bit, contacts and walls included: a
// row of touching grains pressed against a wall by a pushed grain.
TEST(BasalRules, CreepIsStopAtTheCreepTime) {
  std::vector<sim::GrainInit> grains;
  for (int k = 0; k < 6; ++k) grains.push_back({-0.05 + kR - 2e-6 + k * (2 * kR - 3e-6), 1e-4 * k, kR, 0.0, 0.0, 0.0});
  const auto run = [&](sim::BasalRule rule) {
    sim::Scene s = isolated_scene();
    s.basal.scale = 1.0;
    s.basal.rule = rule;
    sim::World w(s, grains, kDt);
    w.apply_force(5, -3e-3, 1e-4);
    w.initialize();
    for (int k = 0; k < 5000; ++k) w.step(false);
    return w;
  };
  const sim::World stop = run(sim::BasalRule::kStop), creep = run(sim::BasalRule::kCreep);
  bool moved = false;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    EXPECT_EQ(stop.grains().x[k], creep.grains().x[k]) << k;
    EXPECT_EQ(stop.grains().y[k], creep.grains().y[k]) << k;
    EXPECT_EQ(stop.grains().vx[k], creep.grains().vx[k]) << k;
    EXPECT_EQ(stop.grains().omega[k], creep.grains().omega[k]) << k;
    moved = moved || stop.grains().x[k] != grains[k].x;
  }
  EXPECT_TRUE(moved);
  EXPECT_GT(stop.contact_count(), 0u);
}

// The frames store a stopped grain's velocity as the one it moves with over the next step.
TEST(BasalRules, FrameVelocityOfACreepingGrainIsItsCreepSpeed) {
  const sim::Scene s = rule_scene(sim::BasalRule::kCreep);
  const double m = chainscope::testing::grain_mass(s, kR);
  const double f = 4.0 * static_limit(m);
  Pushed p(s, 4.0 * kDt, f);
  p.steps(20);
  const sim::Frame frame = p.world.make_frame(0);
  EXPECT_REL(frame.velocity[0], (f - static_limit(m)) * kDt / m, 1e-6);  // float
  EXPECT_EQ(frame.velocity[1], 0.0f);
}
