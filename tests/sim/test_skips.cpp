// The skips of SPEC 7 other than sleeping are exact under the model: turning each one off
// (doing the work anyway) must give the same numbers to the last bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/test_scenes.hpp"
#include "sim/packing.hpp"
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
