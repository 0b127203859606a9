// Cavity behind the intruder (docs/analyses.md, section 7). The cell is sampled on a square
// grid of spacing h = d_s / 2 (d_s the scene's small grain diameter); a grid cell is empty
// if its centre is inside no grain and not inside the intruder. The cavity is the
// 4-connected set of empty cells reached from the empty cells touching the intruder's
// downstream half: those whose centre is within r_int + h of the intruder's centre and not
// ahead of it along the motion (downstream = behind the intruder, -x for the reference
// motion along +x; regions I, IV, VII). Reported: its area (cells * h^2), area over the
// intruder's area pi r_int^2, and its length, the extent of its cells along the motion
// (max - min of the cell-centre projections, plus h).
#pragma once
#include <cstdint>
#include <vector>

#include "graph/regions.hpp"
#include "sim/model/run_info.hpp"

namespace chainscope::graph {

struct CavityOptions {
  double spacing = 0.0;  // m; 0: d_s / 2
};

struct Cavity {
  double area = 0.0;                // m^2
  double area_over_intruder = 0.0;  // area / (pi r_int^2)
  double length = 0.0;              // m, along the motion
  std::size_t cells = 0;
};

class CavityFinder {
 public:
  // Throws InputError for a negative spacing.
  CavityFinder(const sim::RunInfo& info, const CavityOptions& options = {});

  // Cavity of one frame; reuses the grid of the previous call.
  Cavity find(const sim::Frame& frame);

  // The grid of the last find(), for pictures: cell (i, j), i along x from xmin, j along y from ymin.
  int columns() const { return nx_; }
  int rows() const { return ny_; }
  double spacing() const { return h_; }
  const Box& box() const { return box_; }
  bool in_cavity(int i, int j) const { return state_[static_cast<std::size_t>(j) * nx_ + i] == kCavity; }
  double motion_x() const { return ux_; }
  double motion_y() const { return uy_; }

 private:
  enum : std::uint8_t { kEmpty = 0, kCovered = 1, kCavity = 2 };
  void cover_disk(double x, double y, double r);

  Box box_;
  double h_ = 0.0;
  int nx_ = 0, ny_ = 0;
  double ux_ = 1.0, uy_ = 0.0;  // unit direction of the motion
  std::size_t grain_count_ = 0;
  std::int64_t intruder_ = -1;
  double intruder_radius_ = 0.0;
  std::vector<double> radius_;
  std::vector<std::uint8_t> state_;
  std::vector<std::int32_t> queue_;
};

}  // namespace chainscope::graph
