// Cavity (docs/analyses.md, section 7) on a made layout. Cell [-20, 20]^2 mm, d_s = 4 mm:
// grid spacing 2 mm, 20 x 20 cells with centres at odd millimetres (-19, -17, ..., 19).
// Intruder r = 8 mm at the origin, moving along +x (downstream = -x). A grain of r = 1 mm
// sits on every cell centre (it covers that centre only) except:
//  - the hole behind the intruder: x in {-15, ..., -1}, y in {-5, ..., 5} (8 x 6 = 48
//    cells), of which the intruder covers those with x^2 + y^2 < 64:
//    x = -1, -3, -5: all 6 each (y^2 <= 25 < 64 - 25 = 39); x = -7: y = +-1, +-3 (4);
//    x <= -9: none. 48 - 22 = 26 empty cells: area 26 * 4 mm^2 = 104 mm^2; columns
//    -15..-7: length (-7) - (-15) + 2 = 10 mm;
//  - two empty cells ahead of it, (9, +-1), touching the upstream half only;
//  - an isolated pair (-15, 15), (-13, 15), touching nothing.
//  Cells covered by the intruder get no grain.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/frame_builder.hpp"
#include "graph/cavity.hpp"

namespace chainscope::graph {
namespace {

testing::FrameBuilder layout() {
  testing::FrameBuilder b(-0.020, 0.020, -0.020, 0.020);
  b.info.geometry.grain_diameters = {0.004, 0.005};
  for (int ix = -19; ix <= 19; ix += 2)
    for (int iy = -19; iy <= 19; iy += 2) {
      const bool hole = ix >= -15 && ix <= -1 && std::abs(iy) <= 5;
      const bool ahead = ix == 9 && std::abs(iy) == 1;
      const bool isolated = iy == 15 && (ix == -15 || ix == -13);
      const bool under_intruder = ix * ix + iy * iy < 64;
      if (hole || ahead || isolated || under_intruder) continue;
      b.grain(ix * 1e-3, iy * 1e-3, 1e-3);
    }
  b.intruder(0, 0, 0.008);
  return b;
}

TEST(Cavity, AreaAndLengthOfAMadeHole) {
  auto b = layout();
  CavityFinder finder(b.info);
  EXPECT_DOUBLE_EQ(finder.spacing(), 0.002);
  EXPECT_EQ(finder.columns(), 20);
  EXPECT_EQ(finder.rows(), 20);
  const Cavity c = finder.find(b.frame);
  EXPECT_EQ(c.cells, 26u);
  EXPECT_NEAR(c.area, 104e-6, 1e-12);
  // pi (8 mm)^2 = 201.06 mm^2: 104 / 201.06 = 0.5173.
  EXPECT_NEAR(c.area_over_intruder, 104.0 / (std::numbers::pi * 64.0), 1e-9);
  EXPECT_NEAR(c.length, 0.010, 1e-12);
  // The isolated pair and the upstream pair are not in it: cell (i, j) of centre
  // (-19 + 2i, -19 + 2j) mm.
  EXPECT_FALSE(finder.in_cavity(2, 17));  // (-15, 15)
  EXPECT_FALSE(finder.in_cavity(14, 9));  // (9, -1)
  EXPECT_TRUE(finder.in_cavity(2, 9));    // (-15, -1)
}

TEST(Cavity, DownstreamFollowsTheMotion) {
  // The same layout with the intruder moving along -x: downstream is now +x and the cavity
  // is the pair (9, +-1): 2 cells, 8 mm^2, one column: length 2 mm.
  auto b = layout();
  b.info.geometry.intruder_start = {0.1, 0.0};
  b.info.geometry.intruder_end = {-0.1, 0.0};
  CavityFinder finder(b.info);
  const Cavity c = finder.find(b.frame);
  EXPECT_EQ(c.cells, 2u);
  EXPECT_NEAR(c.area, 8e-6, 1e-12);
  EXPECT_NEAR(c.length, 0.002, 1e-12);
}

TEST(Cavity, NoIntruderNoCavity) {
  testing::FrameBuilder b(-0.02, 0.02, -0.02, 0.02);
  b.grain(0, 0, 0.002);
  CavityFinder finder(b.info);
  const Cavity c = finder.find(b.frame);
  EXPECT_EQ(c.cells, 0u);
  EXPECT_EQ(c.area, 0.0);
}

}  // namespace
}  // namespace chainscope::graph
