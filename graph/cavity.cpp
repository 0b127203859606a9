#include "graph/cavity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/model/errors.hpp"

namespace chainscope::graph {

CavityFinder::CavityFinder(const sim::RunInfo& info, const CavityOptions& options) : box_(cell_box(info)) {
  if (!(options.spacing >= 0.0)) throw sim::InputError("cavity grid spacing must be >= 0 m");
  const auto& d = info.geometry.grain_diameters;
  h_ = options.spacing > 0.0 ? options.spacing : 0.5 * std::min(d[0], d[1]);
  if (!(h_ > 0.0)) throw sim::InputError("cavity grid spacing is 0: the scene has no grain diameter");
  nx_ = std::max(1, static_cast<int>(std::ceil((box_.xmax - box_.xmin) / h_ - 1e-9)));
  ny_ = std::max(1, static_cast<int>(std::ceil((box_.ymax - box_.ymin) / h_ - 1e-9)));
  const Eigen::Vector2d m = info.geometry.intruder_end - info.geometry.intruder_start;
  if (m.norm() > 0.0) {
    ux_ = m.x() / m.norm();
    uy_ = m.y() / m.norm();
  }
  radius_ = info.bodies.radius;
  intruder_ = info.bodies.intruder_index();
  grain_count_ = info.bodies.size() - (intruder_ >= 0 ? 1 : 0);
  intruder_radius_ = intruder_ >= 0 ? radius_[static_cast<std::size_t>(intruder_)] : 0.0;
}

void CavityFinder::cover_disk(double x, double y, double r) {
  // Cells whose centre x0 + (i + 1/2) h lies within [x - r, x + r].
  const int i0 = std::max(0, static_cast<int>(std::ceil((x - r - box_.xmin) / h_ - 0.5)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((x + r - box_.xmin) / h_ - 0.5)));
  const int j0 = std::max(0, static_cast<int>(std::ceil((y - r - box_.ymin) / h_ - 0.5)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((y + r - box_.ymin) / h_ - 0.5)));
  const double r2 = r * r;
  for (int j = j0; j <= j1; ++j) {
    const double dy = box_.ymin + (j + 0.5) * h_ - y;
    auto* row = &state_[static_cast<std::size_t>(j) * nx_];
    for (int i = i0; i <= i1; ++i) {
      const double dx = box_.xmin + (i + 0.5) * h_ - x;
      if (dx * dx + dy * dy < r2) row[i] = kCovered;
    }
  }
}

Cavity CavityFinder::find(const sim::Frame& frame) {
  Cavity out;
  state_.assign(static_cast<std::size_t>(nx_) * ny_, kEmpty);
  if (intruder_ < 0) return out;
  const float* p = frame.position.data();
  for (std::size_t g = 0; g < grain_count_; ++g) cover_disk(p[2 * g], p[2 * g + 1], radius_[g]);
  const auto k = static_cast<std::size_t>(intruder_);
  const double xi = p[2 * k], yi = p[2 * k + 1], ri = intruder_radius_;
  cover_disk(xi, yi, ri);

  // Seeds: empty cells within r_int + h of the centre, on or behind the centre along the motion.
  queue_.clear();
  const double reach = ri + h_;
  const int i0 = std::max(0, static_cast<int>(std::floor((xi - reach - box_.xmin) / h_)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::ceil((xi + reach - box_.xmin) / h_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((yi - reach - box_.ymin) / h_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::ceil((yi + reach - box_.ymin) / h_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
      if (state_[c] != kEmpty) continue;
      const double dx = box_.xmin + (i + 0.5) * h_ - xi, dy = box_.ymin + (j + 0.5) * h_ - yi;
      if (dx * dx + dy * dy > reach * reach || dx * ux_ + dy * uy_ > 0.0) continue;
      state_[c] = kCavity;
      queue_.push_back(static_cast<std::int32_t>(c));
    }
  // 4-connected flood fill over empty cells.
  double pmin = 0.0, pmax = 0.0;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int c = queue_[head];
    const int i = c % nx_, j = c / nx_;
    const double proj = (box_.xmin + (i + 0.5) * h_ - xi) * ux_ + (box_.ymin + (j + 0.5) * h_ - yi) * uy_;
    if (head == 0 || proj < pmin) pmin = proj;
    if (head == 0 || proj > pmax) pmax = proj;
    auto push = [&](int ii, int jj) {
      if (ii < 0 || jj < 0 || ii >= nx_ || jj >= ny_) return;
      const std::size_t n = static_cast<std::size_t>(jj) * nx_ + ii;
      if (state_[n] != kEmpty) return;
      state_[n] = kCavity;
      queue_.push_back(static_cast<std::int32_t>(n));
    };
    push(i - 1, j);
    push(i + 1, j);
    push(i, j - 1);
    push(i, j + 1);
  }
  out.cells = queue_.size();
  out.area = static_cast<double>(out.cells) * h_ * h_;
  out.area_over_intruder = ri > 0.0 ? out.area / (std::numbers::pi * ri * ri) : 0.0;
  out.length = out.cells > 0 ? pmax - pmin + h_ : 0.0;
  return out;
}

}  // namespace chainscope::graph
