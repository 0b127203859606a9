// Invariants of the integrator and the contact law: energy without damping or friction,
// momentum without walls, and the same numbers for any thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <tuple>

#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;

namespace {

// Random non-overlapping grains with random velocities inside a square of half-side `half`
// (random sequential addition: keep the area fraction well below 0.5).
std::vector<sim::GrainInit> random_gas(int n, double half, double speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<sim::GrainInit> g;
  while (static_cast<int>(g.size()) < n) {
    const double r = (g.size() % 2) ? 0.0025 : 0.002;
    sim::GrainInit c{u(rng) * (half - r), u(rng) * (half - r), r, speed * u(rng), speed * u(rng), 100 * u(rng)};
    bool ok = true;
    for (const auto& o : g) ok = ok && std::hypot(o.x - c.x, o.y - c.y) > o.r + c.r;
    if (ok) g.push_back(c);
  }
  return g;
}

// Kinetic energy plus the Hertz elastic energy (8/15) E* sqrt(R*) delta^(5/2) of every contact.
double total_energy(const sim::World& w) {
  const auto& g = w.grains();
  double e = w.kinetic_energy();
  const auto& p = w.neighbours().pairs();
  const double es = w.grain_grain_law().e_star;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const auto a = p.i[k], b = p.j[k];
    const double d = std::hypot(g.x[b] - g.x[a], g.y[b] - g.y[a]);
    const double ov = g.radius[a] + g.radius[b] - d;
    if (ov > 0) e += 8.0 / 15.0 * es * std::sqrt(g.radius[a] * g.radius[b] / (g.radius[a] + g.radius[b])) * std::pow(ov, 2.5);
  }
  const auto& wb = w.walls();
  const double ew = w.grain_wall_law().e_star;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double r = g.radius[k];
    for (double ov : {r - (g.x[k] - wb.xmin), r - (wb.xmax - g.x[k]), r - (g.y[k] - wb.ymin), r - (wb.ymax - g.y[k])})
      if (ov > 0) e += 8.0 / 15.0 * ew * std::sqrt(r) * std::pow(ov, 2.5);
  }
  return e;
}

}  // namespace

TEST(Invariants, UndampedFrictionlessGasKeepsItsEnergy) {
  sim::Scene s = isolated_scene(0.05);
  s.contacts.grain_grain = {1.0, 0.0};
  s.contacts.grain_wall = {1.0, 0.0};
  sim::World w(s, random_gas(50, 0.025, 0.05, 7), 3.2e-6);
  w.initialize();
  const double e0 = total_energy(w);
  std::size_t events = 0;
  for (int k = 0; k < 60000; ++k) {
    w.step(false);
    events += w.events().size();
    w.clear_events();
  }
  EXPECT_GT(events, 100u);  // it really collided
  EXPECT_REL(total_energy(w), e0, 1e-4);
}

TEST(Invariants, MomentumIsConservedWithoutWalls) {
  sim::Scene s = isolated_scene(1.0);  // walls far away
  auto gas = random_gas(60, 0.03, 0.05, 11);
  sim::World w(s, gas, 3.2e-6);
  w.initialize();
  auto momentum = [&] {
    double px = 0, py = 0;
    for (std::size_t k = 0; k < w.grains().size(); ++k) {
      px += w.grains().mass[k] * w.grains().vx[k];
      py += w.grains().mass[k] * w.grains().vy[k];
    }
    return std::pair{px, py};
  };
  double scale = 0;
  for (std::size_t k = 0; k < w.grains().size(); ++k) scale += w.grains().mass[k] * 0.05;
  const auto [px0, py0] = momentum();
  std::size_t events = 0;
  for (int k = 0; k < 30000; ++k) {
    w.step(false);
    events += w.events().size();
    w.clear_events();
  }
  EXPECT_GT(events, 20u);
  EXPECT_TRUE(w.neighbours().boundary().size() == 0u);
  const auto [px1, py1] = momentum();
  EXPECT_NEAR(px1, px0, 1e-12 * scale);
  EXPECT_NEAR(py1, py0, 1e-12 * scale);
}

// Same scene, 1 and 2 threads: every number of every frame identical to the last bit.
// 3000 grains, every loop in parallel (the threshold lowered for the test).
TEST(Invariants, ThreadCountDoesNotChangeResults) {
  const std::int64_t parallel_min = sim::World::parallel_min();
  sim::World::set_parallel_min(64);
  sim::Scene s = isolated_scene(0.4);
  s.basal.scale = 1.0;
  s.intruder.enabled = true;
  s.intruder.start = {-0.02, 0.0};
  s.intruder.end = {0.02, 0.0};
  s.intruder.speed = 0.05;
  const auto gas = random_gas(3000, 0.2, 0.05, 3);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    sim::World w(s, gas, 3.2e-6);
    w.set_intruder_moving(true);
    w.initialize();
    std::vector<sim::Frame> frames;
    std::vector<sim::ContactEvent> events;
    for (int k = 1; k <= 3000; ++k) {
      const bool rec = k % 500 == 0;
      w.step(rec);
      events.insert(events.end(), w.events().begin(), w.events().end());
      w.clear_events();
      if (rec) frames.push_back(w.make_frame(frames.size()));
    }
    return std::pair{frames, events};
  };
  const int before = omp_get_max_threads();
  const auto [f1, e1] = run(1);
  const auto [f2, e2] = run(2);
  omp_set_num_threads(before);
  sim::World::set_parallel_min(parallel_min);
  ASSERT_EQ(f1.size(), f2.size());
  for (std::size_t k = 0; k < f1.size(); ++k) {
    EXPECT_EQ(f1[k].position, f2[k].position) << "frame " << k;
    EXPECT_EQ(f1[k].velocity, f2[k].velocity);
    EXPECT_EQ(f1[k].angular_velocity, f2[k].angular_velocity);
    ASSERT_EQ(f1[k].contacts.size(), f2[k].contacts.size());
    EXPECT_EQ(0, std::memcmp(f1[k].contacts.data(), f2[k].contacts.data(), f1[k].contacts.size() * sizeof(sim::ContactRecord)));
  }
  ASSERT_EQ(e1.size(), e2.size());
  EXPECT_GT(e1.size(), 0u);
  for (std::size_t k = 0; k < e1.size(); ++k) {
    EXPECT_EQ(e1[k].step, e2[k].step);
    EXPECT_EQ(e1[k].body_a, e2[k].body_a);
    EXPECT_EQ(e1[k].body_b, e2[k].body_b);
  }
}

// The same with sleeping at work: grains come to rest, fall asleep and are woken by the
// intruder, and the index lists of awake grains and active pairs are long enough for
// every loop to run in parallel.
TEST(Invariants, ThreadCountDoesNotChangeResultsWhileGrainsSleepAndWake) {
  sim::Scene s = isolated_scene(0.3);
  s.basal.scale = 1.0;
  s.intruder.enabled = true;
  s.intruder.start = {-0.1, 0.0};
  s.intruder.end = {0.1, 0.0};
  s.intruder.speed = 0.2;
  const auto gas = random_gas(1500, 0.15, 0.01, 5);  // area fraction 0.27
  const std::int64_t parallel_min = sim::World::parallel_min();
  sim::World::set_parallel_min(64);  // the index lists are short: run them in parallel anyway
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    sim::World w(s, gas, 3.2e-6);
    w.set_intruder_moving(true);
    w.initialize();
    std::vector<sim::Frame> frames;
    std::vector<sim::ContactEvent> events;
    for (int k = 1; k <= 12000; ++k) {
      const bool rec = k % 1000 == 0;
      w.step(rec);
      events.insert(events.end(), w.events().begin(), w.events().end());
      w.clear_events();
      if (rec) frames.push_back(w.make_frame(frames.size()));
    }
    return std::tuple{frames, events, w.asleep_count(), w.wake_count()};
  };
  const int before = omp_get_max_threads();
  const auto [f1, e1, asleep1, wakes1] = run(1);
  const auto [f2, e2, asleep2, wakes2] = run(2);
  omp_set_num_threads(before);
  sim::World::set_parallel_min(parallel_min);
  EXPECT_GT(asleep1, 500u);
  EXPECT_GT(wakes1, 20);
  EXPECT_EQ(asleep1, asleep2);
  EXPECT_EQ(wakes1, wakes2);
  ASSERT_EQ(f1.size(), f2.size());
  for (std::size_t k = 0; k < f1.size(); ++k) {
    EXPECT_EQ(f1[k].position, f2[k].position) << "frame " << k;
    EXPECT_EQ(f1[k].velocity, f2[k].velocity);
    EXPECT_EQ(f1[k].angle, f2[k].angle);
    ASSERT_EQ(f1[k].contacts.size(), f2[k].contacts.size());
    EXPECT_EQ(0, std::memcmp(f1[k].contacts.data(), f2[k].contacts.data(), f1[k].contacts.size() * sizeof(sim::ContactRecord)));
  }
  ASSERT_EQ(e1.size(), e2.size());
  for (std::size_t k = 0; k < e1.size(); ++k) {
    EXPECT_EQ(e1[k].step, e2[k].step);
    EXPECT_EQ(e1[k].body_a, e2[k].body_a);
    EXPECT_EQ(e1[k].body_b, e2[k].body_b);
  }
}
