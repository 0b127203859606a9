// The work a step reports (World::work, printed by `chainscope simulate` as "per step"):
// grains finished, candidate grain pairs tested, contacts evaluated, counted on hand-built
// scenes whose lists are known.
#include <gtest/gtest.h>

#include "common/test_scenes.hpp"
#include "sim/world.hpp"

namespace chainscope {
namespace {

using sim::Scene;

constexpr double kR = 0.002;

constexpr int kRow = 10;

// A row of ten grains, each touching the next by 2e-7 m and held by static friction (a
// contact force of about 1.5e-5 N, far below mu_s m g), and an eleventh 20 mm away from
// all: nine candidate pairs (the next but one is 8 mm away, beyond the skin), all touching.
std::vector<sim::GrainInit> row_and_loner() {
  std::vector<sim::GrainInit> g;
  for (int k = 0; k < kRow; ++k) g.push_back({-0.02 + k * (2 * kR - 2e-7), 0.0, kR, 0, 0, 0});
  g.push_back({0.0, 0.02, kR, 0, 0, 0});
  return g;
}

Scene held_scene(bool sleep) {
  Scene s = testing::isolated_scene(0.08);
  s.basal.scale = 1.0;
  s.basal.rule = sim::BasalRule::kCoulomb;
  s.speed.sleep = sleep;
  s.speed.sleep_speed = 0.0;
  s.speed.sleep_delay = 2e-4;
  return s;
}

// The work of the next `steps` steps of w.
sim::StepWork work_over(sim::World& w, int steps) {
  const sim::StepWork before = w.work();
  for (int k = 0; k < steps; ++k) w.step(false);
  return w.work() - before;
}

sim::StepWork work_of(int steps, const Scene& s, int threads) {
  sim::World w(s, row_and_loner(), 3.2e-6);
  w.set_threading({threads, 1});  // every loop on every thread from one item on
  w.initialize(true);
  EXPECT_EQ(w.neighbours().pairs().size(), kRow - 1u);
  const sim::StepWork work = work_over(w, steps);
  EXPECT_EQ(w.contact_count(), kRow - 1u);  // still touching
  return work;
}

TEST(StepWork, EveryGrainAwakeFinishesEveryGrainAndEvaluatesEveryTouchingPair) {
  for (const int threads : {1, 2}) {  // on two, each thread counts its share of the pairs
    SCOPED_TRACE(threads);
    const sim::StepWork w = work_of(50, held_scene(false), threads);
    EXPECT_EQ(w.steps, 50);
    EXPECT_EQ(w.grains_finished, (kRow + 1) * 50);
    EXPECT_EQ(w.pairs_tested, (kRow - 1) * 50);
    EXPECT_EQ(w.contacts_evaluated, (kRow - 1) * 50);
  }
}

TEST(StepWork, GrainsAsleepCostNothing) {
  Scene s = held_scene(true);
  sim::World w(s, row_and_loner(), 3.2e-6);
  w.initialize(true);
  for (int k = 0; k < 400; ++k) w.step(false);
  ASSERT_EQ(w.asleep_count(), kRow + 1u);
  const sim::StepWork asleep = work_over(w, 100);
  EXPECT_EQ(asleep.steps, 100);
  EXPECT_EQ(asleep.grains_finished, 0);
  EXPECT_EQ(asleep.pairs_tested, 0);
  EXPECT_EQ(asleep.contacts_evaluated, 0);

  // The loner woken and moving: it is finished alone, and its pair-free lists test nothing.
  w.wake(kRow);
  w.grains().vx[kRow] = 0.01;
  const sim::StepWork loner = work_over(w, 10);
  EXPECT_EQ(loner.grains_finished, 10);
  EXPECT_EQ(loner.pairs_tested, 0);
  EXPECT_EQ(loner.contacts_evaluated, 0);

  // The first grain of the row woken too: it and the sleeper it touches are finished (the
  // sleeper's wake-up tested), and their one pair is tested and evaluated.
  w.wake(0);
  const sim::StepWork end = work_over(w, 10);
  EXPECT_EQ(end.grains_finished, 10 * 3);
  EXPECT_EQ(end.pairs_tested, 10);
  EXPECT_EQ(end.contacts_evaluated, 10);
  EXPECT_EQ(w.asleep_count(), kRow - 1u);  // the held row's load does not wake grain 1
}

}  // namespace
}  // namespace chainscope
