// Invariants of the integrator and the contact law: energy without damping or friction,
// momentum without walls, and the same numbers for any thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>

#include "common/same_run.hpp"
#include "common/test_scenes.hpp"
#include "common/tolerance.hpp"

using namespace chainscope;
using chainscope::testing::isolated_scene;
using chainscope::testing::expect_same_events;
using chainscope::testing::expect_same_frames;

namespace {

// Every loop of these small worlds runs in parallel from 64 items on (Threading::parallel_min).
constexpr std::int64_t kParallelFrom = 64;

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

// A square cell of side `cell` with floor friction, the intruder moving at `speed` from
// x = -reach to +reach through the gas the test puts in it.
sim::Scene intruder_in_gas(double cell = 0.4, double reach = 0.02, double speed = 0.05) {
  sim::Scene s = isolated_scene(cell);
  s.basal.scale = 1.0;
  s.intruder.enabled = true;
  s.intruder.start = {-reach, 0.0};
  s.intruder.end = {reach, 0.0};
  s.intruder.speed = speed;
  return s;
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
  const sim::Scene s = intruder_in_gas();
  const auto gas = random_gas(3000, 0.2, 0.05, 3);
  auto run = [&](int threads) {
    sim::World w(s, gas, 3.2e-6);
    w.set_threading({threads, kParallelFrom});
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
  const auto [f1, e1] = run(1);
  const auto [f2, e2] = run(2);
  expect_same_frames(f1, f2);
  expect_same_events(e1, e2);
  EXPECT_GT(e1.size(), 0u);
}

// The same with sleeping at work: grains come to rest, fall asleep and are woken by the
// intruder, and the index lists of awake grains and active pairs are long enough for
// every loop to run in parallel.
TEST(Invariants, ThreadCountDoesNotChangeResultsWhileGrainsSleepAndWake) {
  const sim::Scene s = intruder_in_gas(0.3, 0.1, 0.2);
  const auto gas = random_gas(1500, 0.15, 0.01, 5);  // area fraction 0.27
  auto run = [&](int threads) {
    sim::World w(s, gas, 3.2e-6);
    w.set_threading({threads, kParallelFrom});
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
  const auto [f1, e1, asleep1, wakes1] = run(1);
  const auto [f2, e2, asleep2, wakes2] = run(2);
  EXPECT_GT(asleep1, 500u);
  EXPECT_GT(wakes1, 20);
  EXPECT_EQ(asleep1, asleep2);
  EXPECT_EQ(wakes1, wakes2);
  expect_same_frames(f1, f2);
  expect_same_events(e1, e2);
}

// World::advance (what `chainscope simulate` calls between frames: one parallel region for
// all the steps of an all-awake world) gives the steps of step() called one by one, to the
// last bit, with each step's drag and events in its record.
TEST(Invariants, AdvanceGivesTheStepsOfStepOneByOne) {
  const sim::Scene s = intruder_in_gas();
  const auto gas = random_gas(3000, 0.2, 0.05, 3);
  struct Run {
    std::vector<sim::Frame> frames;
    std::vector<sim::ContactEvent> events;
    std::vector<sim::World::StepRecord> records;
  };
  const auto stepped = [&](int threads, bool advance) {
    sim::World w(s, gas, 3.2e-6);
    w.set_threading({threads, kParallelFrom});
    w.set_intruder_moving(true);
    w.initialize();
    Run r;
    for (int block = 0; block < 6; ++block) {
      if (advance) {
        EXPECT_EQ(w.advance(500, true), 500);
        for (auto rec : w.step_records()) {
          rec.events_end += r.events.size();
          r.records.push_back(rec);
        }
        r.events.insert(r.events.end(), w.events().begin(), w.events().end());
        w.clear_events();
      } else {
        for (int k = 1; k <= 500; ++k) {
          w.step(k == 500);
          r.events.insert(r.events.end(), w.events().begin(), w.events().end());
          w.clear_events();
          r.records.push_back({w.time(), w.drag_x(), w.drag_y(), r.events.size()});
        }
      }
      r.frames.push_back(w.make_frame(r.frames.size()));
    }
    return r;
  };
  const Run one = stepped(1, false), two = stepped(2, true), two_one_by_one = stepped(2, false);
  for (const Run* r : {&two, &two_one_by_one}) {
    expect_same_frames(one.frames, r->frames);
    expect_same_events(one.events, r->events);
    ASSERT_EQ(one.records.size(), 3000u);
    ASSERT_EQ(r->records.size(), 3000u);
    for (std::size_t k = 0; k < one.records.size(); ++k) {
      EXPECT_EQ(one.records[k].time, r->records[k].time) << "step " << k + 1;
      EXPECT_EQ(one.records[k].drag_x, r->records[k].drag_x) << "step " << k + 1;
      EXPECT_EQ(one.records[k].drag_y, r->records[k].drag_y) << "step " << k + 1;
      EXPECT_EQ(one.records[k].events_end, r->records[k].events_end) << "step " << k + 1;
    }
  }
  EXPECT_GT(one.events.size(), 0u);
  double drag = 0.0;
  for (const auto& rec : one.records) drag = std::max(drag, std::hypot(rec.drag_x, rec.drag_y));
  EXPECT_GT(drag, 0.0);  // the intruder meets grains: the drag records are not all zero
}

// A blow-up ends advance() after the step that detected it, at the same step and with the
// same message on 1 and 2 threads: an overlap beyond run.max_overlap (grains far too fast
// for the time step), and a grain whose spin is not finite.
TEST(Invariants, BlowUpEndsAdvanceAtTheSameStepOnAnyThreadCount) {
  const sim::Scene s = isolated_scene(0.4);
  auto fast = random_gas(3000, 0.2, 20.0, 4);  // up to 20 m/s: 0.2 mm and more per step
  const auto calm = random_gas(3000, 0.2, 0.05, 5);
  // `spin`: after 10 clean steps, grain 1234 spins infinitely fast.
  const auto stop = [&](const std::vector<sim::GrainInit>& gas, double dt, int threads, bool spin = false) {
    sim::World w(s, gas, dt);
    w.set_threading({threads, kParallelFrom});
    w.initialize();
    if (spin) {
      EXPECT_EQ(w.advance(10, false), 10);
      EXPECT_FALSE(w.blow_up().detected);
      w.grains().omega[1234] = std::numeric_limits<double>::infinity();
    }
    const std::int64_t done = w.advance(1000, false);
    EXPECT_EQ(static_cast<std::size_t>(done), w.step_records().size());
    return std::tuple{done, w.step_index(), w.blow_up().detected, w.blow_up().what};
  };
  const auto overlap1 = stop(fast, 1e-5, 1), overlap2 = stop(fast, 1e-5, 2);
  const auto spin1 = stop(calm, 3.2e-6, 1, true), spin2 = stop(calm, 3.2e-6, 2, true);
  EXPECT_TRUE(std::get<2>(overlap1));
  EXPECT_NE(std::get<3>(overlap1).find("overlap of grains"), std::string::npos) << std::get<3>(overlap1);
  EXPECT_LT(std::get<0>(overlap1), 1000);
  EXPECT_EQ(std::get<0>(overlap1), std::get<1>(overlap1));  // steps done = the step index
  EXPECT_EQ(overlap1, overlap2);
  EXPECT_EQ(spin1, (std::tuple{std::int64_t{1}, std::int64_t{11}, true,
                               std::string("grain 1234 has a non-finite position or velocity")}));
  EXPECT_EQ(spin1, spin2);
}
