#include "sim/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

namespace chainscope::sim {

bool NeighbourList::needs_rebuild(const GrainStore& grains, const IntruderState& intruder,
                                  double max_grain_disp2) const {
  if (builds_ == 0) return true;
  if (moved_too_far(max_grain_disp2)) return true;
  const double half2 = 0.25 * skin_ * skin_;
  if (intruder.present) {
    const double dx = intruder.x - intruder_ref_x_, dy = intruder.y - intruder_ref_y_;
    if (dx * dx + dy * dy > half2) return true;
  }
  return false;
}

void NeighbourList::build(GrainStore& g, const WallBox& walls, const IntruderState& intruder) {
  const std::size_t n = g.size();
  double r_max = 0.0;
  for (std::size_t k = 0; k < n; ++k) r_max = std::max(r_max, g.radius[k]);
  // Cells at least one interaction range wide: only the 3x3 block around a cell can hold partners.
  const double range = 2.0 * r_max + skin_;
  const double width = walls.xmax - walls.xmin, height = walls.ymax - walls.ymin;
  const int nx = std::max(1, static_cast<int>(width / range));
  const int ny = std::max(1, static_cast<int>(height / range));
  const double cw = width / nx, ch = height / ny;
  const std::size_t ncell = static_cast<std::size_t>(nx) * ny;

  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    int cx = static_cast<int>((g.x[k] - walls.xmin) / cw);
    int cy = static_cast<int>((g.y[k] - walls.ymin) / ch);
    cx = std::clamp(cx, 0, nx - 1);
    cy = std::clamp(cy, 0, ny - 1);
    cell_of_[k] = static_cast<std::uint32_t>(cy * nx + cx);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_grains_.resize(n);
  {
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) cell_grains_[fill[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  }

  GrainPairs old = std::move(pairs_);
  GrainPairs& p = pairs_;
  p = GrainPairs{};
  p.i.reserve(old.i.size() + n / 4);
  p.j.reserve(old.i.size() + n / 4);
  p.first_begin.assign(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) {
    p.first_begin[a] = static_cast<std::uint32_t>(p.i.size());
    const int cx = static_cast<int>(cell_of_[a] % nx), cy = static_cast<int>(cell_of_[a] / nx);
    scratch_j_.clear();
    for (int oy = -1; oy <= 1; ++oy) {
      const int yy = cy + oy;
      if (yy < 0 || yy >= ny) continue;
      for (int ox = -1; ox <= 1; ++ox) {
        const int xx = cx + ox;
        if (xx < 0 || xx >= nx) continue;
        const std::size_t c = static_cast<std::size_t>(yy) * nx + xx;
        for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
          const std::uint32_t b = cell_grains_[s];
          if (b <= a) continue;
          const double dx = g.x[b] - g.x[a], dy = g.y[b] - g.y[a];
          const double cut = g.radius[a] + g.radius[b] + skin_;
          if (dx * dx + dy * dy < cut * cut) scratch_j_.push_back(b);
        }
      }
    }
    std::sort(scratch_j_.begin(), scratch_j_.end());
    for (std::uint32_t b : scratch_j_) {
      p.i.push_back(static_cast<std::uint32_t>(a));
      p.j.push_back(b);
    }
  }
  p.first_begin[n] = static_cast<std::uint32_t>(p.i.size());
  const std::size_t m = p.i.size();
  p.history.assign(m, ShearHistory{});
  p.touching.assign(m, 0);
  p.r_star.resize(m);
  p.m_star.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    const double ra = g.radius[p.i[k]], rb = g.radius[p.j[k]];
    p.r_star[k] = ra * rb / (ra + rb);
    p.m_star[k] = 1.0 / (g.inv_mass[p.i[k]] + g.inv_mass[p.j[k]]);
  }
  p.fx.assign(m, 0.0);
  p.fy.assign(m, 0.0);
  p.torque_i.assign(m, 0.0);
  p.torque_j.assign(m, 0.0);
  p.normal_force.assign(m, 0.0f);
  p.tangential_force.assign(m, 0.0f);

  // Carry state over: both lists are sorted by (i, j).
  for (std::size_t a = 0, b = 0; a < old.i.size() && b < m;) {
    const auto ka = (static_cast<std::uint64_t>(old.i[a]) << 32) | old.j[a];
    const auto kb = (static_cast<std::uint64_t>(p.i[b]) << 32) | p.j[b];
    if (ka < kb) {
      ++a;  // dropped pair: it was beyond the cut-off, so not touching
    } else if (kb < ka) {
      ++b;
    } else {
      p.history[b] = old.history[a];
      p.touching[b] = old.touching[a];
      p.fx[b] = old.fx[a];
      p.fy[b] = old.fy[a];
      p.torque_i[b] = old.torque_i[a];
      p.torque_j[b] = old.torque_j[a];
      // Sleeping pairs are not re-evaluated: their recorded forces must survive too.
      p.normal_force[b] = old.normal_force[a];
      p.tangential_force[b] = old.tangential_force[a];
      ++a;
      ++b;
    }
  }

  // Gather index for the second grain of each pair (counting sort keeps pair order).
  p.second_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < m; ++k) ++p.second_begin[p.j[k] + 1];
  for (std::size_t k = 0; k < n; ++k) p.second_begin[k + 1] += p.second_begin[k];
  p.second_pair.resize(m);
  {
    std::vector<std::uint32_t> fill(p.second_begin.begin(), p.second_begin.end() - 1);
    for (std::size_t k = 0; k < m; ++k) p.second_pair[fill[p.j[k]]++] = static_cast<std::uint32_t>(k);
  }

  // Boundary candidates: walls within the skin, the intruder within r + R + skin.
  BoundaryPairs oldb = std::move(boundary_);
  BoundaryPairs& bp = boundary_;
  bp = BoundaryPairs{};
  auto add = [&](std::uint32_t k, std::int32_t other) {
    bp.grain.push_back(k);
    bp.other.push_back(other);
  };
  bp.grain_begin.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    bp.grain_begin[k] = static_cast<std::uint32_t>(bp.grain.size());
    const double r = g.radius[k] + skin_;
    const auto kk = static_cast<std::uint32_t>(k);
    // Sorted by (grain, other): the intruder's index is positive, walls are -4..-1.
    if (g.y[k] + r > walls.ymax) add(kk, kWallTop);
    if (g.y[k] - r < walls.ymin) add(kk, kWallBottom);
    if (g.x[k] + r > walls.xmax) add(kk, kWallRight);
    if (g.x[k] - r < walls.xmin) add(kk, kWallLeft);
    if (intruder.present) {
      const double dx = intruder.x - g.x[k], dy = intruder.y - g.y[k];
      const double cut = r + intruder.radius;
      if (dx * dx + dy * dy < cut * cut) add(kk, intruder.body);
    }
  }
  const std::size_t mb = bp.grain.size();
  bp.grain_begin[n] = static_cast<std::uint32_t>(mb);
  bp.fx.assign(mb, 0.0);
  bp.fy.assign(mb, 0.0);
  bp.torque.assign(mb, 0.0);
  bp.history.assign(mb, ShearHistory{});
  bp.touching.assign(mb, 0);
  bp.normal_force.assign(mb, 0.0f);
  bp.tangential_force.assign(mb, 0.0f);
  for (std::size_t a = 0, b = 0; a < oldb.grain.size() && b < mb;) {
    const auto ka = std::make_pair(oldb.grain[a], oldb.other[a]);
    const auto kb = std::make_pair(bp.grain[b], bp.other[b]);
    if (ka < kb) {
      ++a;
    } else if (kb < ka) {
      ++b;
    } else {
      bp.history[b] = oldb.history[a];
      bp.touching[b] = oldb.touching[a];
      bp.fx[b] = oldb.fx[a];
      bp.fy[b] = oldb.fy[a];
      bp.torque[b] = oldb.torque[a];
      bp.normal_force[b] = oldb.normal_force[a];
      bp.tangential_force[b] = oldb.tangential_force[a];
      ++a;
      ++b;
    }
  }

  for (std::size_t k = 0; k < n; ++k) {
    g.x_ref[k] = g.x[k];
    g.y_ref[k] = g.y[k];
  }
  intruder_ref_x_ = intruder.x;
  intruder_ref_y_ = intruder.y;
  ++builds_;
}

std::size_t NeighbourList::memory_bytes() const {
  const auto& p = pairs_;
  const auto& b = boundary_;
  std::size_t total = 0;
  for (const std::size_t bytes :
       {allocated_bytes(p.i), allocated_bytes(p.j), allocated_bytes(p.history), allocated_bytes(p.touching),
        allocated_bytes(p.r_star), allocated_bytes(p.m_star), allocated_bytes(p.fx), allocated_bytes(p.fy),
        allocated_bytes(p.torque_i), allocated_bytes(p.torque_j), allocated_bytes(p.normal_force),
        allocated_bytes(p.tangential_force), allocated_bytes(p.first_begin), allocated_bytes(p.second_begin),
        allocated_bytes(p.second_pair), allocated_bytes(b.grain), allocated_bytes(b.other), allocated_bytes(b.history),
        allocated_bytes(b.touching), allocated_bytes(b.fx), allocated_bytes(b.fy), allocated_bytes(b.torque),
        allocated_bytes(b.normal_force), allocated_bytes(b.tangential_force), allocated_bytes(b.grain_begin),
        allocated_bytes(cell_start_), allocated_bytes(cell_grains_), allocated_bytes(cell_of_),
        allocated_bytes(scratch_j_)})
    total += bytes;
  return total;
}

}  // namespace chainscope::sim
