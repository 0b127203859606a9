// Regions of the cell (docs/analyses.md, section 4): an nx x ny grid (3 x 3 by default)
// numbered I, II, ... row by row from the top-left (top = +y), so for 3 x 3 the left column
// I, IV, VII is the downstream one for an intruder moving along +x; and the ROI, the
// central rectangle of side roi_fraction * L_x by roi_fraction * L_y (0.4: 0.160 m in the
// 400 mm cell). A grain belongs to the region holding its centre.
//
// Border convention: grid cells are half-open, [x_k, x_k+1) x [y_l, y_l+1) in cell
// coordinates, so a centre exactly on a border belongs to the region on its right (+x)
// or above it (+y). Borders are x_k = xmin + k L_x / nx and y_l = ymin + l L_y / ny,
// compared in double with the (float) centre. Centres on or beyond a wall (overlap) go to
// the nearest edge region. The ROI is closed: a centre on its border is inside.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sim/model/run_info.hpp"

namespace chainscope::graph {

struct RegionOptions {
  int columns = 3;            // nx
  int rows = 3;               // ny
  double roi_fraction = 0.4;  // ROI side over the cell side, in (0, 1]
};

struct Box {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;  // m
};

// Upper-case Roman numeral of k >= 1 ("I", "IV", "IX", ...).
std::string roman_numeral(int k);

class Regions {
 public:
  // Index of the whole cell and of the ROI in region lists; grid regions follow.
  static constexpr int kCell = 0;
  static constexpr int kRoi = 1;
  static constexpr int kFirstGrid = 2;

  // Throws InputError for a grid below 1 x 1 or a fraction outside (0, 1].
  Regions(const Box& cell, const RegionOptions& options = {});

  const Box& cell() const { return cell_; }
  const Box& roi() const { return roi_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  // Number of report regions: cell, roi, then columns * rows grid regions.
  int size() const { return kFirstGrid + columns_ * rows_; }
  // "cell", "roi", "I", "II", ...
  const std::string& name(int region) const { return names_[static_cast<std::size_t>(region)]; }

  // Grid region (0-based: 0 = I) of a point, by the border convention above.
  int grid_region(double x, double y) const;
  int column(double x) const;  // 0 = left
  int row(double y) const;     // 0 = top
  bool in_roi(double x, double y) const {
    return x >= roi_.xmin && x <= roi_.xmax && y >= roi_.ymin && y <= roi_.ymax;
  }
  // Report region index (kFirstGrid + grid region) of a grid cell at (row, column).
  int region_at(int row, int column) const { return kFirstGrid + row * columns_ + column; }

 private:
  Box cell_, roi_;
  int columns_ = 3, rows_ = 3;
  std::vector<double> x_borders_, y_borders_;  // columns+1 and rows+1 values, increasing
  std::vector<std::string> names_;
};

// Cell box of a run: its walls, or the scene's cell centred at the origin if the walls
// are not set.
Box cell_box(const sim::RunInfo& info);

// Region of every grain of a frame (recomputed each frame: grains move).
struct RegionAssignment {
  std::vector<std::int16_t> grid;    // per grain: grid region, 0-based
  std::vector<std::uint8_t> in_roi;  // per grain: 1 inside the ROI
  void assign(const Regions& regions, const sim::Frame& frame, std::size_t grain_count);
};

}  // namespace chainscope::graph
