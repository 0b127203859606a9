// Where two touching bodies meet (docs/physics.md, sections 2-5 and 10): the overlap, the
// unit normal from a towards b, and the lever arms r - overlap/2 from each centre to the
// contact point. The force stages and the frames use these same functions, so a frame's
// normal and contact point are the ones its forces were computed with.
#pragma once
#include <cmath>
#include <cstdint>

#include "sim/model/frame.hpp"
#include "sim/neighbour_list.hpp"

namespace chainscope::sim {

struct PairGeometry {
  double nx, ny;      // unit normal a -> b
  double overlap;     // r_a + r_b - |x_b - x_a|, m (> 0 while touching)
  double lever_a, lever_b;  // r - overlap / 2, m
};

// Two grains: (dx, dy) = x_b - x_a, d2 = dx^2 + dy^2 (> 0), r_sum = r_a + r_b.
[[gnu::always_inline]] inline PairGeometry grain_pair_geometry(double dx, double dy, double d2, double r_sum, double ra,
                                                               double rb) {
  const double d = std::sqrt(d2);
  const double inv_d = 1.0 / d;
  const double overlap = r_sum - d;
  return {dx * inv_d, dy * inv_d, overlap, ra - 0.5 * overlap, rb - 0.5 * overlap};
}

struct BoundaryGeometry {
  double nx, ny;   // unit normal from the grain towards the wall or the intruder
  double overlap;  // m (> 0 while touching)
  double lever;    // r - overlap / 2 from the grain's centre, m
};

// A grain (centre x, y, radius r) and a wall (other < 0, a WallId) or the intruder (other >= 0).
inline BoundaryGeometry boundary_geometry(const WallBox& w, const IntruderState& in, std::int32_t other, double x,
                                          double y, double r) {
  BoundaryGeometry b{};
  if (other >= 0) {
    const double dx = in.x - x, dy = in.y - y;
    const double d = std::sqrt(dx * dx + dy * dy);
    b.overlap = r + in.radius - d;
    b.nx = dx / d;
    b.ny = dy / d;
  } else {
    switch (other) {
      case kWallLeft: b = {-1.0, 0.0, r - (x - w.xmin), 0.0}; break;
      case kWallRight: b = {1.0, 0.0, r - (w.xmax - x), 0.0}; break;
      case kWallBottom: b = {0.0, -1.0, r - (y - w.ymin), 0.0}; break;
      default: b = {0.0, 1.0, r - (w.ymax - y), 0.0}; break;
    }
  }
  b.lever = r - 0.5 * b.overlap;
  return b;
}

}  // namespace chainscope::sim
