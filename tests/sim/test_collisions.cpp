// Head-on collisions against closed forms (docs/physics.md, sections 2 and 8): the
// restitution of the damped Hertz law, and the Hertz contact time
// 2.868 (m*^2 / (R* E*^2 v))^(1/5) without damping.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"
#include "sim/time_step.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;

namespace {

struct Outcome {
  double rebound;        // speed of approach after / before
  double contact_time;   // s
};

// Steps a world until the contact made at the first touch has broken again.
Outcome collide(sim::World& w, double approach_before, const std::function<double(const sim::World&)>& approach_now) {
  long steps = 0, touch = -1, release = -1;
  const long limit = 20'000'000;
  while (steps < limit) {
    w.step(false);
    ++steps;
    for (const auto& e : w.events()) {
      if (e.kind == sim::ContactEventKind::kMade && touch < 0) touch = steps;
      if (e.kind == sim::ContactEventKind::kBroken && touch >= 0) release = steps;
    }
    w.clear_events();
    if (release >= 0) break;
  }
  EXPECT_GE(touch, 0);
  EXPECT_GE(release, 0);
  return {-approach_now(w) / approach_before, (release - touch) * w.dt()};
}

double hertz_time(double m_star, double r_star, double e_star, double v) {
  return 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
}

// Two equal small grains flying at each other, +-v/2, starting `gap` apart on each side.
Outcome grain_grain(double v, double restitution, double dt, double gap = 2e-5) {
  sim::Scene s = isolated_scene();
  s.contacts.grain_grain.restitution = restitution;
  const double r = 0.002;
  sim::World w(s, {{-r - gap, 0.0, r, 0.5 * v, 0.0}, {r + gap, 0.0, r, -0.5 * v, 0.0}}, dt);
  w.initialize();
  return collide(w, v, [](const sim::World& x) { return x.grains().vx[0] - x.grains().vx[1]; });
}

}  // namespace

class GrainGrainCollision : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(GrainGrainCollision, ReboundsWithNominalRestitution) {
  const auto [v, dt] = GetParam();
  const Outcome o = grain_grain(v, 0.3, dt);
  EXPECT_REL(o.rebound, 0.3, 0.005);
}

TEST_P(GrainGrainCollision, UndampedContactTimeIsHertz) {
  const auto [v, dt] = GetParam();
  const Outcome o = grain_grain(v, 1.0, dt);
  sim::Scene s = isolated_scene();
  const double r = 0.002, m = chainscope::testing::grain_mass(s, r);
  const auto law = sim::PairLaw::from(s.material("polyurethane"), s.material("polyurethane"), 1.0, 1.2);
  EXPECT_REL(o.contact_time, hertz_time(0.5 * m, 0.5 * r, law.e_star, v), 0.01);
  EXPECT_REL(o.rebound, 1.0, 1e-4);  // no damping: elastic to discretisation error
}

// Two speeds, and the study's dt and twice it.
INSTANTIATE_TEST_SUITE_P(SpeedsAndSteps, GrainGrainCollision,
                         ::testing::Combine(::testing::Values(0.01, 0.2), ::testing::Values(3.2e-6, 6.4e-6)));

// The relative error of the grain-grain rebound (e = 0.3) at dt, averaged over 8 phases of
// the first touch within a step (the gap moved by an eighth of a step's travel each time).
double mean_rebound_error(double v, double dt) {
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) sum += std::fabs(grain_grain(v, 0.3, dt, 2e-6 + 0.5 * v * dt * k / 8.0).rebound / 0.3 - 1.0);
  return sum / 8.0;
}

// The warning fraction of the Rayleigh time (sim/time_step.hpp, docs/physics.md section 7)
// separates steps that keep the rebound within 4 % from those that do not, at the speeds
// of the study's impacts.
TEST(TimeStepWarning, FractionOfTheRayleighTimeBoundsTheReboundError) {
  const sim::Scene s = isolated_scene();
  const double t_r = sim::rayleigh_time(0.002, s.material("polyurethane"));
  for (const double v : {0.01, 0.1}) {
    EXPECT_LT(mean_rebound_error(v, sim::kDtWarnFraction * t_r), 0.04) << "v = " << v;
    EXPECT_GT(mean_rebound_error(v, 0.5 * t_r), 0.04) << "v = " << v;
  }
}

class WallCollision : public ::testing::TestWithParam<double> {};

TEST_P(WallCollision, ReboundsWithNominalRestitution) {
  const double v = GetParam();
  sim::Scene s = isolated_scene();
  const double r = 0.0025;
  const double x0 = -0.05 + r + 2e-5;
  sim::World w(s, {{x0, 0.0, r, -v, 0.0}}, 3.2e-6);
  w.initialize();
  const Outcome o = collide(w, v, [](const sim::World& x) { return -x.grains().vx[0]; });
  EXPECT_REL(o.rebound, 0.7, 0.005);
  // Undamped: Hertz time with R* = r, m* = m for a wall.
  sim::Scene s1 = s;
  s1.contacts.grain_wall.restitution = 1.0;
  sim::World w1(s1, {{x0, 0.0, r, -v, 0.0}}, 3.2e-6);
  w1.initialize();
  const Outcome o1 = collide(w1, v, [](const sim::World& x) { return -x.grains().vx[0]; });
  EXPECT_REL(o1.contact_time, hertz_time(chainscope::testing::grain_mass(s, r), r, w1.grain_wall_law().e_star, v), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Speeds, WallCollision, ::testing::Values(0.01, 0.2));

class IntruderCollision : public ::testing::TestWithParam<double> {};

// The intruder is kinematic (at rest here) and m* uses its real mass, so the nominal e holds
// to sqrt(m*/m_grain): within 0.5% for the reference masses.
TEST_P(IntruderCollision, ReboundsWithNominalRestitution) {
  const double v = GetParam();
  sim::Scene s = isolated_scene();
  s.intruder.enabled = true;
  s.intruder.start = {0.0, 0.0};
  s.intruder.end = {0.01, 0.0};
  const double r = 0.002, ri = 0.008;
  sim::World w(s, {{ri + r + 2e-5, 0.0, r, -v, 0.0}}, 3.2e-6);
  w.set_intruder_moving(false);
  w.initialize();
  const Outcome o = collide(w, v, [](const sim::World& x) { return -x.grains().vx[0]; });
  EXPECT_REL(o.rebound, 0.7, 0.005);
  // Drag is the force of the grain on the intruder: along +x... zero after the contact opened.
  EXPECT_EQ(w.drag_x(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Speeds, IntruderCollision, ::testing::Values(0.01, 0.2));

// A grain driven into a wall past run.max_overlap stops the run with a message that names
// the wall by its side and its code (docs/errors.md, section 5.1).
TEST(WallBlowUp, NamesTheWallBySide) {
  sim::Scene s = isolated_scene(0.04);
  s.run.max_overlap = 0.05;
  const double r = 0.002;
  for (const auto& [x, y, vx, vy, side] : {std::tuple{-0.0175, 0.0, -2.0, 0.0, "the left wall (-1)"},
                                           std::tuple{0.0, 0.0175, 0.0, 2.0, "the top wall (-4)"}}) {
    sim::World w(s, {{x, y, r, vx, vy, 0.0}}, 1e-6);
    w.initialize(true);
    for (int k = 0; k < 20000 && !w.blow_up().detected; ++k) w.step(false);
    ASSERT_TRUE(w.blow_up().detected) << side;
    EXPECT_NE(w.blow_up().what.find(std::string("overlap of grain 0 with ") + side), std::string::npos)
        << w.blow_up().what;
  }
}
