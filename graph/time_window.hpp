// A time window for averages (docs/analyses.md, section 5). By default the one in which the
// intruder's centre is inside the ROI's x-range, taken from the intruder's positions in the
// frames: from the first to the last frame that has it inside (both included).
#pragma once
#include <limits>
#include <span>

namespace chainscope::graph {

struct TimeWindow {
  double start = std::numeric_limits<double>::quiet_NaN();  // s
  double end = std::numeric_limits<double>::quiet_NaN();    // s
  bool empty() const { return !(start <= end); }
  bool contains(double t) const { return t >= start && t <= end; }
};

// First and last times[k] whose x[k] lies in [xmin, xmax]; empty if none does.
TimeWindow window_inside(std::span<const double> times, std::span<const double> x, double xmin, double xmax);

}  // namespace chainscope::graph
