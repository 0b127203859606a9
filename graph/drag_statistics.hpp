// Drag statistics (docs/analyses.md, section 8): F_D(t) = |F| of each drag sample (the
// sample's mean resultant of the grain forces on the intruder), and over a time window its
// mean with a block-averaged standard error (block_average.hpp), its standard deviation,
// and its maximum (the largest magnitude within any sample interval, /drag/force_max). The
// intruder's floor friction mu_iw m_int g is not part of F_D; it is carried along so a user
// can add it.
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "graph/time_window.hpp"
#include "sim/model/frame.hpp"

namespace chainscope::graph {

struct DragStatistics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  TimeWindow window;
  std::size_t samples = 0;  // samples with time in the window
  double mean = kNaN;       // N
  double std_error = kNaN;  // N
  double std = kNaN;        // N
  double max = kNaN;        // N
  double intruder_floor_friction = 0.0;  // N
};

inline double drag_magnitude(const sim::DragSample& s) { return std::hypot(s.force[0], s.force[1]); }

DragStatistics drag_statistics(std::span<const sim::DragSample> samples, const TimeWindow& window,
                               double intruder_floor_friction);

}  // namespace chainscope::graph
