// HotArray: the data of every array the step streams through start on a cache line and
// own a gap of at least a page (4096 bytes, as far as the measured prefetches ran) after
// their end; memory_bytes counts the gaps.
#include "sim/hot_array.hpp"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdint>

#include "common/test_scenes.hpp"

using namespace chainscope;
using sim::CacheLineAllocator;
using sim::HotArray;

namespace {

constexpr std::size_t kPage = 4096;

bool on_a_line(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % 64 == 0; }

}  // namespace

TEST(HotArray, StartsOnACacheLineAndOwnsTheGapAfterIt) {
  for (const std::size_t n : {1u, 7u, 8u, 1000u, 7925u, 100000u}) {
    HotArray<double> d(n, 1.0);
    HotArray<std::uint8_t> b(n, 1);
    EXPECT_TRUE(on_a_line(d.data())) << n;
    EXPECT_TRUE(on_a_line(b.data())) << n;
    // The gap is part of the allocation, so no other array can start inside it (glibc
    // reports the usable size of an aligned allocation too).
    EXPECT_GE(malloc_usable_size(d.data()), n * sizeof(double) + kPage) << n;
    EXPECT_GE(malloc_usable_size(b.data()), n + kPage) << n;
    EXPECT_EQ(sim::allocated_bytes(d), d.capacity() * sizeof(double) + CacheLineAllocator<double>::kGap);
  }
  EXPECT_EQ(sim::allocated_bytes(HotArray<double>{}), 0u);
  EXPECT_EQ(sim::allocated_bytes(std::vector<double>(10)), 10 * sizeof(double));
}

TEST(HotArray, TheWorldsHotArraysUseIt) {
  sim::Scene s = chainscope::testing::isolated_scene(0.05);
  std::vector<sim::GrainInit> grains;
  for (int k = 0; k < 20; ++k) grains.push_back({-0.02 + 0.0051 * (k % 8), -0.02 + 0.0051 * (k / 8), 0.0025});
  sim::World w(s, grains, 3.2e-6);
  w.initialize();
  const sim::GrainStore& g = w.grains();
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.omega, &g.fx, &g.fy, &g.torque, &g.inv_mass, &g.angle})
    EXPECT_TRUE(on_a_line(v->data()));
  ASSERT_GT(w.neighbours().pairs().size(), 0u);
  EXPECT_TRUE(on_a_line(w.neighbours().pairs().fx.data()));
  EXPECT_TRUE(on_a_line(w.neighbours().pairs().history.data()));
  // Every grain array holds a gap (17 of doubles, held, asleep, still_steps).
  EXPECT_GE(w.memory_bytes(), 20 * kPage);
}
