// The kinematic intruder's path (docs/physics.md, section 1): at `start` until it moves,
// then at constant speed V0 towards `end`, where it stops. World moves the intruder along
// it; the analyses of a run file stored without positions (output.frames = false) find the
// intruder on it.
#pragma once
#include <cmath>

#include "sim/scene/scene.hpp"

namespace chainscope::sim {

struct IntruderPath {
  double start_x = 0.0, start_y = 0.0;
  double dir_x = 1.0, dir_y = 0.0;  // unit vector from start to end
  double travel = 0.0;              // |end - start|, m
  double speed = 0.0;               // V0, m/s

  static IntruderPath from(const Scene::Intruder& in) {
    IntruderPath p;
    p.start_x = in.start.x();
    p.start_y = in.start.y();
    const double dx = in.end.x() - p.start_x, dy = in.end.y() - p.start_y;
    p.travel = std::hypot(dx, dy);
    p.dir_x = dx / p.travel;
    p.dir_y = dy / p.travel;
    p.speed = in.speed;
    return p;
  }

  struct State {
    double x, y;   // centre, m
    bool moving;   // false once it has reached `end`
  };
  // Where it is `t` seconds after it started moving (t >= 0). Computed from the start each
  // time, so no round-off accumulates over 10^7 steps.
  State at(double t) const {
    double travelled = speed * t;
    const bool moving = travelled < travel;
    if (!moving) travelled = travel;  // it stops at `end`
    return {start_x + travelled * dir_x, start_y + travelled * dir_y, moving};
  }
};

}  // namespace chainscope::sim
