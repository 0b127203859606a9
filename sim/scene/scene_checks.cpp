// Checks of a scene key against other keys (sim/scene/scene_checks.hpp).
#include "sim/scene/scene_checks.hpp"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <system_error>
#include <vector>

#include "sim/scene/scene_loader.hpp"
#include "sim/scene/scene_schema.hpp"
#include "sim/scene/toml_text.hpp"

namespace chainscope::sim {
namespace {

// The intruder at `p` must not touch a side wall: |x| < L_x/2 - r and |y| < L_y/2 - r.
std::string intruder_outside(const Scene& scene, const Eigen::Vector2d& p) {
  const auto& in = scene.intruder;
  if (!in.enabled) return {};
  const double r = 0.5 * in.diameter;
  const double max_x = 0.5 * scene.cell.width - r;
  const double max_y = 0.5 * scene.cell.height - r;
  if (std::fabs(p.x()) < max_x && std::fabs(p.y()) < max_y) return {};
  const std::string limits = max_x <= 0 || max_y <= 0 ? "the intruder is wider than the cell"
                                                      : fmt::format("need |x| < {:.6g} and |y| < {:.6g}", max_x, max_y);
  return fmt::format(
      "puts the intruder (diameter {} m) outside the {} x {} m cell centred at the origin: {} "
      "(move intruder.start/end or enlarge the cell)",
      format_number(in.diameter), format_number(scene.cell.width), format_number(scene.cell.height), limits);
}

}  // namespace

std::string material_problem(const Scene& scene, const std::string& name) {
  if (scene.materials.count(name)) return {};
  std::vector<std::string> defined;
  for (const auto& [n, m] : scene.materials) defined.push_back(n);
  return fmt::format("is not a defined material; defined: {} (define it in a [materials.{}] table with {})",
                     join(defined), toml_key(name), join(table_children("materials.NAME")));
}

std::string grain_file_problem(const Scene& scene) {
  if (scene.grains.file.empty()) return {};
  const auto path = resolve_grain_file(scene);
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec)) return {};
  if (std::filesystem::is_directory(path, ec))
    return fmt::format("is not allowed: `{}` is a folder, not a grain file (CSV \"x,y,r[,vx,vy,omega]\")", path.string());
  return fmt::format("is not allowed: no such file `{}` (a relative path is taken from the scene file's folder)",
                     path.string());
}

std::string intruder_start_problem(const Scene& scene) { return intruder_outside(scene, scene.intruder.start); }

std::string intruder_end_problem(const Scene& scene) {
  if (scene.intruder.end == scene.intruder.start)
    return "is not allowed: it equals intruder.start, so the intruder would not move";
  return intruder_outside(scene, scene.intruder.end);
}

}  // namespace chainscope::sim
