#include "sim/scene/run_geometry.hpp"

namespace chainscope::sim {

RunGeometry run_geometry(const Scene& scene) {
  RunGeometry g;
  g.cell_width = scene.cell.width;
  g.cell_height = scene.cell.height;
  g.grain_diameters = scene.grains.diameters;
  g.intruder_start = scene.intruder.start;
  g.intruder_end = scene.intruder.end;
  return g;
}

}  // namespace chainscope::sim
