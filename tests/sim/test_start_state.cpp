// The check of starting grains (sim/start_state.hpp) on many grains: a planted overlap is
// found whatever the grains' order and the cell's size, and a clean lattice passes.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "common/test_scenes.hpp"
#include "sim/start_state.hpp"

namespace {

using namespace chainscope;

std::string grain_name(std::size_t k) { return "grain " + std::to_string(k); }

// n x n grains of radius r, 2.2 r apart, centred in the scene's cell.
std::vector<sim::GrainInit> lattice(int n, double r) {
  std::vector<sim::GrainInit> g;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.push_back({(i - 0.5 * (n - 1)) * 2.2 * r, (j - 0.5 * (n - 1)) * 2.2 * r, r});
  return g;
}

TEST(StartStateCheck, CleanLatticePasses) {
  const sim::Scene s = chainscope::testing::isolated_scene(0.5);
  EXPECT_FALSE(sim::find_start_problem(s, lattice(200, 0.001), grain_name));
}

TEST(StartStateCheck, PlantedOverlapIsFoundAmongManyGrains) {
  const sim::Scene s = chainscope::testing::isolated_scene(0.5);
  auto g = lattice(200, 0.001);
  g.back().x = g[17].x + 0.0005;  // the last grain, onto the 18th
  g.back().y = g[17].y;
  const auto p = sim::find_start_problem(s, g, grain_name);
  ASSERT_TRUE(p);
  EXPECT_NE(p->what.find("grain 17 "), std::string::npos) << p->what;
  EXPECT_NE(p->what.find("grain 39999 "), std::string::npos) << p->what;
  EXPECT_NE(p->what.find("overlaps"), std::string::npos) << p->what;
}

// Grains a million times smaller than the cell: the grid stays small and still finds them.
TEST(StartStateCheck, TinyGrainsInAHugeCell) {
  const sim::Scene s = chainscope::testing::isolated_scene(400.0);
  const std::vector<sim::GrainInit> g{{-100.0, 3.0, 1e-6}, {150.0, -2.0, 1e-6}, {150.0 + 1e-6, -2.0, 1e-6}};
  const auto p = sim::find_start_problem(s, g, grain_name);
  ASSERT_TRUE(p);
  EXPECT_NE(p->what.find("grain 1 "), std::string::npos) << p->what;
  EXPECT_NE(p->what.find("grain 2 "), std::string::npos) << p->what;
}

// The first grain in order with a problem is reported, not the first found in space.
TEST(StartStateCheck, FirstGrainInOrderIsReported) {
  const sim::Scene s = chainscope::testing::isolated_scene(0.5);
  auto g = lattice(50, 0.001);
  g[1000].vx = 1e3;                      // faster than the Rayleigh wave
  g[2000].x = g[5].x + 1e-4;             // overlaps grain 5: lower index, reported first
  g[2000].y = g[5].y;
  const auto p = sim::find_start_problem(s, g, grain_name);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->what.rfind("grain 5 ", 0), 0u) << p->what;
}

}  // namespace
