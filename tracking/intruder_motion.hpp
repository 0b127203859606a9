// The intruder's motion as the frames give it (docs/analyses.md, section 7): its direction,
// that of its velocity in the last frame where it moved, and its mean speed over the frames
// where it moved. The analyses that need V0 or the direction of motion (chain orientation,
// creep, the drag window of a break) take them from here, so they hold for any drive
// (intruder.drive); before the intruder first moves the direction is that of its guide,
// start -> end.
#pragma once
#include <Eigen/Core>

#include "sim/model/run_info.hpp"

namespace chainscope::tracking {

class IntruderMotion {
 public:
  void reset(const sim::RunInfo& info);
  void see(const sim::Frame& frame);
  const Eigen::Vector2d& direction() const { return direction_; }
  // m/s; 0 until a frame shows the intruder moving.
  double mean_speed() const { return mean_speed_; }

 private:
  Eigen::Vector2d direction_{1.0, 0.0};
  // A running mean: frames of one speed give that speed to the last bit (the speed drive's V0).
  double mean_speed_ = 0.0;
  long moving_frames_ = 0;
};

}  // namespace chainscope::tracking
