#include "sim/start_state.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/cell_grid.hpp"
#include "sim/time_step.hpp"

namespace chainscope::sim {

namespace {

std::string grain_text(const GrainInit& g) { return fmt::format("(x = {:.6g}, y = {:.6g}, r = {:.6g} m)", g.x, g.y, g.r); }

// The problem of grain k alone: its place in the cell, the intruder, its speed.
std::optional<StartProblem> lone_problem(const Scene& scene, const GrainInit& g, std::size_t k, double wave_speed,
                                         const std::function<std::string(std::size_t)>& name) {
  const double hx = 0.5 * scene.cell.width, hy = 0.5 * scene.cell.height;
  const double limit = scene.run.max_overlap;
  if (!(std::fabs(g.x) < hx && std::fabs(g.y) < hy))
    return StartProblem{fmt::format("{} {} has its centre outside the {} x {} m cell centred at the origin", name(k),
                                    grain_text(g), scene.cell.width, scene.cell.height),
                        "move it inside"};
  const struct {
    const char* wall;
    double reach;  // how far the disk reaches beyond the wall, m
  } walls[] = {{"left", g.r - (g.x + hx)}, {"right", g.r - (hx - g.x)}, {"bottom", g.r - (g.y + hy)}, {"top", g.r - (hy - g.y)}};
  for (const auto& w : walls)
    if (w.reach > limit * g.r)
      return StartProblem{fmt::format("{} {} crosses the {} wall by {:.3g} of its radius, more than run.max_overlap = {}",
                                      name(k), grain_text(g), w.wall, w.reach / g.r, limit),
                          "move it away from the wall"};
  if (scene.intruder.enabled) {
    const double reach = g.r + 0.5 * scene.intruder.diameter - std::hypot(g.x - scene.intruder.start.x(), g.y - scene.intruder.start.y());
    if (reach > limit * g.r)
      return StartProblem{fmt::format("{} {} lies on the intruder at its start ({:.6g}, {:.6g}): they overlap by {:.3g} of "
                                      "the grain's radius, more than run.max_overlap = {}",
                                      name(k), grain_text(g), scene.intruder.start.x(), scene.intruder.start.y(),
                                      reach / g.r, limit),
                          "move it off the intruder, or move intruder.start"};
  }
  const double speed = std::hypot(g.vx, g.vy), rim = std::fabs(g.omega) * g.r;
  if (!(speed < wave_speed))
    return StartProblem{fmt::format("{} moves at |v| = {:.3g} m/s, not below the Rayleigh wave speed of {}, {:.3g} m/s "
                                    "(docs/physics.md, section 7): the contact law does not hold at such speeds",
                                    name(k), speed, scene.grains.material, wave_speed),
                        "give it a speed well below that"};
  if (!(rim < wave_speed))
    return StartProblem{fmt::format("{} turns with a rim speed |omega| r = {:.3g} m/s, not below the Rayleigh wave speed "
                                    "of {}, {:.3g} m/s (docs/physics.md, section 7)",
                                    name(k), rim, scene.grains.material, wave_speed),
                        "give it an omega well below that"};
  return std::nullopt;
}

// The problem of grains a < b together, if they coincide or overlap too much.
std::optional<StartProblem> pair_problem(const Scene& scene, const std::vector<GrainInit>& grains, std::size_t a,
                                         std::size_t b, const std::function<std::string(std::size_t)>& name) {
  const GrainInit &ga = grains[a], &gb = grains[b];
  const double d = std::hypot(gb.x - ga.x, gb.y - ga.y);
  const double r_small = std::min(ga.r, gb.r);
  if (d <= 1e-9 * r_small)
    return StartProblem{fmt::format("{} {} and {} {} coincide: their centres are {:.3g} m apart", name(a), grain_text(ga),
                                    name(b), grain_text(gb), d),
                        "remove one of them"};
  const double overlap = ga.r + gb.r - d;
  if (overlap > scene.run.max_overlap * r_small)
    return StartProblem{fmt::format("{} {} overlaps {} {} by {:.3g} of the smaller radius, more than run.max_overlap = {}",
                                    name(a), grain_text(ga), name(b), grain_text(gb), overlap / r_small,
                                    scene.run.max_overlap),
                        "move them apart"};
  return std::nullopt;
}

}  // namespace

std::optional<StartProblem> find_start_problem(const Scene& scene, const std::vector<GrainInit>& grains,
                                               const std::function<std::string(std::size_t)>& name) {
  if (grains.empty()) return std::nullopt;
  // The Rayleigh wave crosses pi r in t_R (docs/physics.md, section 7).
  const double wave_speed = M_PI / rayleigh_time(1.0, scene.material(scene.grains.material));
  std::vector<double> x(grains.size()), y(grains.size());
  double r_max = 0.0;
  for (std::size_t k = 0; k < grains.size(); ++k) {
    x[k] = grains[k].x;
    y[k] = grains[k].y;
    r_max = std::max(r_max, grains[k].r);
  }
  // Cells as wide as two of the largest grains, or wider: about one grain a cell at most,
  // and at most 2^16 a side, whatever the sizes in the file.
  const double w = scene.cell.width, h = scene.cell.height;
  const double range = std::max({2.0 * r_max, std::sqrt(w * h / static_cast<double>(grains.size())),
                                 std::max(w, h) / 65536.0});
  CellGrid grid;
  grid.build(x, y, -0.5 * w, -0.5 * h, w, h, range);
  for (std::size_t a = 0; a < grains.size(); ++a) {
    if (auto p = lone_problem(scene, grains[a], a, wave_speed, name)) return p;
    std::size_t first = std::numeric_limits<std::size_t>::max();
    grid.for_near(x[a], y[a], [&](std::uint32_t b) {
      if (b > a && b < first && pair_problem(scene, grains, a, b, name)) first = b;
    });
    if (first != std::numeric_limits<std::size_t>::max()) return pair_problem(scene, grains, a, first, name);
  }
  return std::nullopt;
}

}  // namespace chainscope::sim
