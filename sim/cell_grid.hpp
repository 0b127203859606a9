// A uniform grid of square cells over a box, for finding the disks near a point: built by
// counting sort, cells at least one contact range wide, so every disk that can touch one
// in a cell is in that cell or the eight around it. Points outside the box fall in its
// edge cells. Used by the packing generator and the check of starting grains.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace chainscope::sim {

struct CellGrid {
  double x0 = 0, y0 = 0, cell = 1;
  int nx = 1, ny = 1;
  std::vector<std::uint32_t> start, items;

  void build(const std::vector<double>& x, const std::vector<double>& y, double xmin, double ymin,
             double width, double height, double range) {
    x0 = xmin;
    y0 = ymin;
    nx = std::max(1, static_cast<int>(width / range));
    ny = std::max(1, static_cast<int>(height / range));
    cell = std::max(width / nx, height / ny);
    start.assign(static_cast<std::size_t>(nx) * ny + 1, 0);
    items.resize(x.size());
    std::vector<std::uint32_t> cell_of(x.size());
    for (std::size_t k = 0; k < x.size(); ++k) {
      cell_of[k] = index(x[k], y[k]);
      ++start[cell_of[k] + 1];
    }
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < x.size(); ++k) items[fill[cell_of[k]]++] = static_cast<std::uint32_t>(k);
  }
  // Clamped before the conversion, so a point far outside the box is not undefined behaviour.
  int cx(double x) const { return static_cast<int>(std::clamp((x - x0) / cell, 0.0, static_cast<double>(nx - 1))); }
  int cy(double y) const { return static_cast<int>(std::clamp((y - y0) / cell, 0.0, static_cast<double>(ny - 1))); }
  std::uint32_t index(double x, double y) const { return static_cast<std::uint32_t>(cy(y) * nx + cx(x)); }
  template <class F>
  void for_near(double x, double y, F&& f) const {
    const int ix = cx(x), iy = cy(y);
    for (int yy = std::max(0, iy - 1); yy <= std::min(ny - 1, iy + 1); ++yy)
      for (int xx = std::max(0, ix - 1); xx <= std::min(nx - 1, ix + 1); ++xx) {
        const std::size_t c = static_cast<std::size_t>(yy) * nx + xx;
        for (std::uint32_t s = start[c]; s < start[c + 1]; ++s) f(items[s]);
      }
  }
};

}  // namespace chainscope::sim
