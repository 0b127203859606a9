#include "tracking/intruder_motion.hpp"

#include <cmath>

#include "tracking/chain_events.hpp"

namespace chainscope::tracking {

void IntruderMotion::reset(const sim::RunInfo& info) {
  direction_ = motion_direction(info.geometry);
  mean_speed_ = 0.0;
  moving_frames_ = 0;
}

void IntruderMotion::see(const sim::Frame& frame) {
  const Eigen::Vector2d v(frame.intruder_velocity[0], frame.intruder_velocity[1]);
  const double speed = v.norm();
  if (!(speed > 0.0) || !std::isfinite(speed)) return;
  direction_ = v / speed;
  ++moving_frames_;
  mean_speed_ += (speed - mean_speed_) / static_cast<double>(moving_frames_);
}

}  // namespace chainscope::tracking
