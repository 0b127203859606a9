// Hand-built runs for the chain tests: N grains (radius 2 mm) and the intruder at index N
// (radius 8 mm, default scene: d_g = 4.5 mm, V0 = 2.7 mm/s, motion +x), frames whose
// positions and contacts are set one by one.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/model/event_sink.hpp"
#include "sim/model/frame.hpp"
#include "sim/scene/run_geometry.hpp"
#include "tracking/chain_events.hpp"

namespace chainscope::test {

inline sim::RunInfo make_run_info(std::size_t grains, double grain_radius = 0.002) {
  sim::RunInfo info;
  info.bodies.radius.assign(grains, grain_radius);
  info.bodies.mass.assign(grains, 1e-4);
  info.bodies.kind.assign(grains, static_cast<std::uint8_t>(sim::BodyKind::kGrain));
  info.bodies.radius.push_back(0.008);
  info.bodies.mass.push_back(5e-3);
  info.bodies.kind.push_back(static_cast<std::uint8_t>(sim::BodyKind::kIntruder));
  info.walls = {-0.2, 0.2, -0.2, 0.2};
  info.geometry = sim::run_geometry(sim::Scene());  // the default scene's cell, grains and path
  info.dt = 3.2e-6;
  return info;
}

// Builds one frame: positions kept from the previous frame unless moved, contacts set anew.
class FrameBuilder {
 public:
  explicit FrameBuilder(const sim::RunInfo& info) : bodies_(info.bodies.size()) {
    frame_.position.assign(2 * bodies_, 0.0f);
    frame_.velocity.assign(2 * bodies_, 0.0f);
    frame_.angle.assign(bodies_, 0.0f);
    frame_.angular_velocity.assign(bodies_, 0.0f);
  }
  FrameBuilder& at(std::uint32_t body, double x, double y) {
    frame_.position[2 * body] = static_cast<float>(x);
    frame_.position[2 * body + 1] = static_cast<float>(y);
    return *this;
  }
  FrameBuilder& move(std::uint32_t body, double dx, double dy) {
    return at(body, frame_.position[2 * body] + dx, frame_.position[2 * body + 1] + dy);
  }
  // A contact a -> b with normal force fn (N); b may be a wall id.
  FrameBuilder& contact(std::uint32_t a, std::int32_t b, float fn, float ft = 0.0f) {
    sim::ContactRecord c;
    c.body_a = a;
    c.body_b = b;
    c.normal_force = fn;
    c.tangential_force = ft;
    if (b >= 0) {
      const double dx = frame_.position[2 * b] - frame_.position[2 * a];
      const double dy = frame_.position[2 * b + 1] - frame_.position[2 * a + 1];
      const double l = std::hypot(dx, dy);
      c.normal[0] = static_cast<float>(dx / l);
      c.normal[1] = static_cast<float>(dy / l);
    }
    frame_.contacts.push_back(c);
    return *this;
  }
  // The intruder's velocity as the frame stores it (m/s).
  FrameBuilder& intruder_velocity(double vx, double vy) {
    frame_.intruder_velocity = {vx, vy};
    return *this;
  }
  FrameBuilder& clear_contacts() {
    frame_.contacts.clear();
    return *this;
  }
  // The frame with this index and time; contacts stay for the next frame unless cleared.
  const sim::Frame& frame(std::size_t index, double time) {
    frame_.index = index;
    frame_.time = time;
    frame_.step = static_cast<std::int64_t>(index) * 3125;
    return frame_;
  }

 private:
  std::size_t bodies_;
  sim::Frame frame_;
};

// Records what the tracker emits.
struct ChainLog final : tracking::ChainListener {
  std::vector<tracking::ChainRecord> formed, broken, unbroken;
  std::vector<tracking::ChainHistory> broken_history;
  std::size_t frames = 0;
  void on(const tracking::ChainFormed& e) override { formed.push_back(e.chain); }
  void on(const tracking::ChainBroken& e) override {
    broken.push_back(e.chain);
    broken_history.push_back(e.history);
  }
  void on(const tracking::ChainUnbroken& e) override { unbroken.push_back(e.chain); }
  void on(const tracking::FrameTracked&) override { ++frames; }
};

}  // namespace chainscope::test
