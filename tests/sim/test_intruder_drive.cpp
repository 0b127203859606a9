// Intruder drives (docs/physics.md, section 1) against their closed forms: a constant force
// on a free intruder (uniform acceleration F/m - mu_iw g, which velocity Verlet integrates
// exactly); a spring whose far end moves at V0 (stuck until k V0 t reaches mu_iw m g, then
// v = V0 (1 - cos w tau) with w = sqrt(k/m) in each slip, so the mean speed is V0 and the
// mean stretch mu_iw m g / k); and stick-slip against a grain held by static friction (the
// spring force climbs to (mu_iw m_int + mu_s m_g) g, where the pair breaks loose).
#include <gtest/gtest.h>

#include <cmath>

#include "common/test_scenes.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

using sim::GrainInit;
using sim::Scene;
using sim::World;

constexpr double kDt = 3.2e-6;

// An intruder alone on the floor (one grain far away in a corner, held by its friction),
// driven from (-0.15, 0) towards (0.15, 0).
Scene drive_scene(sim::IntruderDrive drive) {
  Scene s = testing::isolated_scene(0.4);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;
  s.intruder.enabled = true;
  s.intruder.start = {-0.15, 0.0};
  s.intruder.end = {0.15, 0.0};
  s.intruder.drive = drive;
  return s;
}

const std::vector<GrainInit> kFarGrain{{0.18, 0.18, 0.002, 0, 0, 0}};

// Position along the path and velocity along it, from the frame.
struct AlongPath {
  double x, v, drive_force;
};
AlongPath along(const World& w, const Scene& s) {
  const sim::Frame f = w.make_frame(0);
  return {f.intruder_position[0] - s.intruder.start.x(), f.intruder_velocity[0], f.intruder_drive_force};
}

double floor_friction(const World& w, const Scene& s) {
  return s.basal.scale * s.basal.intruder_dynamic * s.basal.gravity * w.intruder_mass();
}

TEST(IntruderDrive, ConstantForceAcceleratesAtForceOverMassLessFloorFriction) {
  Scene s = drive_scene(sim::IntruderDrive::kForce);
  s.intruder.force = 0.2;
  World w(s, kFarGrain, kDt);
  w.set_intruder_moving(true);
  w.initialize(true);
  const double a = (s.intruder.force - floor_friction(w, s)) / w.intruder_mass();
  ASSERT_GT(a, 0.0);
  for (int k = 1; k <= 40000; ++k) {
    w.step(false);
    if (k % 5000 != 0) continue;
    const double t = k * kDt;
    const AlongPath p = along(w, s);
    EXPECT_NEAR(p.v, a * t, 1e-9 * a * t) << "step " << k;
    EXPECT_NEAR(p.x, 0.5 * a * t * t, 1e-9 * a * t * t) << "step " << k;
    EXPECT_EQ(p.drive_force, s.intruder.force);
  }
  EXPECT_NEAR(w.intruder().vy, 0.0, 0.0) << "guided along its path";
}

TEST(IntruderDrive, ForceBelowFloorFrictionLeavesTheIntruderAtRest) {
  Scene s = drive_scene(sim::IntruderDrive::kForce);
  World probe(s, kFarGrain, kDt);
  s.intruder.force = 0.9 * floor_friction(probe, s);
  World w(s, kFarGrain, kDt);
  w.set_intruder_moving(true);
  w.initialize(true);
  for (int k = 0; k < 20000; ++k) w.step(false);
  EXPECT_EQ(along(w, s).x, 0.0);
  EXPECT_EQ(along(w, s).v, 0.0);
}

TEST(IntruderDrive, SpringSticksThenSlipsAtTheDriveSpeedOnAverage) {
  Scene s = drive_scene(sim::IntruderDrive::kSpring);
  s.intruder.spring_stiffness = 50.0;
  s.intruder.speed = 0.01;
  World w(s, kFarGrain, kDt);
  w.set_intruder_moving(true);
  w.initialize(true);
  const double m = w.intruder_mass(), k = s.intruder.spring_stiffness, v0 = s.intruder.speed;
  const double friction = floor_friction(w, s);
  const double t0 = friction / (k * v0);  // the spring reaches the floor's hold
  const double omega = std::sqrt(k / m), period = 2.0 * M_PI / omega;
  const auto steps_to = [](double t) { return static_cast<long>(std::llround(t / kDt)); };

  // Stuck until t0.
  long step = 0;
  for (; step < steps_to(0.98 * t0); ++step) w.step(false);
  EXPECT_EQ(along(w, s).x, 0.0) << "moved before the spring reached mu_iw m g";
  // The first slip: v = V0 (1 - cos w (t - t0)).
  double worst = 0.0;
  for (; step < steps_to(t0 + 0.95 * period); ++step) {
    w.step(false);
    const double t = (step + 1) * kDt;
    if (t < t0) continue;
    worst = std::max(worst, std::fabs(along(w, s).v - v0 * (1.0 - std::cos(omega * (t - t0)))));
  }
  // Below v' the "coulomb" rule holds the intruder once the spring is below mu_iw m g: the
  // slip ends up to v' early.
  EXPECT_LT(worst, s.basal.threshold_speed + 0.01 * v0) << "the first slip departs from V0 (1 - cos w tau)";
  // Over many cycles: mean speed V0, mean stretch mu_iw m g / k.
  for (; step < steps_to(t0 + 2.0 * period); ++step) w.step(false);
  const double x0 = along(w, s).x, t_from = step * kDt;
  double stretch_sum = 0.0;
  long samples = 0;
  const long end = steps_to(t0 + 12.0 * period);
  for (; step < end; ++step) {
    w.step(false);
    stretch_sum += along(w, s).drive_force / k;
    ++samples;
  }
  const double mean_speed = (along(w, s).x - x0) / (step * kDt - t_from);
  EXPECT_NEAR(mean_speed, v0, 0.01 * v0);
  EXPECT_NEAR(stretch_sum / samples, friction / k, 0.01 * friction / k);
}

TEST(IntruderDrive, StickSlipAgainstAGrainHeldByStaticFriction) {
  Scene s = drive_scene(sim::IntruderDrive::kSpring);
  s.intruder.spring_stiffness = 5.0;
  s.intruder.speed = 0.002;
  // A light intruder with little floor friction, so the grain's hold counts.
  s.intruder.material = "polyurethane";
  s.basal.intruder_dynamic = 0.02;
  const double r_int = 0.5 * s.intruder.diameter, r = 0.0025;
  // The grain in front of the intruder, touching it (an overlap of 0.1 um), so the spring
  // loads the pair quasi-statically.
  const std::vector<GrainInit> grain{{-0.15 + r_int + r - 1e-7, 0.0, r, 0, 0, 0}};
  World w(s, grain, kDt);
  w.set_intruder_moving(true);
  w.initialize(true);
  const double m_g = w.grains().mass[0];
  const double hold = floor_friction(w, s) + s.basal.grain_static * s.basal.gravity * m_g;
  const double x_grain = w.grains().x[0];
  double peak = 0.0;
  long step = 0;
  bool moved = false;
  for (; step < 3000000 && !moved; ++step) {
    w.step(false);
    moved = w.grains().x[0] != x_grain;
    if (!moved) peak = std::max(peak, along(w, s).drive_force);
  }
  ASSERT_TRUE(moved) << "the grain never broke loose";
  EXPECT_NEAR(peak, hold, 0.03 * hold) << "the spring force where the pair broke loose";
  // The slip relaxes the spring, and the pair sticks again.
  double lowest = peak;
  bool stuck_again = false;
  for (long k = 0; k < 2000000 && !stuck_again; ++k, ++step) {
    w.step(false);
    lowest = std::min(lowest, along(w, s).drive_force);
    stuck_again = lowest < 0.9 * peak && along(w, s).v == 0.0 && w.grains().vx[0] == 0.0;
  }
  EXPECT_TRUE(stuck_again) << "no stick after the slip (lowest spring force " << lowest << " N, peak " << peak << " N)";
}

}  // namespace
}  // namespace chainscope
