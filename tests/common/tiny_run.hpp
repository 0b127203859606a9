// A run file's events for tests that write one with RunWriter: one grain in a 40 mm cell,
// its frames with one wall contact each.
#pragma once
#include <cstdint>

#include "sim/model/run_info.hpp"

namespace chainscope::testing {

inline sim::RunInfo one_grain_info() {
  sim::RunInfo info;
  info.dt = 1e-5;
  info.bodies.radius = {0.002};
  info.bodies.mass = {5e-5};
  info.bodies.kind = {static_cast<std::uint8_t>(sim::BodyKind::kGrain)};
  info.walls = {-0.02, 0.02, -0.02, 0.02};
  return info;
}

// Frame `index`: 10 steps of 1e-5 s after the one before, the grain moving along x.
inline sim::Frame one_grain_frame(std::size_t index) {
  sim::Frame f;
  f.index = index;
  f.step = static_cast<std::int64_t>(10 * index);
  f.time = 1e-4 * static_cast<double>(index);
  f.position = {0.001f * static_cast<float>(index), 0.0f};
  f.velocity = {0.1f, 0.0f};
  f.angle = {0.0f};
  f.angular_velocity = {0.0f};
  sim::ContactRecord c;
  c.body_a = 0;
  c.body_b = sim::kWallLeft;
  c.normal_force = 1.0f + static_cast<float>(index);
  c.normal[0] = -1.0f;
  c.point[0] = -0.02f;
  f.contacts = {c};
  return f;
}

}  // namespace chainscope::testing
