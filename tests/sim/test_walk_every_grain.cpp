// A step with sleepers may run its loops over every grain instead of the awake lists
// (`speed.walk_all`, docs/performance.md, section 1.2) while no sleeper touches anything:
// the run must be the lists' run to the last bit, on one thread and on two.
#include <gtest/gtest.h>

#include "common/same_run.hpp"
#include "common/test_scenes.hpp"
#include "sim/simulation.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

using sim::Scene;

// Everything a run hands on, and its summary.
struct Collected {
  testing::CollectedRun run;
  sim::RunSummary summary;
};

// The intruder pushed at 50 mm/s into a 100 mm cell of about 500 grains at phi = 0.8 for
// 0.03 s, with sleeping on: under "creep" the grains that touch nothing fall asleep during
// the relaxation (about half of them), and the front wakes some of them.
Scene pushed_cell(sim::BasalRule rule, bool walk_all) {
  Scene s = testing::pushed_cell_scene(-0.03, 0.03);
  s.grains.packing_fraction = 0.8;
  s.basal.rule = rule;
  s.speed.sleep = true;
  s.speed.walk_all = walk_all;
  return s;
}

Collected simulate(const Scene& s, int threads) {
  sim::Simulation simulation(s, "", threads, 64);  // every loop in parallel from 64 items on
  simulation.prepare();
  Collected c;
  c.summary = simulation.run(c.run);
  return c;
}

void expect_same_run(const Collected& a, const Collected& b) {
  testing::expect_same_run(a.run, b.run);
  EXPECT_EQ(a.summary.awake_fraction, b.summary.awake_fraction);
  EXPECT_EQ(a.summary.wakes, b.summary.wakes);
  EXPECT_EQ(a.summary.neighbour_builds, b.summary.neighbour_builds);
}

TEST(WalkEveryGrain, UnderCreepTheWalkOverEveryGrainIsTheListsRunToTheLastBit) {
  const Collected lists = simulate(pushed_cell(sim::BasalRule::kCreep, false), 1);
  EXPECT_EQ(lists.summary.walked_steps, 0);
  // Some grains sleep and some sleepers wake while the front advances.
  EXPECT_LT(lists.summary.awake_fraction, 0.95);
  EXPECT_GT(lists.summary.awake_fraction, 0.3);
  EXPECT_GT(lists.summary.wakes, 20);
  for (const int threads : {1, 2}) {
    SCOPED_TRACE(threads == 1 ? "one thread" : "two threads");
    const Collected walk = simulate(pushed_cell(sim::BasalRule::kCreep, true), threads);
    // About half the steps on one thread, three quarters on two (more than 0.5 / T awake).
    EXPECT_GT(walk.summary.walked_steps, walk.summary.steps / 3);
    expect_same_run(lists, walk);
  }
}

// Two grains at rest, touching by `overlap` (none if negative: apart), and three that keep
// moving once all five have fallen asleep: more than half the grains are awake (on one
// thread the step walks every grain from there), and it walks only while the sleepers
// touch nothing.
std::int64_t walked_steps_beside(double overlap) {
  const double r = 0.002;
  std::vector<sim::GrainInit> g{{0.0, 0.0, r, 0, 0, 0},
                                {2 * r - overlap, 0.0, r, 0, 0, 0},
                                {-0.02, 0.03, r, 0, 0, 0},
                                {0.0, 0.03, r, 0, 0, 0},
                                {0.02, 0.03, r, 0, 0, 0}};
  Scene s = testing::isolated_scene(0.08);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;  // holds the touching pair with its load
  s.speed.sleep = true;
  s.speed.sleep_speed = 0.0;
  s.speed.sleep_delay = 2e-4;
  sim::World w(s, g, 3.2e-6);
  w.initialize(true);
  for (int k = 0; k < 400; ++k) w.step(false);
  EXPECT_EQ(w.asleep_count(), 5u);
  EXPECT_EQ(w.walked_steps(), 0);  // nobody awake
  for (const std::size_t k : {2u, 3u, 4u}) {
    w.wake(k);
    w.grains().vx[k] = 0.3;
  }
  for (int k = 0; k < 2000; ++k) w.step(false);
  EXPECT_EQ(w.grains().asleep[0] + w.grains().asleep[1], 2);
  return w.walked_steps();
}

TEST(WalkEveryGrain, SleepersThatTouchKeepTheLists) {
  EXPECT_EQ(walked_steps_beside(2e-7), 0);
  // The same grains apart: the sleepers touch nothing, and every step from the wake-ups on
  // walks them (each World::step is a block of its own, decided afresh).
  EXPECT_EQ(walked_steps_beside(-1e-4), 2000);
}

}  // namespace
}  // namespace chainscope
