// HotArray: the data of every array the step streams through start on a cache line and
// own a gap of at least a page (4096 bytes, as far as the measured prefetches ran) after
// their end; memory_bytes counts the gaps.
#include "sim/parallel/hot_array.hpp"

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
  for (const std::size_t n : {4096u, 7925u, 100000u}) {
    HotArray<double> d(n, 1.0);
    HotArray<std::uint8_t> b(n, 1);
    EXPECT_TRUE(on_a_line(d.data())) << n;
    EXPECT_TRUE(on_a_line(b.data())) << n;
    // The gap is part of the allocation, so no other array can start inside it (glibc
    // reports the usable size of an aligned allocation too).
    EXPECT_GE(malloc_usable_size(d.data()), n * sizeof(double) + kPage) << n;
    EXPECT_GE(malloc_usable_size(b.data()), n + kPage) << n;
    EXPECT_EQ(sim::allocated_bytes(d), d.capacity() * sizeof(double) + CacheLineAllocator<double>::kGap);
    EXPECT_GE(sim::allocated_bytes(b), b.capacity() + kPage);
  }
  EXPECT_EQ(sim::allocated_bytes(HotArray<double>{}), 0u);
  EXPECT_EQ(sim::allocated_bytes(std::vector<double>(10)), 10 * sizeof(double));
}

TEST(HotArray, ShortArraysAreAlignedWithoutAGap) {
  // Loops this short run on one thread: no other thread's lines to keep clear.
  for (const std::size_t n : {1u, 7u, 8u, 1000u, 4095u}) {
    HotArray<double> d(n, 1.0);
    EXPECT_TRUE(on_a_line(d.data())) << n;
    EXPECT_EQ(sim::allocated_bytes(d), d.capacity() * sizeof(double)) << n;
  }
}

TEST(HotArray, TheWorldsHotArraysUseIt) {
  // 64 x 64 grains on a square lattice: the grain arrays are long enough for gaps.
  const int side = 64;
  const double pitch = 0.0051;
  sim::Scene s = chainscope::testing::isolated_scene(side * pitch + 0.01);
  std::vector<sim::GrainInit> grains;
  for (int iy = 0; iy < side; ++iy)
    for (int ix = 0; ix < side; ++ix) grains.push_back({(ix - 0.5 * (side - 1)) * pitch, (iy - 0.5 * (side - 1)) * pitch, 0.0025});
  sim::World w(s, grains, 3.2e-6);
  w.initialize();
  const sim::GrainStore& g = w.grains();
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.omega, &g.fx, &g.fy, &g.torque, &g.inv_mass, &g.angle}) {
    EXPECT_TRUE(on_a_line(v->data()));
    EXPECT_GE(malloc_usable_size(const_cast<double*>(v->data())), v->size() * sizeof(double) + kPage);
  }
  const sim::GrainPairs& p = w.neighbours().pairs();
  ASSERT_GE(p.size(), 4096u);
  EXPECT_TRUE(on_a_line(p.fx.data()));
  EXPECT_TRUE(on_a_line(p.history.data()));
  EXPECT_GE(malloc_usable_size(const_cast<double*>(p.fx.data())), p.size() * sizeof(double) + kPage);
  // memory_bytes counts the gaps: at least those of the 20 grain arrays.
  std::size_t grain_data = 0;
  for (const auto* v : {&g.x, &g.y, &g.vx, &g.vy, &g.omega, &g.fx, &g.fy, &g.torque, &g.cfx, &g.cfy, &g.radius,
                        &g.inv_mass, &g.inv_inertia, &g.angle, &g.mass, &g.x_ref, &g.y_ref})
    grain_data += v->capacity() * sizeof(double);
  grain_data += g.held.capacity() + g.asleep.capacity() + g.still_steps.capacity() * sizeof(std::uint32_t);
  EXPECT_GE(w.memory_bytes(), grain_data + 20 * kPage);
}
