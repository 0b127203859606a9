// Block averaging on a synthetic AR(1) series x_t = phi x_{t-1} + e_t (e_t ~ N(0, 1),
// seeded). Its variance is 1 / (1 - phi^2) and the exact variance of the mean of n
// samples is (var / n) [1 + 2 sum_{k=1}^{n-1} (1 - k/n) phi^k]; for large n that is
// 2 tau_int var / n with tau_int = (1/2)(1 + phi)/(1 - phi) (phi = 0.8: tau_int = 4.5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "graph/block_average.hpp"

namespace chainscope::graph {
namespace {

// Box-Muller from a fixed engine, so the series is the same on every platform.
std::vector<double> ar1(std::size_t n, double phi, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 0.5) * 0x1.0p-53; };
  std::vector<double> x(n);
  double prev = 0.0;
  // Start from the stationary distribution: x_0 ~ N(0, 1 / (1 - phi^2)).
  bool first = true;
  for (std::size_t t = 0; t < n; t += 2) {
    const double r = std::sqrt(-2.0 * std::log(uniform())), a = 2.0 * std::numbers::pi * uniform();
    const double e[2] = {r * std::cos(a), r * std::sin(a)};
    for (int k = 0; k < 2 && t + k < n; ++k) {
      prev = first ? e[k] / std::sqrt(1.0 - phi * phi) : phi * prev + e[k];
      first = false;
      x[t + k] = prev;
    }
  }
  return x;
}

double exact_stderr(std::size_t n, double phi) {
  const double var = 1.0 / (1.0 - phi * phi);
  double s = 1.0, p = 1.0;
  for (std::size_t k = 1; k < n; ++k) {
    p *= phi;
    s += 2.0 * (1.0 - static_cast<double>(k) / n) * p;
  }
  return std::sqrt(var * s / n);
}

TEST(BlockAverage, Ar1StandardErrorMatchesTheExactOne) {
  const double phi = 0.8;
  const std::size_t n = 100000;  // not a power of two: levels drop a trailing sample
  const double exact = exact_stderr(n, phi);
  // (1 / n) var (1 + phi)/(1 - phi) = 2.778 * 9 / n: exact = 0.01581 to 4 digits.
  EXPECT_NEAR(exact, std::sqrt(9.0 / (1.0 - phi * phi) / n), 1e-4);
  double sum_ratio = 0.0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto x = ar1(n, phi, static_cast<std::uint64_t>(seed));
    const BlockAverage b = block_average(x);
    EXPECT_TRUE(b.converged) << "seed " << seed;
    // One estimate from ~ n / block_size blocks is good to a few percent.
    EXPECT_NEAR(b.std_error / exact, 1.0, 0.15) << "seed " << seed << " block " << b.block_size;
    // The naive estimate misses the correlation by sqrt(2 tau_int) = 3.
    EXPECT_NEAR(b.std_error / b.naive_std_error, 3.0, 0.5) << "seed " << seed;
    EXPECT_NEAR(b.std, std::sqrt(1.0 / (1.0 - phi * phi)), 0.05);
    sum_ratio += b.std_error / exact;
  }
  EXPECT_NEAR(sum_ratio / seeds, 1.0, 0.06);
}

TEST(BlockAverage, IndependentSamplesKeepTheNaiveError) {
  const auto x = ar1(1 << 14, 0.0, 7);
  const BlockAverage b = block_average(x);
  // phi = 0: no correlation, the first level passes: sqrt(1 / 16384) = 0.0078.
  EXPECT_EQ(b.block_size, 1u);
  EXPECT_NEAR(b.std_error, 1.0 / 128.0, 0.1 / 128.0);
}

TEST(BlockAverage, ShortAndConstantSeries) {
  const BlockAverage none = block_average({});
  EXPECT_EQ(none.samples, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
  const std::vector<double> one{2.5};
  const BlockAverage single = block_average(one);
  EXPECT_EQ(single.mean, 2.5);
  EXPECT_TRUE(std::isnan(single.std_error));
  const std::vector<double> flat(100, 3.0);
  const BlockAverage c = block_average(flat);
  EXPECT_EQ(c.mean, 3.0);
  EXPECT_EQ(c.std_error, 0.0);
  EXPECT_EQ(c.std, 0.0);
  // {1, 3}: mean 2, std sqrt(2), one level of 2 blocks: sqrt(1 / 1) = 1.
  const std::vector<double> two{1.0, 3.0};
  const BlockAverage t = block_average(two);
  EXPECT_DOUBLE_EQ(t.mean, 2.0);
  EXPECT_DOUBLE_EQ(t.std, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(t.std_error, 1.0);
}

TEST(BlockAverage, ChiSquareQuantiles) {
  EXPECT_NEAR(chi_square_quantile_99(1), 6.634897, 1e-6);
  // 30 dof against the tabulated 50.892181.
  EXPECT_NEAR(chi_square_quantile_99(30), 50.892181, 0.05);
}

}  // namespace
}  // namespace chainscope::graph
