// "creep" along the path (`basal.creep_crossing = "path"`, docs/physics.md, section 6.3)
// against hand computation: where a velocity's path over a step enters the threshold disc,
// which grains it stops, the velocity a grain breaks out of creep with; and on whole runs,
// that a lone grain creeps and breaks out as under "step", and that a row of grains pushed
// by the intruder moves the same at the study's time step and at four times it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"
#include "sim/basal_friction.hpp"

using namespace chainscope;

namespace {

constexpr double kG = 9.81, kMuS = 0.7, kMuD = 0.4, kVt = 5e-4;
constexpr double kTc = 3.2e-6;  // the default creep time

sim::BasalLaw path_law() {
  sim::BasalLaw law{kMuD * kG, kMuS * kG, kVt, sim::BasalRule::kCreep, kTc};
  law.along_path = true;
  return law;
}

}  // namespace

TEST(CreepPath, ThresholdEntryIsWhereThePathFirstReachesVPrime) {
  double ex = 0.0, ey = 0.0;
  // Head on, from 2 v' to -2 v': enters at v', a quarter of the way.
  ASSERT_TRUE(sim::threshold_entry(2 * kVt, 0.0, -2 * kVt, 0.0, kVt, ex, ey));
  EXPECT_REL(ex, kVt, 1e-15);
  EXPECT_EQ(ey, 0.0);
  // Passing at 0.6 v' from the origin: enters where x = 0.8 v' (3-4-5).
  ASSERT_TRUE(sim::threshold_entry(3 * kVt, 0.6 * kVt, -3 * kVt, 0.6 * kVt, kVt, ex, ey));
  EXPECT_REL(ex, 0.8 * kVt, 1e-12);
  EXPECT_REL(ey, 0.6 * kVt, 1e-15);
  // Passing at 1.5 v': never inside.
  EXPECT_FALSE(sim::threshold_entry(3 * kVt, 1.5 * kVt, -3 * kVt, 1.5 * kVt, kVt, ex, ey));
  // Heading in but stopping short of the disc, or heading away from it.
  EXPECT_FALSE(sim::threshold_entry(3 * kVt, 0.0, 1.5 * kVt, 0.0, kVt, ex, ey));
  EXPECT_FALSE(sim::threshold_entry(1.5 * kVt, 0.0, 3 * kVt, 0.0, kVt, ex, ey));
  EXPECT_FALSE(sim::threshold_entry(3 * kVt, 0.0, 3 * kVt, 0.0, kVt, ex, ey));
}

// A grain whose velocity swings from +2 v' to -2 v' within the step (a bounce: the last
// step's kicks were -4 v') is below v' on the way. Under a load whose creep speed stays below v' it is stopped there, with static
// friction against the velocity it had when it came below v' (+x); under a load that would
// creep faster than v' it slides on, with dynamic friction against its velocity now (-x).
TEST(CreepPath, ABounceThroughZeroIsStoppedUnlessItsLoadWouldDriveItPastVPrime) {
  const sim::BasalLaw law = path_law();
  const double m = 5e-5, dt = 4 * kTc;
  const double weak = -0.5 * m * kVt / kTc;  // creep speed (|F| + mu_s m g) t_c / m < v'
  sim::CreepPathOutcome o = sim::apply_creep_along_path(law, m, -2 * kVt, 0.0, -4 * kVt, 0.0, false, weak, 0.0, dt);
  EXPECT_TRUE(o.held);
  EXPECT_FALSE(o.broke_out);
  EXPECT_REL(o.fx, weak - kMuS * kG * m, 1e-12);
  EXPECT_EQ(o.fy, 0.0);
  // "step" sees only the end of the path, -2 v', and lets it slide.
  EXPECT_FALSE(sim::apply_basal(law, m, -2 * kVt, 0.0, weak, 0.0).held);

  const double strong = -3.0 * m * kVt / kTc;
  o = sim::apply_creep_along_path(law, m, -2 * kVt, 0.0, -4 * kVt, 0.0, false, strong, 0.0, dt);
  EXPECT_FALSE(o.held);
  EXPECT_FALSE(o.broke_out);
  EXPECT_REL(o.fx, strong + kMuD * kG * m, 1e-12);
  // A path that stays outside v' slides as under every rule.
  o = sim::apply_creep_along_path(law, m, -2 * kVt, 2 * kVt, -4 * kVt, 0.0, false, weak, 0.0, dt);
  EXPECT_FALSE(o.held);
  EXPECT_REL(o.fx, weak + kMuD * kG * m / std::sqrt(2.0), 1e-12);
}

// A grain stopped on the last step at creep speed 0.4 v' whose load now gives 1.4 v' crossed
// v' at theta = 0.6 of the step: it ends the step at v' along its creep plus 0.4 dt of the
// sliding acceleration (F_c - mu_d m g u/|u|) / m.
TEST(CreepPath, BreakingOutEndsTheStepAtVPrimePlusTheSlideSinceTheCrossing) {
  const sim::BasalLaw law = path_law();
  const double m = 5e-5, dt = 4 * kTc;
  const double limit = kMuS * kG * m;
  const double f = limit + 1.4 * m * kVt / kTc;  // stop force 1.4 m v' / t_c
  const sim::CreepPathOutcome o =
      sim::apply_creep_along_path(law, m, 0.4 * kVt, 0.0, 0.0, 0.0, true, f, 0.0, dt);
  ASSERT_TRUE(o.broke_out);
  EXPECT_FALSE(o.held);
  const double slide = f - kMuD * kG * m;
  EXPECT_REL(o.fx, slide, 1e-12);
  EXPECT_REL(o.end_vx, kVt + 0.4 * dt * slide / m, 1e-12);
  EXPECT_EQ(o.end_vy, 0.0);
  // From rest (a sleeper woken on this step), the creep speed 0 to 1.4 v': theta = 1/1.4.
  const sim::CreepPathOutcome r = sim::apply_creep_along_path(law, m, 0.0, 0.0, 0.0, 0.0, true, f, 0.0, dt);
  ASSERT_TRUE(r.broke_out);
  EXPECT_REL(r.end_vx, kVt + (1.0 - 1.0 / 1.4) * dt * slide / m, 1e-12);
}

// The same break-out with the contact force at 60 degrees to the creep velocity: the grain
// ends the step at v' along the static-friction force F_s = F_c - mu_s m g u/|u| it crossed
// v' with (neither along u nor along F_c), plus 0.4 dt of the sliding force
// F_c - mu_d m g u/|u|.
TEST(CreepPath, BreakingOutStartsAlongTheStaticForceAtTheCrossing) {
  const sim::BasalLaw law = path_law();
  const double m = 5e-5, dt = 4 * kTc;
  const double limit = kMuS * kG * m, stop = 1.4 * m * kVt / kTc;
  const double c = 0.5, s = std::sqrt(3.0) / 2;
  // |f (c, s) - limit (1, 0)| = stop
  const double f = limit * c + std::sqrt(limit * limit * c * c - limit * limit + stop * stop);
  const double cx = f * c, cy = f * s;
  const sim::CreepPathOutcome o = sim::apply_creep_along_path(law, m, 0.4 * kVt, 0.0, 0.0, 0.0, true, cx, cy, dt);
  ASSERT_TRUE(o.broke_out);
  const double sx = cx - limit, sy = cy;
  EXPECT_REL(std::hypot(sx, sy), stop, 1e-12);
  const double slide_x = cx - kMuD * kG * m, slide_y = cy;
  EXPECT_REL(o.fx, slide_x, 1e-12);
  EXPECT_REL(o.fy, slide_y, 1e-12);
  EXPECT_REL(o.end_vx, kVt * sx / stop + 0.4 * dt * slide_x / m, 1e-12);
  EXPECT_REL(o.end_vy, kVt * sy / stop + 0.4 * dt * slide_y / m, 1e-12);
}

namespace {

sim::Scene path_scene(sim::CreepCrossing crossing) {
  sim::Scene s = chainscope::testing::isolated_scene(0.2);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCreep;
  s.basal.creep_crossing = crossing;
  s.speed.sleep = false;
  return s;
}

// Mean speed along x of a lone grain pushed by `force` along x, over `n` steps after 10.
double lone_creep_speed(const sim::Scene& s, double dt, double force, long n, bool& held) {
  sim::World w(s, {{0.0, 0.0, 0.002}}, dt);
  w.apply_force(0, force, 0.0);
  w.initialize();
  for (int k = 0; k < 10; ++k) w.step(false);
  const double x0 = w.grains().x[0];
  for (long k = 0; k < n; ++k) w.step(false);
  held = w.grains().held[0] != 0;
  return (w.grains().x[0] - x0) / (static_cast<double>(n) * dt);
}

}  // namespace

// On a lone grain under a constant load nothing crosses within a step, so "path" creeps at
// (F - mu_s m g) t_c / m below the break-out force at every dt, as "step" does.
TEST(CreepPath, ALoneGrainCreepsAtTheSameSpeedAsUnderStepAtEveryTimeStep) {
  const sim::Scene s = path_scene(sim::CreepCrossing::kPath);
  const double m = chainscope::testing::grain_mass(s, 0.002);
  const double limit = kMuS * kG * m;
  for (const double f : {0.5 * limit, 4.0 * limit, 0.98 * (limit + m * kVt / kTc)}) {
    for (const double dt : {kTc, 2 * kTc, 6 * kTc}) {
      bool held = false;
      const double v = lone_creep_speed(s, dt, f, 4000, held);
      EXPECT_REL(v, f > limit ? (f - limit) * kTc / m : f * kTc / m, 1e-9) << "F = " << f << ", dt = " << dt;
      EXPECT_TRUE(held);
    }
  }
  bool held = true;
  const double v = lone_creep_speed(s, 4 * kTc, 1.02 * (limit + m * kVt / kTc), 100, held);
  EXPECT_FALSE(held);
  EXPECT_GT(v, kVt);
}

namespace {

// Ten grains of 4 mm in a touching row, pushed from the left by the intruder at 10 mm/s:
// each is launched out of creep by the one behind, slides, and is caught again, many times
// over. Returns the grains' x at each of `times` (s), at time step dt.
std::vector<std::vector<double>> pushed_row(sim::CreepCrossing crossing, double dt, const std::vector<double>& times) {
  sim::Scene s = path_scene(crossing);
  s.cell.width = 0.060;
  s.cell.height = 0.020;
  s.intruder.enabled = true;
  s.intruder.start = {-0.020, 0.0};
  s.intruder.end = {0.0, 0.0};
  s.intruder.speed = 0.010;
  std::vector<sim::GrainInit> row;
  for (int k = 0; k < 10; ++k) row.push_back({-0.010 + 0.004 * k, 0.0, 0.002, 0.0, 0.0, 0.0});
  sim::World w(s, row, dt);
  w.set_intruder_moving(true);
  w.initialize(true);
  std::vector<std::vector<double>> x;
  long done = 0;
  for (const double t : times) {
    for (const long steps = std::lround(t / dt); done < steps; ++done) w.step(false);
    x.emplace_back(w.grains().x.begin(), w.grains().x.begin() + 10);
  }
  return x;
}

// The row's x after 0.0192 s.
std::vector<double> pushed_row(sim::CreepCrossing crossing, double dt) { return pushed_row(crossing, dt, {0.0192}).front(); }

double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::fabs(a[k] - b[k]));
  return d;
}

}  // namespace

// The row at 4 t_c against t_c: "path" moves it the same to within 2 um (1.4 um, where the
// grains have moved by up to 0.3 mm), "step" differs by more than 5 um (9.6 um): it misses
// grains that come below v' between two steps and stops grains whose load drives them
// straight out again. (This row does not tell the break-out timing apart; the next test does.)
TEST(CreepPath, APushedRowMovesTheSameAtFourTimesTheCreepTime) {
  const std::vector<double> path = pushed_row(sim::CreepCrossing::kPath, kTc);
  std::vector<double> start;
  for (int k = 0; k < 10; ++k) start.push_back(-0.010 + 0.004 * k);
  EXPECT_GT(largest_difference(path, start), 2e-4);  // the row has moved
  const double d_path = largest_difference(path, pushed_row(sim::CreepCrossing::kPath, 4 * kTc));
  const double d_step = largest_difference(pushed_row(sim::CreepCrossing::kStep, kTc),
                                           pushed_row(sim::CreepCrossing::kStep, 4 * kTc));
  EXPECT_LT(d_path, 2e-6);
  EXPECT_GT(d_step, 5e-6);
}

// Against the row at t_c / 16, the error of "path" at t_c, 2 t_c and 4 t_c doubles with each
// doubling of dt, at two times (0.0192 s and 0.03 s): first order, as the velocity update
// is. Measured: 0.41, 0.82, 1.79 um and 0.88, 1.77, 3.82 um (ratios 2.0-2.2). Without the
// break-out timing (a grain that breaks out ends the step with the normal half kick) the
// errors are 0.35, 0.74, 0.74 um and 0.76, 1.59, 2.06 um (ratios 1.0-2.1): smaller at some
// rungs, but the break-outs' late starts do not shrink with dt, and by 0.045 s the row at
// 4 t_c is a different run (176 um; with the timing 5.4 um).
TEST(CreepPath, APushedRowConvergesAtFirstOrderInTheTimeStep) {
  const std::vector<double> times = {0.0192, 0.030};
  const auto reference = pushed_row(sim::CreepCrossing::kPath, kTc / 16, times);
  std::vector<std::vector<double>> error(times.size());
  for (const double dt : {kTc, 2 * kTc, 4 * kTc}) {
    const auto x = pushed_row(sim::CreepCrossing::kPath, dt, times);
    for (std::size_t i = 0; i < times.size(); ++i) error[i].push_back(largest_difference(x[i], reference[i]));
  }
  for (std::size_t i = 0; i < times.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "t = " << times[i] << " s");
    EXPECT_GT(error[i][0], 1e-7);  // the error is far above round-off
    for (std::size_t j = 1; j < error[i].size(); ++j) {
      EXPECT_GT(error[i][j] / error[i][j - 1], 1.6);
      EXPECT_LT(error[i][j] / error[i][j - 1], 2.6);
    }
  }
}
