#include "graph/regions.hpp"

#include <algorithm>
#include <cmath>

#include "sim/model/errors.hpp"

namespace chainscope::graph {

std::string roman_numeral(int k) {
  static constexpr std::pair<int, const char*> kDigits[] = {
      {1000, "M"}, {900, "CM"}, {500, "D"}, {400, "CD"}, {100, "C"}, {90, "XC"}, {50, "L"},
      {40, "XL"},  {10, "X"},   {9, "IX"},  {5, "V"},    {4, "IV"},  {1, "I"}};
  std::string out;
  for (const auto& [value, digits] : kDigits)
    while (k >= value) {
      out += digits;
      k -= value;
    }
  return out;
}

namespace {

std::vector<double> borders(double lo, double hi, int n) {
  std::vector<double> b(static_cast<std::size_t>(n) + 1);
  const double step = (hi - lo) / n;
  for (int k = 0; k <= n; ++k) b[static_cast<std::size_t>(k)] = lo + k * step;
  b.back() = hi;
  return b;
}

// Index k of the half-open interval [b_k, b_k+1) holding v, clamped to the outer intervals.
int interval(const std::vector<double>& b, double v) {
  const int n = static_cast<int>(b.size()) - 1;
  const double step = (b.back() - b.front()) / n;
  int k = static_cast<int>(std::floor((v - b.front()) / step));
  k = std::clamp(k, 0, n - 1);
  // The division can round across a border: settle against the stored borders.
  while (k + 1 < n && v >= b[static_cast<std::size_t>(k) + 1]) ++k;
  while (k > 0 && v < b[static_cast<std::size_t>(k)]) --k;
  return k;
}

}  // namespace

Regions::Regions(const Box& cell, const RegionOptions& options)
    : cell_(cell), columns_(options.columns), rows_(options.rows) {
  if (options.columns < 1 || options.rows < 1)
    throw sim::InputError("regions grid must be at least 1x1 (got " + std::to_string(options.columns) + "x" +
                          std::to_string(options.rows) + ")");
  if (!(options.roi_fraction > 0.0 && options.roi_fraction <= 1.0))
    throw sim::InputError("ROI fraction must be in (0, 1] (got " + std::to_string(options.roi_fraction) + ")");
  if (!(cell.xmax > cell.xmin && cell.ymax > cell.ymin)) throw sim::InputError("the cell has no area");
  x_borders_ = borders(cell.xmin, cell.xmax, columns_);
  y_borders_ = borders(cell.ymin, cell.ymax, rows_);
  const double cx = 0.5 * (cell.xmin + cell.xmax), cy = 0.5 * (cell.ymin + cell.ymax);
  const double hx = 0.5 * options.roi_fraction * (cell.xmax - cell.xmin);
  const double hy = 0.5 * options.roi_fraction * (cell.ymax - cell.ymin);
  roi_ = {cx - hx, cx + hx, cy - hy, cy + hy};
  names_ = {"cell", "roi"};
  for (int k = 1; k <= columns_ * rows_; ++k) names_.push_back(roman_numeral(k));
}

int Regions::column(double x) const { return interval(x_borders_, x); }

// Rows count from the top, intervals from the bottom.
int Regions::row(double y) const { return rows_ - 1 - interval(y_borders_, y); }

int Regions::grid_region(double x, double y) const { return row(y) * columns_ + column(x); }

Box cell_box(const sim::RunInfo& info) {
  const auto& w = info.walls;
  if (w.xmax > w.xmin && w.ymax > w.ymin) return {w.xmin, w.xmax, w.ymin, w.ymax};
  const double hx = 0.5 * info.geometry.cell_width, hy = 0.5 * info.geometry.cell_height;
  return {-hx, hx, -hy, hy};
}

void RegionAssignment::assign(const Regions& regions, const sim::Frame& frame, std::size_t grain_count) {
  grid.resize(grain_count);
  in_roi.resize(grain_count);
  const float* p = frame.position.data();
  for (std::size_t i = 0; i < grain_count; ++i) {
    const double x = p[2 * i], y = p[2 * i + 1];
    grid[i] = static_cast<std::int16_t>(regions.grid_region(x, y));
    in_roi[i] = regions.in_roi(x, y) ? 1 : 0;
  }
}

}  // namespace chainscope::graph
