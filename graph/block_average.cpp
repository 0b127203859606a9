#include "graph/block_average.hpp"

#include <boost/math/distributions/chi_squared.hpp>

#include <cmath>
#include <vector>

namespace chainscope::graph {

double chi_square_quantile_99(std::size_t dof) {
  if (dof == 0) return 0.0;
  return boost::math::quantile(boost::math::chi_squared(static_cast<double>(dof)), 0.99);
}

BlockAverage block_average(std::span<const double> series) {
  BlockAverage out;
  const std::size_t n = series.size();
  out.samples = n;
  if (n == 0) return out;
  double sum = 0.0;
  for (double v : series) sum += v;
  out.mean = sum / static_cast<double>(n);
  if (n < 2) return out;
  double ss = 0.0;
  for (double v : series) ss += (v - out.mean) * (v - out.mean);
  out.std = std::sqrt(ss / static_cast<double>(n - 1));
  out.naive_std_error = out.std / std::sqrt(static_cast<double>(n));

  struct Level {
    std::size_t m;
    double var;    // biased variance of the block means
    double gamma;  // lag-1 autocovariance of the block means
  };
  std::vector<Level> levels;
  std::vector<double> y(series.begin(), series.end());
  while (y.size() >= 2) {
    const std::size_t m = y.size();
    double mu = 0.0;
    for (double v : y) mu += v;
    mu /= static_cast<double>(m);
    double var = 0.0, gamma = 0.0;
    for (std::size_t i = 0; i < m; ++i) var += (y[i] - mu) * (y[i] - mu);
    for (std::size_t i = 0; i + 1 < m; ++i) gamma += (y[i] - mu) * (y[i + 1] - mu);
    levels.push_back({m, var / static_cast<double>(m), gamma / static_cast<double>(m)});
    for (std::size_t i = 0; i + 1 < m; i += 2) y[i / 2] = 0.5 * (y[i] + y[i + 1]);
    y.resize(m / 2);
  }

  // M_j from the deepest level up; pick the shallowest level whose M_j passes the test.
  const std::size_t levels_n = levels.size();
  std::vector<double> M(levels_n + 1, 0.0);
  for (std::size_t k = levels_n; k-- > 0;) {
    const auto& L = levels[k];
    const double r = L.var > 0.0 ? L.gamma / L.var : 0.0;
    M[k] = M[k + 1] + static_cast<double>(L.m) * r * r;
  }
  std::size_t chosen = levels_n - 1;
  for (std::size_t j = 0; j < levels_n; ++j) {
    if (M[j] < chi_square_quantile_99(levels_n - j)) {
      chosen = j;
      break;
    }
  }
  const auto& L = levels[chosen];
  out.std_error = std::sqrt(L.var / static_cast<double>(L.m - 1));
  out.block_size = std::size_t{1} << chosen;
  out.converged = chosen + 1 < levels_n;
  return out;
}

}  // namespace chainscope::graph
