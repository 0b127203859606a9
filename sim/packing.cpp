#include "sim/packing.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "sim/cell_grid.hpp"
#include "sim/model/errors.hpp"

namespace chainscope::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInitialFraction = 0.40;  // random placement succeeds easily below ~0.5 in 2D
constexpr int kGrowthStages = 48;
constexpr int kStageSweeps = 400;
constexpr int kFinalSweeps = 15000;
constexpr int kGridEvery = 4;              // sweeps between grid rebuilds (grains move << the margin)
constexpr double kFinalTolerance = 1e-4;   // largest overlap left, over the small radius
constexpr double kStageTolerance = 2e-3;
// The last stage separates the grains at radii this fraction larger, so the packing ends
// with small gaps instead of a web of contacts with nanometre overlaps (a packing below
// jamming carries no load at rest).
constexpr double kFinalGap = 2e-4;

double free_area(const Scene& s) {
  const double a = s.cell.width * s.cell.height;
  if (!s.intruder.enabled) return a;
  return a - 0.25 * kPi * s.intruder.diameter * s.intruder.diameter;
}

// Uniform in [0, 1) from 53 random bits: the same sequence on every platform.
double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Packer {
  const Scene& scene;
  double xmin, xmax, ymin, ymax;
  bool has_intruder;
  double ix, iy, ir;
  std::vector<double> x, y, r_final, r;
  CellGrid grid;

  explicit Packer(const Scene& s)
      : scene(s),
        xmin(-0.5 * s.cell.width), xmax(0.5 * s.cell.width),
        ymin(-0.5 * s.cell.height), ymax(0.5 * s.cell.height),
        has_intruder(s.intruder.enabled),
        ix(s.intruder.start.x()), iy(s.intruder.start.y()), ir(0.5 * s.intruder.diameter) {}

  // One Gauss-Seidel pass pushing overlapping pairs apart (half each) and grains out of
  // the walls and the intruder. Returns the largest overlap seen before the pass.
  int sweeps_done = 0;
  double sweep() {
    const std::size_t n = x.size();
    if (sweeps_done++ % kGridEvery == 0) {
      const double r_max = *std::max_element(r.begin(), r.end());
      grid.build(x, y, xmin, ymin, xmax - xmin, ymax - ymin, 2.0 * r_max * 1.1);
    }
    double worst = 0.0;
    for (std::size_t a = 0; a < n; ++a) {
      grid.for_near(x[a], y[a], [&](std::uint32_t b) {
        if (b <= a) return;
        const double dx = x[b] - x[a], dy = y[b] - y[a];
        const double rs = r[a] + r[b];
        const double d2 = dx * dx + dy * dy;
        if (d2 >= rs * rs) return;
        const double d = std::sqrt(d2);
        double ux = 1.0, uy = 0.0;
        if (d > 0.0) { ux = dx / d; uy = dy / d; }
        const double ov = rs - d;
        worst = std::max(worst, ov);
        const double push = 0.5 * ov * 1.0001;  // a hair more, so touching pairs end apart
        x[a] -= push * ux; y[a] -= push * uy;
        x[b] += push * ux; y[b] += push * uy;
      });
      if (has_intruder) {
        const double dx = x[a] - ix, dy = y[a] - iy;
        const double d = std::sqrt(dx * dx + dy * dy);
        const double ov = r[a] + ir - d;
        if (ov > 0.0) {
          worst = std::max(worst, ov);
          const double ux = d > 0.0 ? dx / d : 1.0, uy = d > 0.0 ? dy / d : 0.0;
          x[a] += ov * 1.0001 * ux;
          y[a] += ov * 1.0001 * uy;
        }
      }
      worst = std::max({worst, xmin + r[a] - x[a], x[a] + r[a] - xmax, ymin + r[a] - y[a], y[a] + r[a] - ymax});
      x[a] = std::clamp(x[a], xmin + r[a], xmax - r[a]);
      y[a] = std::clamp(y[a], ymin + r[a], ymax - r[a]);
    }
    return worst;
  }
};

}  // namespace

GrainCounts grain_counts(const Scene& s) {
  const double phi = s.grains.packing_fraction;
  if (!(phi > 0.0) || phi > kMaxPackingFraction)
    throw InputError(fmt::format(
        "grains.packing_fraction = {} cannot be packed: random close packing of this mixture is about {}; "
        "use a value in (0, {}]", phi, kMaxPackingFraction, kMaxPackingFraction));
  const double ds = s.grains.diameters[0], dl = s.grains.diameters[1];
  const double ws = s.grains.number_ratio[0], wl = s.grains.number_ratio[1];
  const double fs = ws / (ws + wl);
  const double area = free_area(s);
  const double n_real = phi * area / (0.25 * kPi * (fs * ds * ds + (1.0 - fs) * dl * dl));
  GrainCounts best;
  double best_err = std::numeric_limits<double>::infinity();
  for (std::int64_t n = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(n_real)) - 2);
       n <= static_cast<std::int64_t>(std::ceil(n_real)) + 2; ++n) {
    const std::int64_t ns = std::llround(static_cast<double>(n) * fs);
    const std::int64_t nl = n - ns;
    const double realised = 0.25 * kPi * (ns * ds * ds + nl * dl * dl) / area;
    const double err = std::fabs(realised - phi);
    if (err < best_err) {
      best_err = err;
      best = {ns, nl, realised};
    }
  }
  return best;
}

double packing_fraction(const Scene& s, const std::vector<GrainInit>& grains) {
  double a = 0.0;
  for (const auto& g : grains) a += kPi * g.r * g.r;
  return a / free_area(s);
}

std::vector<GrainInit> generate_packing(const Scene& s, PackingReport* report,
                                        const std::function<void(double)>& progress) {
  const GrainCounts counts = grain_counts(s);
  Packer pk(s);
  const std::size_t n = static_cast<std::size_t>(counts.small + counts.large);
  // Large grains first: they are the hardest to place.
  pk.r_final.reserve(n);
  for (std::int64_t k = 0; k < counts.large; ++k) pk.r_final.push_back(0.5 * s.grains.diameters[1]);
  for (std::int64_t k = 0; k < counts.small; ++k) pk.r_final.push_back(0.5 * s.grains.diameters[0]);
  const double r_small = 0.5 * std::min(s.grains.diameters[0], s.grains.diameters[1]);

  // Random placement without overlap at reduced radii (a "larger box" in reduced units).
  const double s0 = std::min(1.0, std::sqrt(kInitialFraction / counts.packing_fraction));
  std::mt19937_64 rng(s.grains.seed);
  pk.r.resize(n);
  for (std::size_t k = 0; k < n; ++k) pk.r[k] = pk.r_final[k] * s0;
  const double r_max0 = *std::max_element(pk.r.begin(), pk.r.end());
  CellGrid place;
  place.x0 = pk.xmin;
  place.y0 = pk.ymin;
  place.nx = std::max(1, static_cast<int>((pk.xmax - pk.xmin) / (2.0 * r_max0)));
  place.ny = std::max(1, static_cast<int>((pk.ymax - pk.ymin) / (2.0 * r_max0)));
  place.cell = std::max((pk.xmax - pk.xmin) / place.nx, (pk.ymax - pk.ymin) / place.ny);
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(place.nx) * place.ny);
  pk.x.resize(n);
  pk.y.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double rk = pk.r[k];
    bool placed = false;
    for (int attempt = 0; attempt < 2000000 && !placed; ++attempt) {
      const double px = pk.xmin + rk + uniform01(rng) * (pk.xmax - pk.xmin - 2.0 * rk);
      const double py = pk.ymin + rk + uniform01(rng) * (pk.ymax - pk.ymin - 2.0 * rk);
      if (pk.has_intruder && std::hypot(px - pk.ix, py - pk.iy) < rk + pk.ir) continue;
      bool free = true;
      const int cx = place.cx(px), cy = place.cy(py);
      for (int yy = std::max(0, cy - 1); yy <= std::min(place.ny - 1, cy + 1) && free; ++yy)
        for (int xx = std::max(0, cx - 1); xx <= std::min(place.nx - 1, cx + 1) && free; ++xx)
          for (std::uint32_t b : cells[static_cast<std::size_t>(yy) * place.nx + xx]) {
            const double rs = rk + pk.r[b];
            const double dx = pk.x[b] - px, dy = pk.y[b] - py;
            if (dx * dx + dy * dy < rs * rs) { free = false; break; }
          }
      if (!free) continue;
      pk.x[k] = px;
      pk.y[k] = py;
      cells[place.index(px, py)].push_back(static_cast<std::uint32_t>(k));
      placed = true;
    }
    if (!placed)
      throw InputError(fmt::format("packing: could not place grain {} of {} at random (grains.packing_fraction = {})",
                                   k + 1, n, s.grains.packing_fraction));
  }

  // Compress: grow the radii in stages, removing overlaps after each.
  int sweeps = 0;
  for (int stage = 1; stage <= kGrowthStages; ++stage) {
    const bool last_stage = stage == kGrowthStages;
    const double scale = s0 * std::pow(1.0 / s0, static_cast<double>(stage) / kGrowthStages) *
                         (last_stage ? 1.0 + kFinalGap : 1.0);
    for (std::size_t k = 0; k < n; ++k) pk.r[k] = pk.r_final[k] * scale;
    pk.sweeps_done = 0;  // radii changed: rebuild the grid
    const bool last = stage == kGrowthStages;
    const double tol = (last ? kFinalTolerance : kStageTolerance) * r_small;
    const int max_sweeps = last ? kFinalSweeps : kStageSweeps;
    for (int it = 0; it < max_sweeps; ++it) {
      ++sweeps;
      if (pk.sweep() < tol) break;
    }
    if (progress) progress(static_cast<double>(stage) / kGrowthStages);
  }
  // Measure at the true radii.
  for (std::size_t k = 0; k < n; ++k) pk.r[k] = pk.r_final[k];
  double worst = pk.sweep();
  ++sweeps;

  // Spatial order (rows of cells, alternating direction) so neighbours are near in memory.
  const double r_max = *std::max_element(pk.r.begin(), pk.r.end());
  CellGrid order;
  order.build(pk.x, pk.y, pk.xmin, pk.ymin, pk.xmax - pk.xmin, pk.ymax - pk.ymin, 2.0 * r_max);
  std::vector<std::uint32_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0u);
  auto key = [&](std::uint32_t k) {
    const int cy = order.cy(pk.y[k]);
    const int cx = order.cx(pk.x[k]);
    return static_cast<std::int64_t>(cy) * order.nx + ((cy % 2) ? (order.nx - 1 - cx) : cx);
  };
  std::stable_sort(idx.begin(), idx.end(), [&](std::uint32_t a, std::uint32_t b) { return key(a) < key(b); });
  std::vector<GrainInit> out;
  out.reserve(n);
  for (std::uint32_t k : idx) out.push_back(GrainInit{pk.x[k], pk.y[k], pk.r_final[k]});

  if (report) {
    report->counts = counts;
    report->max_overlap = worst / r_small;
    report->sweeps = sweeps;
  }
  return out;
}

}  // namespace chainscope::sim
