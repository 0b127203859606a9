// The skips of docs/performance.md, section 1, other than sleeping are exact under the
// model: turning each one off (doing the work anyway) must give the same numbers to the
// last bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/same_run.hpp"
#include "common/test_scenes.hpp"
#include "sim/packing.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

using sim::GrainInit;
using sim::Scene;
using sim::World;

// A dense, agitated gas of grains in a 60 mm box: many contacts made and broken.
std::vector<GrainInit> agitated(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<GrainInit> g;
  while (g.size() < n) {
    const double r = g.size() % 2 ? 0.0025 : 0.002;
    GrainInit c{u(rng) * (0.03 - r), u(rng) * (0.03 - r), r, 0.2 * u(rng), 0.2 * u(rng), 50 * u(rng)};
    bool ok = true;
    for (const auto& o : g) ok = ok && std::hypot(o.x - c.x, o.y - c.y) > o.r + c.r;
    if (ok) g.push_back(c);
  }
  return g;
}

void run_pair(const Scene& a, const Scene& b, int steps, std::int64_t* builds_a = nullptr,
              std::int64_t* builds_b = nullptr) {
  const auto grains = agitated(80, 3);
  World wa(a, grains, 3.2e-6), wb(b, grains, 3.2e-6);
  wa.initialize(true);
  wb.initialize(true);
  std::size_t events = 0;
  for (int k = 0; k < steps; ++k) {
    wa.step(true);
    wb.step(true);
    ASSERT_EQ(wa.events().size(), wb.events().size()) << "step " << k;
    events += wa.events().size();
    wa.clear_events();
    wb.clear_events();
  }
  for (std::size_t k = 0; k < grains.size(); ++k) {
    ASSERT_EQ(wa.grains().x[k], wb.grains().x[k]) << "grain " << k;
    ASSERT_EQ(wa.grains().vy[k], wb.grains().vy[k]) << "grain " << k;
    ASSERT_EQ(wa.grains().omega[k], wb.grains().omega[k]) << "grain " << k;
  }
  const sim::Frame fa = wa.make_frame(0), fb = wb.make_frame(0);
  ASSERT_EQ(fa.contacts.size(), fb.contacts.size());
  for (std::size_t c = 0; c < fa.contacts.size(); ++c) {
    EXPECT_EQ(fa.contacts[c].normal_force, fb.contacts[c].normal_force);
    EXPECT_EQ(fa.contacts[c].tangential_force, fb.contacts[c].tangential_force);
  }
  EXPECT_GT(events, 100u);  // the run had contacts to get wrong
  if (builds_a) *builds_a = wa.neighbours().build_count();
  if (builds_b) *builds_b = wb.neighbours().build_count();
}

TEST(Skips, FrictionlessPairsWithoutTangentialWorkAreExact) {
  Scene on = testing::isolated_scene(0.06);
  on.contacts.grain_grain.friction = 0.0;
  on.contacts.grain_wall.friction = 0.0;
  Scene off = on;
  off.speed.frictionless_skip = false;
  run_pair(on, off, 20000);
}

TEST(Skips, NoBasalWorkAtScaleZeroIsExact) {
  Scene on = testing::isolated_scene(0.06);  // basal.scale = 0
  Scene off = on;
  off.speed.basal_skip = false;
  run_pair(on, off, 20000);
}

TEST(Skips, RebuildingOnlyAfterHalfASkinIsExactAndCounted) {
  Scene on = testing::isolated_scene(0.06);
  on.basal.scale = 1.0;
  Scene off = on;
  off.speed.skin_rebuild = false;
  std::int64_t builds_on = 0, builds_off = 0;
  run_pair(on, off, 20000, &builds_on, &builds_off);
  EXPECT_EQ(builds_off, 20001);  // every step, and the first build
  EXPECT_GT(builds_on, 1);
  EXPECT_LT(builds_on, builds_off / 20);
}

}  // namespace
}  // namespace chainscope

namespace chainscope {
namespace {

// With sleeping at its default threshold, the index lists of awake grains and active pairs
// are grown in place between full builds; rebuilding the neighbour list (and so the lists)
// every step must give the same run. (Two sleepers woken on the same step once kept their
// shared pair frozen until the next full build.)
TEST(Skips, SleepingListsGrownInPlaceEqualFreshOnes) {
  // The bench scene: the base case's physics in a 100 mm cell, the intruder at 2.7 mm/s.
  Scene on;
  on.cell.width = on.cell.height = 0.1;
  on.intruder.start = {-0.015, 0.0};
  on.intruder.end = {0.0, 0.0};
  Scene off = on;
  off.speed.skin_rebuild = false;
  const std::vector<GrainInit> grains = sim::generate_packing(on);
  World wa(on, grains, 3.2e-6), wb(off, grains, 3.2e-6);
  for (World* w : {&wa, &wb}) {
    w->set_intruder_moving(true);
    w->initialize(true);
  }
  for (int k = 1; k <= 80000; ++k) {
    wa.step(false);
    wb.step(false);
    ASSERT_EQ(wa.events().size(), wb.events().size()) << "step " << k;
    wa.clear_events();
    wb.clear_events();
  }
  for (std::size_t k = 0; k < grains.size(); ++k) {
    ASSERT_EQ(wa.grains().x[k], wb.grains().x[k]) << "grain " << k;
    ASSERT_EQ(wa.grains().omega[k], wb.grains().omega[k]) << "grain " << k;
  }
  EXPECT_GT(wa.wake_count(), 5);
  EXPECT_GT(wa.asleep_count(), 10u);
}

}  // namespace
}  // namespace chainscope

namespace chainscope {
namespace {

using testing::expect_same_run;
using Collected = testing::CollectedRun;

// The intruder pushed at 50 mm/s through a 100 mm cell of about 500 grains for 0.02 s
// (6,250 steps): frames every 1,563 steps (longer than Simulation::run's blocks of 1,024),
// drag samples every 219. `threads` 2 with every loop in parallel: the all-awake steps run
// in World::advance's one-region blocks.
Collected simulate(bool sleep, bool frame_skip, int threads) {
  Scene s = testing::pushed_cell_scene(-0.04, 0.02);
  s.speed.sleep = sleep;
  s.speed.frame_skip = frame_skip;
  sim::Simulation simulation(s, "", threads, 64);  // every loop in parallel from 64 items on
  simulation.prepare();
  Collected c;
  simulation.run(c);
  return c;
}

// speed.frame_skip = false records forces and builds a frame on every step, and steps the
// world one step at a time; on (the default), Simulation::run steps it in blocks up to the
// next frame and hands on each step's events and drag afterwards. The run must be the same,
// with sleeping off (every step in the one-region blocks) and on, and on 1 thread.
TEST(Skips, FrameSkipAndBlocksOfStepsAreExact) {
  for (const bool sleep : {false, true}) {
    SCOPED_TRACE(sleep ? "sleeping on" : "sleeping off");
    const Collected blocks = simulate(sleep, true, 2);
    expect_same_run(blocks, simulate(sleep, false, 2));
    expect_same_run(blocks, simulate(sleep, true, 1));
    EXPECT_EQ(blocks.frames.size(), 4u);  // time 0, then steps 1,563, 3,126 and 4,689
    EXPECT_EQ(blocks.drags.size(), 28u);  // every 219 steps of 6,250
    EXPECT_GT(blocks.events.size(), 50u);
    double drag = 0.0;
    for (const auto& d : blocks.drags) drag = std::max(drag, d.force_max);
    EXPECT_GT(drag, 0.0);
  }
}

}  // namespace
}  // namespace chainscope
