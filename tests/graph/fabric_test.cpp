// Fabric tensor (docs/analyses.md, section 3) on hand-built lattices; every expected value
// is worked out in the comments from sum n (x) n, with n (x) n = [[c^2, cs], [cs, s^2]] for
// n = (c, s).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/frame_builder.hpp"
#include "graph/contact_graph.hpp"
#include "graph/fabric.hpp"

namespace chainscope::graph {
namespace {

using testing::axis_angle_difference;
using testing::FrameBuilder;

constexpr double kTol = 1e-5;  // positions are float32

void expect_fabric(const Fabric& f, std::size_t n, double z, double rho, double angle_deg) {
  EXPECT_EQ(f.n, n);
  EXPECT_NEAR(f.z, z, kTol);
  EXPECT_NEAR(f.rho, rho, kTol);
  EXPECT_NEAR(f.r1, 0.5 * (z + rho), kTol);
  EXPECT_NEAR(f.r2, 0.5 * (z - rho), kTol);
  if (rho > 0) {
    EXPECT_LT(axis_angle_difference(f.angle_deg, angle_deg), 1e-3) << f.angle_deg;
  }
  EXPECT_GT(f.angle_deg, -90.0);
  EXPECT_LE(f.angle_deg, 90.0);
}

// 3 x 3 square lattice of touching grains (r = 0.5, spacing 1), rotated by `deg`, with
// horizontal (lattice-x) contacts at 2 N and vertical ones at 1 N, plus a dimer (two
// grains, one 1 N contact each) and a loose grain, which are rattlers in every network.
FrameBuilder square_lattice(double deg) {
  FrameBuilder b(-5, 5, -5, 5);
  const double c = std::cos(deg * std::numbers::pi / 180), s = std::sin(deg * std::numbers::pi / 180);
  int id[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) id[i][j] = b.grain(c * (i - 1) - s * (j - 1), s * (i - 1) + c * (j - 1), 0.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i + 1 < 3) b.touch(id[i][j], id[i + 1][j], 2.0f);
      if (j + 1 < 3) b.touch(id[i][j], id[i][j + 1], 1.0f);
    }
  const int d0 = b.grain(3.0, 3.0, 0.5), d1 = b.grain(4.0, 3.0, 0.5);
  b.touch(d0, d1, 1.0f);
  b.grain(-3.0, -3.0, 0.5);  // no contact
  return b;
}

TEST(Fabric, SquareLatticePerNetwork) {
  auto b = square_lattice(0.0);
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  // Mean f over 13 contacts: (6 * 2 + 6 * 1 + 1) / 13 = 19/13 = 1.46 N: the 2 N ones are bearing.
  EXPECT_NEAR(g.threshold(), 19.0 / 13.0, 1e-12);
  EXPECT_EQ(g.contact_count(Network::kBearing), 6u);
  EXPECT_EQ(g.contact_count(Network::kDissipative), 7u);
  FabricCalculator calc;
  // All: centre 4 contacts -> diag(2,2); 4 edge grains 3 contacts -> diag(2,1) or diag(1,2);
  // 4 corners 2 contacts -> diag(1,1). Sum = diag(12, 12) over N = 9 (dimer and loose grain
  // are rattlers): R = diag(4/3, 4/3), Z = 8/3 (= 2 * 12 contacts / 9 grains), rho = 0.
  expect_fabric(calc.compute(g, Network::kAll, b.frame), 9, 8.0 / 3.0, 0.0, 0.0);
  // Bearing: three horizontal rows; only the middle column has 2 contacts, diag(2, 0) each:
  // N = 3, R = diag(2, 0): Z = 2, rho = 2, along x.
  expect_fabric(calc.compute(g, Network::kBearing, b.frame), 3, 2.0, 2.0, 0.0);
  // Dissipative: vertical columns, middle row, diag(0, 2): Z = 2, rho = 2, along y (90 deg).
  expect_fabric(calc.compute(g, Network::kDissipative, b.frame), 3, 2.0, 2.0, 90.0);
}

TEST(Fabric, RotatedSquareLatticeGivesRotatedDirections) {
  // Same lattice turned by 30 degrees: invariants unchanged, directions 30 and 120 (= -60) degrees.
  auto b = square_lattice(30.0);
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  FabricCalculator calc;
  expect_fabric(calc.compute(g, Network::kAll, b.frame), 9, 8.0 / 3.0, 0.0, 0.0);
  const Fabric bearing = calc.compute(g, Network::kBearing, b.frame);
  expect_fabric(bearing, 3, 2.0, 2.0, 30.0);
  EXPECT_NEAR(bearing.angle_deg, 30.0, 1e-3);
  const Fabric diss = calc.compute(g, Network::kDissipative, b.frame);
  expect_fabric(diss, 3, 2.0, 2.0, 120.0);
  EXPECT_NEAR(diss.angle_deg, -60.0, 1e-3);  // reported in (-90, 90]
}

TEST(Fabric, HexagonalFlower) {
  // Centre grain 0 and six neighbours k = 1..6 at 60(k-1) degrees, distance 1 (r = 0.5):
  // 6 spokes and 6 ring contacts. Horizontal contacts (spokes to 0 and 180 degrees, ring
  // chords 60->120 and 240->300 degrees) carry 3 N, the other eight 1 N.
  FrameBuilder b(-5, 5, -5, 5);
  const int c = b.grain(0, 0, 0.5);
  int ring[6];
  for (int k = 0; k < 6; ++k) {
    const double a = k * std::numbers::pi / 3;
    ring[k] = b.grain(std::cos(a), std::sin(a), 0.5);
  }
  for (int k = 0; k < 6; ++k) b.touch(c, ring[k], (k == 0 || k == 3) ? 3.0f : 1.0f);
  for (int k = 0; k < 6; ++k) b.touch(ring[k], ring[(k + 1) % 6], (k == 1 || k == 4) ? 3.0f : 1.0f);
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  // Mean = (4 * 3 + 8 * 1) / 12 = 5/3 N: the four horizontal contacts are bearing.
  EXPECT_EQ(g.contact_count(Network::kBearing), 4u);
  FabricCalculator calc;
  // All: centre has 6 directions 60 degrees apart: sum = 3 I. Each ring grain has
  // directions theta+120, theta+180, theta+240: sum = (3/2) I + (1/2) sum of unit vectors
  // at 2 alpha = 0, 120, 240 degrees (zero) = (3/2) I. Total 3 I + 6 (3/2) I = 12 I over
  // N = 7: Z = 24/7, rho = 0.
  expect_fabric(calc.compute(g, Network::kAll, b.frame), 7, 24.0 / 7.0, 0.0, 0.0);
  // Bearing: only the centre keeps 2 contacts (0 and 180 degrees): diag(2, 0), N = 1.
  expect_fabric(calc.compute(g, Network::kBearing, b.frame), 1, 2.0, 2.0, 0.0);
  // Dissipative: centre has 4 directions at +-60, +-120 degrees: x^2 = 4 * 1/4 = 1,
  // y^2 = 4 * 3/4 = 3; each ring grain keeps 2 contacts at +-60 degrees from the vertical:
  // diag(1/2, 3/2). Sum = diag(1 + 3, 3 + 9) = diag(4, 12) over N = 7:
  // Z = 16/7 (= 2 * 8 / 7), rho = 8/7, along y.
  expect_fabric(calc.compute(g, Network::kDissipative, b.frame), 7, 16.0 / 7.0, 8.0 / 7.0, 90.0);
}

TEST(Fabric, OneContactPerGrainHasNoNonRattler) {
  // Three dimers, a grain touching only a wall, a grain touching only the intruder.
  FrameBuilder b(-5, 5, -5, 5);
  for (int k = 0; k < 3; ++k) {
    const int a = b.grain(-3 + 2 * k, 2, 0.5), c = b.grain(-2 + 2 * k, 2, 0.5);
    b.touch(a, c, 1.0f + k);
  }
  const int w = b.grain(-4.5, -2, 0.5);
  const int gi = b.grain(1.5, -2, 0.5);
  const int in = b.intruder(0, -2, 1.0);
  b.touch_wall(w, sim::kWallLeft, 2.0f);
  b.touch(in, gi, 5.0f);
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  FabricCalculator calc;
  for (Network net : kNetworks) {
    const Fabric f = calc.compute(g, net, b.frame);
    EXPECT_EQ(f.n, 0u) << network_name(net);
    for (double v : {f.z, f.rho, f.r1, f.r2, f.angle_deg}) {
      EXPECT_TRUE(std::isfinite(v)) << network_name(net);
      EXPECT_EQ(v, 0.0) << network_name(net);
    }
  }
}

TEST(Fabric, WallAndIntruderContactsCountForTheirGrain) {
  // Left wall | g0 | g1 | intruder, in a row along x: g0 has the wall (-x) and g1 (+x);
  // g1 has g0 (-x) and the intruder (+x). Both are non-rattlers with diag(2, 0); the
  // intruder (2 contacts) and the wall are not grains: N = 2, Z = 2, rho = 2, angle 0.
  FrameBuilder b(-5, 5, -5, 5);
  const int g0 = b.grain(-4.5, 0, 0.5), g1 = b.grain(-3.5, 0, 0.5);
  const int in = b.intruder(-2.0, 0, 1.0);
  b.touch_wall(g0, sim::kWallLeft, 1.0f);
  b.touch(g0, g1, 1.0f);
  b.touch(in, g1, 1.0f);
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  FabricCalculator calc;
  expect_fabric(calc.compute(g, Network::kAll, b.frame), 2, 2.0, 2.0, 0.0);
}

TEST(Fabric, PerRegionOnAGridOfOneGrainPerRegion) {
  // Cell [-1.5, 1.5]^2 split 3 x 3 (borders at -0.5 and 0.5): the 3 x 3 lattice at -1, 0, 1
  // puts one grain in each region. All contacts 1 N.
  FrameBuilder b(-1.5, 1.5, -1.5, 1.5);
  int id[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) id[i][j] = b.grain(i - 1.0, j - 1.0, 0.5);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i + 1 < 3) b.touch(id[i][j], id[i + 1][j], 1.0f);
      if (j + 1 < 3) b.touch(id[i][j], id[i][j + 1], 1.0f);
    }
  ContactGraph g;
  g.build(b.frame, b.info.bodies);
  Regions regions({-1.5, 1.5, -1.5, 1.5});
  RegionAssignment ra;
  ra.assign(regions, b.frame, g.grain_count());
  FabricCalculator calc;
  std::vector<Fabric> out;
  calc.compute(g, Network::kAll, b.frame, regions, ra, out);
  ASSERT_EQ(out.size(), 11u);
  expect_fabric(out[Regions::kCell], 9, 8.0 / 3.0, 0.0, 0.0);
  // ROI half side 0.4 * 3 / 2 = 0.6: the centre grain only, 4 contacts: diag(2,2), Z = 4.
  expect_fabric(out[Regions::kRoi], 1, 4.0, 0.0, 0.0);
  // I (top-left corner): right and down -> diag(1,1): Z = 2, rho = 0.
  expect_fabric(out[regions.region_at(0, 0)], 1, 2.0, 0.0, 0.0);
  // II (top middle): left, right, down -> diag(2,1): Z = 3, rho = 1 along x.
  expect_fabric(out[regions.region_at(0, 1)], 1, 3.0, 1.0, 0.0);
  // IV (middle left): up, down, right -> diag(1,2): Z = 3, rho = 1 along y.
  expect_fabric(out[regions.region_at(1, 0)], 1, 3.0, 1.0, 90.0);
  // V (centre): Z = 4, rho = 0. IX (bottom right): Z = 2.
  expect_fabric(out[regions.region_at(1, 1)], 1, 4.0, 0.0, 0.0);
  expect_fabric(out[regions.region_at(2, 2)], 1, 2.0, 0.0, 0.0);
  EXPECT_EQ(regions.name(regions.region_at(2, 2)), "IX");
}

TEST(Fabric, FromSumHandlesShearedTensor) {
  // S = [[3, 1], [1, 1]] over n = 1: eigenvalues 2 +- sqrt(2); direction
  // 0.5 atan2(2, 2) = 22.5 degrees.
  const Fabric f = fabric_from_sum(1, 3.0, 1.0, 1.0);
  EXPECT_NEAR(f.r1, 2.0 + std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.r2, 2.0 - std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.z, 4.0, 1e-12);
  EXPECT_NEAR(f.rho, 2.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f.angle_deg, 22.5, 1e-12);
  // Negative off-diagonal: -22.5 degrees.
  EXPECT_NEAR(fabric_from_sum(1, 3.0, -1.0, 1.0).angle_deg, -22.5, 1e-12);
}

}  // namespace
}  // namespace chainscope::graph
