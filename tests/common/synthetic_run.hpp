// A deterministic synthetic event stream for the chain report: grains on a square lattice
// (spacing 4.5 mm, radius 2 mm) around an intruder moving along +x, lattice bonds as
// contacts (1.3 per grain), each normal force oscillating in time with its own period
// and phase (so bonds enter and leave the bearing network and chains form and break),
// grains ahead of the intruder drifting with it (creep), edge grains touching the walls,
// and drag samples summing the intruder's contact forces. Not physics: a stream with the
// shape and size of a real run, for end-to-end tests and for timing track-chains on a
// base-size file (89 x 89 = 7,921 grains, ~10,200 contacts per frame).
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "sim/model/event_sink.hpp"
#include "sim/scene/run_geometry.hpp"
#include "sim/scene/scene_loader.hpp"

namespace chainscope::test {

struct SyntheticRunOptions {
  int columns = 16, rows = 16;
  std::size_t frames = 40;
  double frame_interval = 0.01;  // s
  double drag_interval = 0.001;  // s
  double speed = 0.02;           // m/s, V0
  std::uint64_t seed = 7;
};

inline std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
inline double unit(std::uint64_t h) { return static_cast<double>(h >> 11) * 0x1.0p-53; }

class SyntheticRun {
 public:
  explicit SyntheticRun(SyntheticRunOptions o) : o_(o) {
    const double s = kSpacing;
    const double w = std::max(0.06, o.columns * s + 0.02), h = std::max(0.06, o.rows * s + 0.02);
    sim::Scene scene;
    scene.cell.width = w;
    scene.cell.height = h;
    scene.intruder.start = {-0.25 * w, 0.0};
    scene.intruder.end = {0.25 * w, 0.0};
    scene.intruder.speed = o.speed;
    scene.run.frame_interval = o.frame_interval;
    scene.run.drag_interval = o.drag_interval;
    info_.geometry = sim::run_geometry(scene);
    info_.scene_toml = sim::scene_to_toml(scene);
    const std::size_t n = static_cast<std::size_t>(o.columns) * static_cast<std::size_t>(o.rows);
    info_.bodies.radius.assign(n, kRadius);
    info_.bodies.mass.assign(n, 5e-5);
    info_.bodies.kind.assign(n, 0);
    info_.bodies.radius.push_back(0.008);
    info_.bodies.mass.push_back(5e-3);
    info_.bodies.kind.push_back(1);
    info_.walls = {-w / 2, w / 2, -h / 2, h / 2};
    info_.dt = 3.2e-6;
    info_.chainscope_version = "synthetic";
    info_.created = "2000-01-01T00:00:00Z";
    for (int j = 0; j < o.rows; ++j)
      for (int i = 0; i < o.columns; ++i) {
        lattice_.push_back((i - 0.5 * (o.columns - 1)) * s);
        lattice_.push_back((j - 0.5 * (o.rows - 1)) * s);
      }
    // Bonds to the right (present with probability 0.85, 1 to 2 N) and upper neighbours
    // (0.45, 0.3 to 0.8 N): 1.3 contacts per grain, as in the base case, and bearing
    // chains mostly along the motion.
    for (int j = 0; j < o.rows; ++j)
      for (int i = 0; i < o.columns; ++i)
        for (int d = 0; d < 2; ++d) {
          const int i2 = i + (d == 0), j2 = j + (d == 1);
          if (i2 >= o.columns || j2 >= o.rows) continue;
          const std::uint64_t hsh = splitmix(o.seed * 1000003u + static_cast<std::uint64_t>((j * o.columns + i) * 2 + d));
          if (unit(hsh) >= (d == 0 ? 0.85 : 0.45)) continue;
          Bond b;
          b.a = static_cast<std::uint32_t>(j * o.columns + i);
          b.b = static_cast<std::uint32_t>(j2 * o.columns + i2);
          b.f0 = d == 0 ? 1.0 + unit(splitmix(hsh + 1)) : 0.3 + 0.5 * unit(splitmix(hsh + 1));
          b.period = 0.05 + 0.25 * unit(splitmix(hsh + 2));
          b.phase = 2 * std::numbers::pi * unit(splitmix(hsh + 3));
          bonds_.push_back(b);
        }
  }
  const sim::RunInfo& info() const { return info_; }

  // Emits the whole stream into `sink`, in the simulator's order.
  void emit(sim::EventSink& sink) const {
    sink.on_start(info_);
    sim::Frame frame;
    std::size_t drag_k = 1;
    for (std::size_t f = 0; f < o_.frames; ++f) {
      const double t = static_cast<double>(f) * o_.frame_interval;
      for (; static_cast<double>(drag_k) * o_.drag_interval <= t + 1e-12; ++drag_k) {
        sim::DragSample d;
        d.time = static_cast<double>(drag_k) * o_.drag_interval;
        const double fx = 2.0 + 0.5 * std::sin(40.0 * d.time) + 0.3 * std::sin(157.0 * d.time);
        d.force[0] = fx;
        d.force[1] = 0.1 * std::cos(23.0 * d.time);
        d.force_max = 1.2 * fx;
        sink.on(sim::DragSampled{d});
      }
      make_frame(f, t, frame);
      sink.on(sim::FrameReady{frame});
    }
    sink.on_finish();
  }

  void make_frame(std::size_t f, double t, sim::Frame& fr) const {
    const std::size_t n = lattice_.size() / 2, bodies = n + 1;
    fr.index = f;
    fr.time = t;
    fr.step = static_cast<std::int64_t>(f) * 3125;
    fr.position.assign(2 * bodies, 0.0f);
    fr.velocity.assign(2 * bodies, 0.0f);
    fr.angle.assign(bodies, 0.0f);
    fr.angular_velocity.assign(bodies, 0.0f);
    fr.contacts.clear();
    const double xi = info_.geometry.intruder_start.x() + o_.speed * t, yi = 0.0;
    const double s = kSpacing;
    // Grains ahead of the intruder are pushed along +x, less with distance (creep).
    for (std::size_t k = 0; k < n; ++k) {
      const double x = lattice_[2 * k], y = lattice_[2 * k + 1];
      const double dist = std::hypot(x - xi, y - yi);
      const double push = x > xi ? 0.3 * s * std::exp(-dist / (2 * s)) * std::min(1.0, t / 0.1) : 0.0;
      fr.position[2 * k] = static_cast<float>(x + push);
      fr.position[2 * k + 1] = static_cast<float>(y + 0.05 * push);
    }
    fr.position[2 * n] = static_cast<float>(xi);
    fr.position[2 * n + 1] = static_cast<float>(yi);
    auto add = [&](std::uint32_t a, std::int32_t b, double fn, double nx, double ny, double px, double py) {
      sim::ContactRecord c;
      c.body_a = a;
      c.body_b = b;
      c.normal_force = static_cast<float>(fn);
      c.tangential_force = static_cast<float>(0.1 * fn);
      c.normal[0] = static_cast<float>(nx);
      c.normal[1] = static_cast<float>(ny);
      c.point[0] = static_cast<float>(px);
      c.point[1] = static_cast<float>(py);
      fr.contacts.push_back(c);
    };
    for (const auto& b : bonds_) {
      const double fn = b.f0 * (1.0 + 0.9 * std::sin(2 * std::numbers::pi * t / b.period + b.phase));
      const double ax = fr.position[2 * b.a], ay = fr.position[2 * b.a + 1];
      const double bx = fr.position[2 * b.b], by = fr.position[2 * b.b + 1];
      const double l = std::hypot(bx - ax, by - ay);
      add(b.a, static_cast<std::int32_t>(b.b), fn, (bx - ax) / l, (by - ay) / l, 0.5 * (ax + bx), 0.5 * (ay + by));
    }
    // The intruder touches the grains in a ring around it, strongly (always bearing).
    for (std::size_t k = 0; k < n; ++k) {
      const double dx = fr.position[2 * k] - xi, dy = fr.position[2 * k + 1] - yi;
      const double d = std::hypot(dx, dy);
      if (d < 0.008 + kRadius - 0.25 * s || d > 0.008 + kRadius + 0.6 * s) continue;
      const double fn = 3.0 + std::cos(7.0 * t + static_cast<double>(k));
      add(static_cast<std::uint32_t>(n), static_cast<std::int32_t>(k), fn, dx / d, dy / d, xi + 0.008 * dx / d,
          yi + 0.008 * dy / d);
    }
    // Edge grains lean on the walls, weakly.
    for (int j = 0; j < o_.rows; ++j)
      for (int i : {0, o_.columns - 1}) {
        const auto k = static_cast<std::uint32_t>(j * o_.columns + i);
        add(k, i == 0 ? sim::kWallLeft : sim::kWallRight, 0.05, i == 0 ? -1.0 : 1.0, 0.0, fr.position[2 * k],
            fr.position[2 * k + 1]);
      }
  }

  static constexpr double kSpacing = 0.0045;  // m
  static constexpr double kRadius = 0.002;    // m

 private:
  struct Bond {
    std::uint32_t a = 0, b = 0;
    double f0 = 1.0, period = 0.1, phase = 0.0;
  };
  SyntheticRunOptions o_;
  sim::RunInfo info_;
  std::vector<double> lattice_;
  std::vector<Bond> bonds_;
};

}  // namespace chainscope::test
