// Small scenes for physics tests: the base case's materials in a cell with no intruder and
// no floor friction unless a test turns them on, and a small cell with the intruder pushed
// through it.
#pragma once
#include <cmath>
#include <random>
#include <vector>

#include "sim/io/grain_file.hpp"
#include "sim/scene/scene.hpp"
#include "sim/world.hpp"

namespace chainscope::testing {

inline sim::Scene isolated_scene(double cell = 0.1) {
  sim::Scene s;
  s.cell.width = cell;
  s.cell.height = cell;
  s.intruder.enabled = false;
  s.basal.scale = 0.0;
  s.run.duration = 1.0;
  return s;
}

// The intruder pushed at 50 mm/s from x = `start_x` to 40 mm through a 100 mm cell of the
// base case's packing (about 500 grains) for `duration` s, after 5 ms of relaxation; a frame
// every 5 ms, a drag sample every 0.7 ms.
inline sim::Scene pushed_cell_scene(double start_x, double duration) {
  sim::Scene s;
  s.cell.width = s.cell.height = 0.1;
  s.intruder.start = {start_x, 0.0};
  s.intruder.end = {0.04, 0.0};
  s.intruder.speed = 0.05;
  s.run.duration = duration;
  s.run.relax_time = 0.005;
  s.run.frame_interval = 0.005;
  s.run.drag_interval = 0.0007;
  return s;
}

// Mass of a grain of radius r in the default scene, kg.
inline double grain_mass(const sim::Scene& s, double r) {
  return s.material(s.grains.material).density * M_PI * r * r * s.grains.thickness;
}

// `n` grains of radius 2 and 2.5 mm (every third the larger) at random in the square
// [-half, half]^2, apart by at least 0.1 mm, none within 12 mm of (-0.03, 0), where an
// intruder starts: a sparse packing at rest for an intruder to be driven through.
inline std::vector<sim::GrainInit> sparse_grains(std::size_t n, double half, unsigned seed = 7) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-half, half);
  std::vector<sim::GrainInit> out;
  while (out.size() < n) {
    sim::GrainInit g{u(rng), u(rng), out.size() % 3 == 0 ? 0.0025 : 0.002, 0, 0, 0};
    if (std::hypot(g.x + 0.03, g.y) < 0.012) continue;  // keep the intruder's start free
    bool ok = true;
    for (const auto& o : out) ok = ok && std::hypot(g.x - o.x, g.y - o.y) > g.r + o.r + 1e-4;
    if (ok) out.push_back(g);
  }
  return out;
}

// Steps until `done(world)` or `max_steps`; returns the steps taken.
template <class Done>
long step_until(sim::World& w, long max_steps, Done&& done) {
  long k = 0;
  for (; k < max_steps && !done(w); ++k) w.step(false);
  return k;
}

}  // namespace chainscope::testing
