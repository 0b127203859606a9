// The half kick and drift (sim/half_kick_drift.hpp), whichever variant the CPU runs
// (AVX2 or the x86-64 baseline), against the update written out one grain at a time:
// the same bits for every grain, over all grains or through an index list, and the
// largest displacement from the reference positions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <vector>

#include "sim/half_kick_drift.hpp"

using namespace chainscope;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Grains {
  std::vector<double> x, y, vx, vy, om, ang, fx, fy, tq, im, ii, xr, yr;
  explicit Grains(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (auto* v : {&x, &y, &vx, &vy, &om, &ang, &fx, &fy, &tq, &im, &ii, &xr, &yr}) v->resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      x[k] = 0.1 * u(rng);
      y[k] = 0.1 * u(rng);
      // A held grain at rest (v = F = 0) every fifth, as in a resting packing.
      const bool held = k % 5 == 0;
      vx[k] = held ? 0.0 : 0.01 * u(rng);
      vy[k] = held ? 0.0 : 0.01 * u(rng);
      fx[k] = held ? 0.0 : 1e-3 * u(rng);
      fy[k] = held ? 0.0 : 1e-3 * u(rng);
      om[k] = 3.0 * u(rng);
      ang[k] = 3.0 * u(rng);
      tq[k] = 1e-6 * u(rng);
      im[k] = 1.0 / (1e-4 * (1.5 + u(rng)));
      ii[k] = 1.0 / (1e-10 * (1.5 + u(rng)));
      xr[k] = x[k] + 1e-4 * u(rng);
      yr[k] = y[k] + 1e-4 * u(rng);
    }
  }
  sim::HalfKickDriftArrays arrays() {
    return {.x = x.data(), .y = y.data(), .vx = vx.data(), .vy = vy.data(), .omega = om.data(), .angle = ang.data(),
            .fx = fx.data(), .fy = fy.data(), .torque = tq.data(), .inv_mass = im.data(), .inv_inertia = ii.data(),
            .x_ref = xr.data(), .y_ref = yr.data()};
  }
  // The update of grain k written out, in the order of docs/physics.md, section 6; returns
  // its squared displacement from the reference position.
  double step_one(std::size_t k, double h, double dt) {
    vx[k] = vx[k] + (h * fx[k]) * im[k];
    vy[k] = vy[k] + (h * fy[k]) * im[k];
    om[k] = om[k] + (h * tq[k]) * ii[k];
    x[k] = x[k] + dt * vx[k];
    y[k] = y[k] + dt * vy[k];
    ang[k] = ang[k] + dt * om[k];
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    return dx * dx + dy * dy;
  }
};

void expect_same(const Grains& a, const Grains& b) {
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    ASSERT_TRUE(same_bits(a.x[k], b.x[k]) && same_bits(a.y[k], b.y[k])) << "position of grain " << k;
    ASSERT_TRUE(same_bits(a.vx[k], b.vx[k]) && same_bits(a.vy[k], b.vy[k])) << "velocity of grain " << k;
    ASSERT_TRUE(same_bits(a.om[k], b.om[k]) && same_bits(a.ang[k], b.ang[k])) << "rotation of grain " << k;
  }
}

}  // namespace

TEST(HalfKickDrift, EveryGrainOfARangeGetsTheScalarUpdateToTheLastBit) {
  const double dt = 3.2e-6, h = 0.5 * dt;
  // 4,003 grains: the range [5, 3998) starts and ends off any vector width.
  Grains kernel(4003, 7), scalar(4003, 7);
  const double got = sim::half_kick_drift(kernel.arrays(), nullptr, 5, 3998, h, dt);
  double want = 0.0;
  for (std::size_t k = 5; k < 3998; ++k) want = std::max(want, scalar.step_one(k, h, dt));
  expect_same(kernel, scalar);
  EXPECT_TRUE(same_bits(got, want));
  EXPECT_GT(want, 0.0);
}

TEST(HalfKickDrift, AnIndexListUpdatesOnlyItsGrains) {
  const double dt = 3.2e-6, h = 0.5 * dt;
  Grains kernel(5000, 11), scalar(5000, 11);
  std::vector<std::uint32_t> list;
  for (std::uint32_t k = 3; k < 5000; k += 3) list.push_back(k);
  const double got = sim::half_kick_drift(kernel.arrays(), list.data(), 1, static_cast<std::int64_t>(list.size()), h, dt);
  double want = 0.0;
  for (std::size_t q = 1; q < list.size(); ++q) want = std::max(want, scalar.step_one(list[q], h, dt));
  expect_same(kernel, scalar);  // list[0] and every grain not listed are untouched in both
  EXPECT_TRUE(same_bits(got, want));
}

TEST(HalfKickDrift, WalkingDownGivesTheSameBitsAsWalkingUp) {
  // A thread of a team walks the end of its range down (WorkSplit::walk); the order must not
  // matter, neither over a range nor through an index list.
  const double dt = 3.2e-6, h = 0.5 * dt;
  Grains up(4003, 5), down(4003, 5), scalar(4003, 5);
  const double got_up = sim::half_kick_drift(up.arrays(), nullptr, 5, 3998, h, dt, false);
  const double got_down = sim::half_kick_drift(down.arrays(), nullptr, 5, 3998, h, dt, true);
  double want = 0.0;
  for (std::size_t k = 5; k < 3998; ++k) want = std::max(want, scalar.step_one(k, h, dt));
  expect_same(down, scalar);
  expect_same(down, up);
  EXPECT_TRUE(same_bits(got_down, want));
  EXPECT_TRUE(same_bits(got_up, want));

  Grains listed(5000, 13), listed_scalar(5000, 13);
  std::vector<std::uint32_t> list;
  for (std::uint32_t k = 2; k < 5000; k += 2) list.push_back(k);
  const double got = sim::half_kick_drift(listed.arrays(), list.data(), 3, static_cast<std::int64_t>(list.size()) - 1, h, dt, true);
  double want_listed = 0.0;
  for (std::size_t q = 3; q + 1 < list.size(); ++q) want_listed = std::max(want_listed, listed_scalar.step_one(list[q], h, dt));
  expect_same(listed, listed_scalar);  // list[0..2], the last listed grain and the unlisted ones are untouched
  EXPECT_TRUE(same_bits(got, want_listed));
}

TEST(HalfKickDrift, AHeldGrainDoesNotMove) {
  Grains g(64, 3);
  const double x = g.x[10], y = g.y[10];  // grain 10 is held: v = F = 0
  sim::half_kick_drift(g.arrays(), nullptr, 0, 64, 1.6e-6, 3.2e-6);
  EXPECT_TRUE(same_bits(g.x[10], x));
  EXPECT_TRUE(same_bits(g.y[10], y));
  EXPECT_EQ(g.vx[10], 0.0);
}
