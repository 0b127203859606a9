// What is known of a run before its first frame (docs/analyses.md, section 1): the run
// file's metadata and the few facts of the scene the analyses use. The whole scene is
// carried as its text only; a program that needs more of it parses scene_toml
// (sim/scene/scene_loader.hpp), as the run reader does.
#pragma once
#include <Eigen/Core>
#include <array>
#include <string>

#include "sim/model/frame.hpp"

namespace chainscope::sim {

// The scene's geometry as the analyses see it: the cell (the regions, and the cavity's grid
// when a run has no walls), the two nominal grain diameters (the cavity grid's spacing) and
// their mean d_g (the unit of lengths in the chain and creep reports), and the intruder's
// path (its direction of motion until the frames give one).
struct RunGeometry {
  double cell_width = 0.0, cell_height = 0.0;     // m
  std::array<double, 2> grain_diameters{};        // m: small, large
  Eigen::Vector2d intruder_start{0.0, 0.0}, intruder_end{0.0, 0.0};  // m
  // d_g = (d_s + d_l) / 2, m (as Scene::mean_grain_diameter).
  double mean_grain_diameter() const { return 0.5 * (grain_diameters[0] + grain_diameters[1]); }
};

// The geometry of a run file that stores no scene, from its bodies and walls: the cell is
// the walls' box, the grain diameters the smallest and largest grain's, the path empty.
RunGeometry geometry_of_bodies(const Bodies& bodies, const WallBox& walls);

struct RunInfo {
  std::string scene_toml;  // the resolved scene as stored in the run file
  RunGeometry geometry;
  Bodies bodies;
  WallBox walls;
  double dt = 0.0;                       // s
  double intruder_floor_friction = 0.0;  // N, mu_iw m_int g (not part of F_D)
  std::string chainscope_version;
  std::string created;  // ISO 8601, UTC
  std::string run_id;   // 16 hex digits drawn at random when the run began; empty in older files
};

}  // namespace chainscope::sim
