// Sleeping (docs/performance.md, section 1.1): with both thresholds at zero a grain sleeps
// only when it is exactly at rest (held, omega = 0, torque = 0), so a run with sleeping
// must give the same state, the same frames and the same events to the last bit as a run
// without it; and each wake-up rule (a contact made, a load above static friction, a
// torque) must fire on time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "common/test_scenes.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

using sim::GrainInit;
using sim::Scene;
using sim::World;

Scene sleep_scene(bool sleep, bool exact) {
  Scene s = testing::isolated_scene(0.08);
  s.basal.scale = 1.0;
  // Sleeping as docs/performance.md, section 1.1, states it: a still grain is held by the
  // "coulomb" rule (under "stop" and "creep" only grains without contact force sleep).
  s.basal.rule = sim::BasalRule::kCoulomb;
  s.speed.sleep = sleep;
  if (exact) s.speed.sleep_speed = 0.0;
  s.speed.sleep_delay = 2e-4;
  return s;
}

// Bitwise equality of every grain's state and of the frame (call right after a recorded step:
// the frame's forces are those of the last recorded evaluation).
void expect_same_state(const World& a, const World& b) {
  const auto& ga = a.grains();
  const auto& gb = b.grains();
  ASSERT_EQ(ga.size(), gb.size());
  for (std::size_t k = 0; k < ga.size(); ++k) {
    ASSERT_EQ(ga.x[k], gb.x[k]) << "grain " << k;
    ASSERT_EQ(ga.y[k], gb.y[k]) << "grain " << k;
    ASSERT_EQ(ga.vx[k], gb.vx[k]) << "grain " << k;
    ASSERT_EQ(ga.vy[k], gb.vy[k]) << "grain " << k;
    ASSERT_EQ(ga.omega[k], gb.omega[k]) << "grain " << k;
    ASSERT_EQ(ga.angle[k], gb.angle[k]) << "grain " << k;
  }
  const sim::Frame fa = a.make_frame(0), fb = b.make_frame(0);
  ASSERT_EQ(fa.contacts.size(), fb.contacts.size());
  for (std::size_t c = 0; c < fa.contacts.size(); ++c) {
    EXPECT_EQ(fa.contacts[c].body_a, fb.contacts[c].body_a);
    EXPECT_EQ(fa.contacts[c].body_b, fb.contacts[c].body_b);
    EXPECT_EQ(fa.contacts[c].normal_force, fb.contacts[c].normal_force);
    EXPECT_EQ(fa.contacts[c].tangential_force, fb.contacts[c].tangential_force);
  }
  EXPECT_EQ(fa.position, fb.position);
  EXPECT_EQ(fa.velocity, fb.velocity);
}

void expect_same_events(const World& a, const World& b) {
  ASSERT_EQ(a.events().size(), b.events().size());
  for (std::size_t e = 0; e < a.events().size(); ++e) {
    EXPECT_EQ(a.events()[e].step, b.events()[e].step);
    EXPECT_EQ(a.events()[e].body_a, b.events()[e].body_a);
    EXPECT_EQ(a.events()[e].body_b, b.events()[e].body_b);
    EXPECT_EQ(a.events()[e].kind, b.events()[e].kind);
  }
}

Scene intruder_scene(bool sleep, bool exact) {
  Scene s = sleep_scene(sleep, exact);
  s.intruder.enabled = true;
  s.intruder.start = {-0.03, 0.0};
  s.intruder.end = {0.03, 0.0};
  s.intruder.speed = 0.1;
  return s;
}

TEST(Sleeping, ZeroThresholdsGiveTheSameRunToTheLastBit) {
  const auto grains = testing::sparse_grains(120, 0.036);
  World on(intruder_scene(true, true), grains, 3.2e-6), off(intruder_scene(false, true), grains, 3.2e-6);
  for (World* w : {&on, &off}) {
    w->set_intruder_moving(true);
    w->initialize(true);
  }
  std::size_t most_asleep = 0;
  std::int64_t events = 0;
  for (int k = 1; k <= 60000; ++k) {
    const bool record = k % 5000 == 0 || k == 60000;
    on.step(record);
    off.step(record);
    ASSERT_FALSE(on.blow_up().detected);
    expect_same_events(on, off);
    events += static_cast<std::int64_t>(on.events().size());
    on.clear_events();
    off.clear_events();
    most_asleep = std::max(most_asleep, on.asleep_count());
    if (record) expect_same_state(on, off);
  }
  EXPECT_EQ(on.drag_x(), off.drag_x());
  // The test means something only if grains slept, were woken, and contacts happened.
  EXPECT_GT(most_asleep, grains.size() / 2);
  EXPECT_GT(on.wake_count(), 5);
  EXPECT_GT(events, 10);
  EXPECT_LT(on.awake_grain_steps(), off.awake_grain_steps() / 2);
}

// Two grains at rest, touching by a nanometre; returns a world where both sleep.
World touching_pair(bool sleep, double dx_gap) {
  const double r = 0.002;
  std::vector<GrainInit> g{{0.0, 0.0, r, 0, 0, 0}, {2 * r - dx_gap, 0.0, r, 0, 0, 0}};
  World w(sleep_scene(sleep, true), g, 3.2e-6);
  w.initialize(true);
  for (int k = 0; k < 400; ++k) w.step(false);
  return w;
}

TEST(Sleeping, ALoadAboveStaticFrictionWakesASleeperThroughAnOldContact) {
  World on = touching_pair(true, 1e-9), off = touching_pair(false, 1e-9);
  ASSERT_EQ(on.asleep_count(), 2u);
  ASSERT_EQ(on.contact_count(), 1u);
  expect_same_state(on, off);
  // Push grain 0 into grain 1: their contact exists already, so grain 1 can only wake
  // when its load exceeds mu_s m g.
  for (World* w : {&on, &off}) {
    w->wake(0);
    w->grains().vx[0] = 0.05;
  }
  int woke_at = -1;
  for (int k = 0; k < 4000; ++k) {
    on.step(k == 3999);
    off.step(k == 3999);
    if (woke_at < 0 && !on.grains().asleep[1]) woke_at = k;
    if (woke_at < 0) {
      ASSERT_TRUE(on.events().empty());  // no contact made or broken woke it
    }
  }
  EXPECT_GE(woke_at, 0);
  EXPECT_GT(on.grains().x[1], 4e-3 - 1e-9 + 1e-6);  // it moved
  expect_same_state(on, off);
}

TEST(Sleeping, ATorqueWakesASleeperBeforeAnyLoadCould) {
  World on = touching_pair(true, 1e-6), off = touching_pair(false, 1e-6);
  ASSERT_EQ(on.asleep_count(), 2u);
  // Grain 1 slides past grain 0 along the contact's tangent: the tangential force turns 0.
  for (World* w : {&on, &off}) {
    w->wake(1);
    w->grains().vy[1] = 0.002;
  }
  int woke_at = -1;
  for (int k = 0; k < 2000; ++k) {
    on.step(k == 1999);
    off.step(k == 1999);
    if (woke_at < 0 && !on.grains().asleep[0]) woke_at = k;
  }
  ASSERT_GE(woke_at, 0);
  EXPECT_LE(woke_at, 1);  // the first step with a tangential force
  EXPECT_NE(off.grains().omega[0], 0.0);
  expect_same_state(on, off);
}

TEST(Sleeping, DefaultThresholdsPutAQuietPackingToSleepAndKeepItsForces) {
  const auto grains = testing::sparse_grains(150, 0.036);
  Scene s = sleep_scene(true, false);
  s.speed.sleep_delay = 0.005;
  World w(s, grains, 3.2e-6);
  w.initialize(true);
  for (int k = 0; k < 4000; ++k) w.step(false);
  EXPECT_EQ(w.asleep_count(), grains.size());
  const std::int64_t before = w.awake_grain_steps();
  for (int k = 0; k < 1000; ++k) w.step(false);
  EXPECT_EQ(w.awake_grain_steps(), before);  // nobody integrated
  for (std::size_t k = 0; k < grains.size(); ++k) {
    EXPECT_EQ(w.grains().x[k], grains[k].x);
    EXPECT_EQ(w.grains().vx[k], 0.0);
  }
}

TEST(Sleeping, FrozenContactForcesStayInTheFramesAndSurviveARebuild) {
  // A chain of three touching grains pressed by a fourth that keeps moving: the two far
  // grains sleep with their contact loaded; a neighbour rebuild must keep its force.
  const double r = 0.002;
  std::vector<GrainInit> g{{0.0, 0.0, r, 0, 0, 0}, {2 * r - 2e-7, 0.0, r, 0, 0, 0}, {0.0, 0.03, r, 0, 0, 0}};
  Scene s = sleep_scene(true, true);
  World w(s, g, 3.2e-6);
  w.initialize(true);
  for (int k = 0; k < 400; ++k) w.step(k == 399);
  ASSERT_EQ(w.asleep_count(), 3u);
  const sim::Frame f0 = w.make_frame(0);
  ASSERT_EQ(f0.contacts.size(), 1u);
  EXPECT_GT(f0.contacts[0].normal_force, 0.0f);
  // Grain 2 travels far enough to force rebuilds; the sleeping pair is never re-evaluated.
  w.wake(2);
  w.grains().vx[2] = 0.3;
  const std::int64_t builds = w.neighbours().build_count();
  for (int k = 0; k < 2000; ++k) w.step(k == 1999);
  ASSERT_GT(w.neighbours().build_count(), builds);
  const sim::Frame f1 = w.make_frame(1);
  ASSERT_EQ(f1.contacts.size(), 1u);
  EXPECT_EQ(f1.contacts[0].normal_force, f0.contacts[0].normal_force);
  EXPECT_EQ(w.grains().asleep[0] + w.grains().asleep[1], 2);
}

// Under "creep" along the path, a sleeper woken by a contact starts from what the path keeps
// of it (held, the last step's force zero, v = 0): exactly the state of a grain that stayed
// awake at rest, so both move on alike, to the last bit, until one of them could sleep again.
TEST(Sleeping, UnderCreepAlongThePathAWokenSleeperMovesAsTheGrainThatStayedAwake) {
  const double r = 0.002;
  // A at rest; B 1 mm away, sliding into it at 1 m/s (above v': it never sleeps first), hard
  // enough that A breaks out of creep on the first step of the contact, where the path
  // times the break-out of a grain that was stopped (docs/physics.md, section 6.3).
  const std::vector<GrainInit> g{{0.0, 0.0, r, 0, 0, 0}, {-2 * r - 1e-3, 0.0, r, 1.0, 0, 0}};
  const auto scene = [](bool sleep) {
    Scene s = sleep_scene(sleep, true);
    s.basal.rule = sim::BasalRule::kCreep;
    s.basal.creep_crossing = sim::CreepCrossing::kPath;
    return s;
  };
  World on(scene(true), g, 3.2e-6), off(scene(false), g, 3.2e-6);
  on.initialize(true);
  off.initialize(true);
  bool slept = false, woke = false;
  int compared = 0;
  for (int k = 1; k <= 20000; ++k) {
    on.step(false);
    off.step(false);
    slept = slept || on.grains().asleep[0];
    if (slept && !on.grains().asleep[0]) woke = true;
    if (woke && on.asleep_count() > 0) break;  // a grain fell asleep again: sleeping's own error from here
    ASSERT_EQ(on.grains().x[0], off.grains().x[0]) << "step " << k;
    ASSERT_EQ(on.grains().vx[0], off.grains().vx[0]) << "step " << k;
    ASSERT_EQ(on.grains().x[1], off.grains().x[1]) << "step " << k;
    ASSERT_EQ(on.grains().vx[1], off.grains().vx[1]) << "step " << k;
    compared += woke;
  }
  ASSERT_TRUE(woke);
  EXPECT_GT(compared, 100);
  EXPECT_GT(on.grains().x[0], 1e-5);  // A was pushed along
}

}  // namespace
}  // namespace chainscope
