// Packing (docs/scene.md, section 5): counts from phi, the realised phi, no deep overlaps,
// determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "common/tolerance.hpp"
#include "sim/model/errors.hpp"
#include "sim/packing.hpp"

using namespace chainscope;

namespace {

// Largest overlap over all pairs, the walls and the intruder, by brute force over a grid-free O(N^2) scan.
double worst_overlap(const sim::Scene& s, const std::vector<sim::GrainInit>& g) {
  double worst = 0;
  const double hx = 0.5 * s.cell.width, hy = 0.5 * s.cell.height;
  for (std::size_t a = 0; a < g.size(); ++a) {
    for (std::size_t b = a + 1; b < g.size(); ++b) {
      const double dx = g[b].x - g[a].x, dy = g[b].y - g[a].y;
      const double rs = g[a].r + g[b].r;
      if (std::fabs(dx) < rs && std::fabs(dy) < rs) worst = std::max(worst, rs - std::hypot(dx, dy));
    }
    worst = std::max({worst, g[a].r - (g[a].x + hx), g[a].r - (hx - g[a].x), g[a].r - (g[a].y + hy), g[a].r - (hy - g[a].y)});
    if (s.intruder.enabled)
      worst = std::max(worst, g[a].r + 0.5 * s.intruder.diameter -
                                  std::hypot(g[a].x - s.intruder.start.x(), g[a].y - s.intruder.start.y()));
  }
  return worst;
}

}  // namespace

TEST(Packing, BaseCaseCountsMatchTheStudy) {
  sim::Scene s;
  const auto c = sim::grain_counts(s);
  // phi (Lx Ly - pi/4 d_int^2) / (pi/4) = N_s d_s^2 + N_l d_l^2 with N_l = 0.64 N_s:
  // 0.76 * 0.1597989 / 0.7853982 = 0.1546312 m^2 -> N = 7925 (4832 small + 3093 large).
  EXPECT_EQ(c.small + c.large, 7925);
  EXPECT_NEAR(static_cast<double>(c.large) / c.small, 0.64, 0.001);
  EXPECT_NEAR(c.packing_fraction, 0.76, 1e-4);
}

TEST(Packing, UnreachableFractionIsRefused) {
  sim::Scene s;
  s.grains.packing_fraction = 0.86;
  try {
    sim::grain_counts(s);
    FAIL() << "no error";
  } catch (const sim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("grains.packing_fraction"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("0.86"), std::string::npos);
  }
}

class PackingFraction : public ::testing::TestWithParam<double> {};

TEST_P(PackingFraction, ReachesPhiWithoutDeepOverlaps) {
  sim::Scene s;
  s.cell.width = s.cell.height = 0.15;  // the base case's physics in a smaller cell keeps the test short
  s.intruder.start = {-0.05, 0.0};
  s.grains.packing_fraction = GetParam();
  sim::PackingReport rep;
  const auto g = sim::generate_packing(s, &rep);
  EXPECT_NEAR(sim::packing_fraction(s, g), GetParam(), 0.002);
  EXPECT_LT(worst_overlap(s, g), 0.01 * 0.002);  // 1% of the small radius
  EXPECT_EQ(static_cast<std::int64_t>(g.size()), rep.counts.small + rep.counts.large);
}

INSTANTIATE_TEST_SUITE_P(Fractions, PackingFraction, ::testing::Values(0.70, 0.76, 0.80));

// Near jamming, in the study's 400 mm cell (walls take a larger share of a small cell and
// make it harder to pack). About half a minute; skipped under the sanitizers.
TEST(Packing, NearJammingInTheFullCell) {
  if (std::getenv("CHAINSCOPE_SANITIZED")) GTEST_SKIP() << "slow under sanitizers";
  sim::Scene s;
  s.grains.packing_fraction = 0.83;
  sim::PackingReport rep;
  const auto g = sim::generate_packing(s, &rep);
  EXPECT_NEAR(sim::packing_fraction(s, g), 0.83, 0.002);
  EXPECT_LT(worst_overlap(s, g), 0.01 * 0.002);
}

TEST(Packing, SeededAndDeterministic) {
  sim::Scene s;
  s.cell.width = s.cell.height = 0.08;
  s.intruder.start = {-0.02, 0.0};
  const auto a = sim::generate_packing(s);
  const auto b = sim::generate_packing(s);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].x, b[k].x);
    ASSERT_EQ(a[k].y, b[k].y);
  }
  s.grains.seed = 2;
  const auto c = sim::generate_packing(s);
  EXPECT_NE(a[0].x, c[0].x);
}

TEST(Packing, BaseCaseInTheFullCell) {
  sim::Scene s;
  sim::PackingReport rep;
  const auto g = sim::generate_packing(s, &rep);
  EXPECT_EQ(g.size(), 7925u);
  EXPECT_NEAR(sim::packing_fraction(s, g), 0.76, 0.002);
  EXPECT_LT(rep.max_overlap, 0.01);
}
