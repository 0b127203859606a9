// Hand-built runs for the graph/ tests: bodies placed by hand, contacts added between
// them with the normal and contact point worked out from the positions, exactly as the
// simulator stores them (float32).
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/model/run_info.hpp"
#include "sim/scene/run_geometry.hpp"

namespace chainscope::graph::testing {

class FrameBuilder {
 public:
  // Cell [xmin, xmax] x [ymin, ymax] (the walls), m.
  FrameBuilder(double xmin, double xmax, double ymin, double ymax) {
    info.walls = {xmin, xmax, ymin, ymax};
    info.geometry = sim::run_geometry(sim::Scene());  // the default scene's grains and path
    info.geometry.cell_width = xmax - xmin;
    info.geometry.cell_height = ymax - ymin;
  }

  // Grains first, then at most one intruder (the order of docs/run_file.md, section 1.2).
  int grain(double x, double y, double r) { return add(x, y, r, sim::BodyKind::kGrain); }
  int intruder(double x, double y, double r) { return add(x, y, r, sim::BodyKind::kIntruder); }

  // Contact a -> b (force of a on b): normal from a's centre to b's, point on the line of
  // centres at a's surface less half the overlap.
  void touch(int a, int b, float fn, float ft = 0.0f) {
    const double ax = x(a), ay = y(a), bx = x(b), by = y(b);
    const double d = std::hypot(bx - ax, by - ay);
    const double nx = (bx - ax) / d, ny = (by - ay) / d;
    const double overlap = info.bodies.radius[a] + info.bodies.radius[b] - d;
    const double s = info.bodies.radius[a] - 0.5 * overlap;
    push(a, b, fn, ft, nx, ny, ax + s * nx, ay + s * ny);
  }
  // Contact of grain a with a wall: the point on the wall nearest a's centre.
  void touch_wall(int a, sim::WallId w, float fn, float ft = 0.0f) {
    double nx = 0, ny = 0, px = x(a), py = y(a);
    switch (w) {
      case sim::kWallLeft: nx = -1; px = info.walls.xmin; break;
      case sim::kWallRight: nx = 1; px = info.walls.xmax; break;
      case sim::kWallBottom: ny = -1; py = info.walls.ymin; break;
      case sim::kWallTop: ny = 1; py = info.walls.ymax; break;
    }
    push(a, w, fn, ft, nx, ny, px, py);
  }

  double x(int i) const { return frame.position[2 * i]; }
  double y(int i) const { return frame.position[2 * i + 1]; }

  sim::RunInfo info;
  sim::Frame frame;

 private:
  int add(double px, double py, double r, sim::BodyKind kind) {
    EXPECT_EQ(info.bodies.intruder_index(), -1) << "grains must come before the intruder";
    info.bodies.radius.push_back(r);
    info.bodies.mass.push_back(1.0);
    info.bodies.kind.push_back(static_cast<std::uint8_t>(kind));
    frame.position.push_back(static_cast<float>(px));
    frame.position.push_back(static_cast<float>(py));
    frame.velocity.push_back(0.0f);
    frame.velocity.push_back(0.0f);
    frame.angle.push_back(0.0f);
    frame.angular_velocity.push_back(0.0f);
    return static_cast<int>(info.bodies.radius.size()) - 1;
  }
  void push(int a, int b, float fn, float ft, double nx, double ny, double px, double py) {
    sim::ContactRecord c;
    c.body_a = static_cast<std::uint32_t>(a);
    c.body_b = b;
    c.normal_force = fn;
    c.tangential_force = ft;
    c.normal[0] = static_cast<float>(nx);
    c.normal[1] = static_cast<float>(ny);
    c.point[0] = static_cast<float>(px);
    c.point[1] = static_cast<float>(py);
    frame.contacts.push_back(c);
  }
};

// Difference of two axis angles modulo 180 degrees, in [0, 90].
inline double axis_angle_difference(double a, double b) {
  double d = std::fmod(std::fabs(a - b), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

}  // namespace chainscope::graph::testing
