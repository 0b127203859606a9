// Regions and ROI (docs/analyses.md, section 4): numbering, border convention, ROI membership.
#include <gtest/gtest.h>

#include "common/frame_builder.hpp"
#include "graph/regions.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::graph {
namespace {

// Cell [-1.5, 1.5]^2: borders at x = -0.5, 0.5 and y = -0.5, 0.5, all exact in float and double.
const Box kCell{-1.5, 1.5, -1.5, 1.5};

TEST(Regions, NumberedRowByRowFromTopLeft) {
  Regions r(kCell);
  ASSERT_EQ(r.size(), 11);
  EXPECT_EQ(r.name(0), "cell");
  EXPECT_EQ(r.name(1), "roi");
  const char* names[] = {"I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX"};
  for (int k = 0; k < 9; ++k) EXPECT_EQ(r.name(Regions::kFirstGrid + k), names[k]);
  // Centres of the nine regions: top row (y = +1) is I, II, III; left column I, IV, VII.
  EXPECT_EQ(r.grid_region(-1, 1), 0);   // I
  EXPECT_EQ(r.grid_region(0, 1), 1);    // II
  EXPECT_EQ(r.grid_region(1, 1), 2);    // III
  EXPECT_EQ(r.grid_region(-1, 0), 3);   // IV
  EXPECT_EQ(r.grid_region(0, 0), 4);    // V
  EXPECT_EQ(r.grid_region(1, 0), 5);    // VI
  EXPECT_EQ(r.grid_region(-1, -1), 6);  // VII
  EXPECT_EQ(r.grid_region(0, -1), 7);   // VIII
  EXPECT_EQ(r.grid_region(1, -1), 8);   // IX
}

TEST(Regions, BordersBelongToTheRegionRightOrAbove) {
  Regions r(kCell);
  EXPECT_EQ(r.grid_region(-0.5, 0), 4);  // on the I/IV..V border: V (right)
  EXPECT_EQ(r.grid_region(0.5, 0), 5);   // V/VI border: VI
  EXPECT_EQ(r.grid_region(0, 0.5), 1);   // V/II border: II (above)
  EXPECT_EQ(r.grid_region(0, -0.5), 4);  // VIII/V border: V
  EXPECT_EQ(r.grid_region(-0.5, 0.5), 1);  // corner of I, II, IV, V: II (right and above)
  EXPECT_EQ(r.grid_region(std::nextafter(-0.5, -1.0), 0), 3);  // just left of the border: IV
  EXPECT_EQ(r.grid_region(0, std::nextafter(0.5, 0.0)), 4);    // just below: V
  // On the walls and beyond (overlapping grains): the edge regions.
  EXPECT_EQ(r.grid_region(-1.5, 1.5), 0);
  EXPECT_EQ(r.grid_region(1.5, -1.5), 8);
  EXPECT_EQ(r.grid_region(-1.6, 0), 3);
  EXPECT_EQ(r.grid_region(0, 1.6), 1);
}

TEST(Regions, RoiIsTheClosedCentralSquare) {
  // Cell 5 x 5 m, fraction 0.4: ROI [-1, 1]^2 (0.4 * 5 / 2 = 1).
  Regions r({-2.5, 2.5, -2.5, 2.5});
  EXPECT_DOUBLE_EQ(r.roi().xmax, 1.0);
  EXPECT_DOUBLE_EQ(r.roi().ymin, -1.0);
  EXPECT_TRUE(r.in_roi(0, 0));
  EXPECT_TRUE(r.in_roi(1.0, 0));   // on the border: inside
  EXPECT_TRUE(r.in_roi(-1.0, 1.0));
  EXPECT_FALSE(r.in_roi(std::nextafter(1.0, 2.0), 0));
  EXPECT_FALSE(r.in_roi(0, -1.0625));
  // The reference cell: ROI 0.160 m wide.
  Regions ref({-0.2, 0.2, -0.2, 0.2});
  EXPECT_NEAR(ref.roi().xmax - ref.roi().xmin, 0.160, 1e-15);
  // Size option: fraction 0.5 of an off-centre cell [0, 4] x [0, 2]: [1, 3] x [0.5, 1.5].
  Regions half({0, 4, 0, 2}, {3, 3, 0.5});
  EXPECT_DOUBLE_EQ(half.roi().xmin, 1.0);
  EXPECT_DOUBLE_EQ(half.roi().xmax, 3.0);
  EXPECT_DOUBLE_EQ(half.roi().ymin, 0.5);
  EXPECT_DOUBLE_EQ(half.roi().ymax, 1.5);
}

TEST(Regions, ConfigurableGrid) {
  // 4 columns x 2 rows over [0, 4] x [0, 2]: unit squares, I..IV on top, V..VIII below.
  Regions r({0, 4, 0, 2}, {4, 2, 0.4});
  EXPECT_EQ(r.size(), 10);
  EXPECT_EQ(r.name(Regions::kFirstGrid + 7), "VIII");
  EXPECT_EQ(r.grid_region(0.5, 1.5), 0);
  EXPECT_EQ(r.grid_region(3.5, 1.5), 3);
  EXPECT_EQ(r.grid_region(0.5, 0.5), 4);
  EXPECT_EQ(r.grid_region(3.0, 1.0), 3);  // corner: right and above
  EXPECT_EQ(r.region_at(1, 3), Regions::kFirstGrid + 7);
}

TEST(Regions, AssignmentUsesGrainCentres) {
  testing::FrameBuilder b(-1.5, 1.5, -1.5, 1.5);
  b.grain(-0.5, 0.2, 0.1);  // on a border: V
  b.grain(0.55, 0.55, 0.1);  // right column, top row: III
  b.grain(0.59, 0.0, 0.1);  // inside the ROI (half side 0.6)
  b.intruder(0, 0, 0.3);    // not a grain: not assigned
  Regions r(cell_box(b.info));
  RegionAssignment ra;
  ra.assign(r, b.frame, 3);
  ASSERT_EQ(ra.grid.size(), 3u);
  EXPECT_EQ(ra.grid[0], 4);
  EXPECT_EQ(ra.grid[1], 2);
  EXPECT_EQ(ra.grid[2], 5);
  EXPECT_EQ(ra.in_roi[0], 1);
  EXPECT_EQ(ra.in_roi[1], 1);
  EXPECT_EQ(ra.in_roi[2], 1);
}

TEST(Regions, RejectsBadOptions) {
  EXPECT_THROW(Regions(kCell, {0, 3, 0.4}), sim::InputError);
  EXPECT_THROW(Regions(kCell, {3, 3, 0.0}), sim::InputError);
  EXPECT_THROW(Regions(kCell, {3, 3, 1.5}), sim::InputError);
  EXPECT_EQ(roman_numeral(14), "XIV");
  EXPECT_EQ(roman_numeral(49), "XLIX");
}

}  // namespace
}  // namespace chainscope::graph
