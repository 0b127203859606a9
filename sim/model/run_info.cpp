#include "sim/model/run_info.hpp"

#include <algorithm>
#include <limits>

namespace chainscope::sim {

RunGeometry geometry_of_bodies(const Bodies& bodies, const WallBox& walls) {
  RunGeometry g;
  g.cell_width = walls.xmax - walls.xmin;
  g.cell_height = walls.ymax - walls.ymin;
  double small = std::numeric_limits<double>::infinity(), large = 0.0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (bodies.kind[i] != static_cast<std::uint8_t>(BodyKind::kGrain)) continue;
    small = std::min(small, 2.0 * bodies.radius[i]);
    large = std::max(large, 2.0 * bodies.radius[i]);
  }
  if (large > 0.0) g.grain_diameters = {small, large};
  return g;
}

}  // namespace chainscope::sim
