// Time average of a correlated series with its standard error by blocking
// (H. Flyvbjerg and H. G. Petersen, J. Chem. Phys. 91, 461 (1989)): the series is
// halved repeatedly into means of neighbouring pairs (a trailing odd sample is dropped);
// the standard error at a level with m blocks of variance s^2 (biased) is sqrt(s^2/(m-1)).
// The level is chosen automatically as in M. Jonsson, Phys. Rev. E 98, 043304 (2018):
// the first level j at which the blocks are no longer correlated, i.e. at which
// M_j = sum_{k>=j} m_k (gamma_k / s_k^2)^2 (gamma_k: lag-1 autocovariance of level k)
// falls below the 99 % quantile of chi-square with (levels - j) degrees of freedom.
// See docs/analyses.md.
#pragma once
#include <cstddef>
#include <limits>
#include <span>

namespace chainscope::graph {

struct BlockAverage {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t samples = 0;
  double mean = kNaN;          // NaN without samples
  double std_error = kNaN;     // standard error of the mean, correlation included; NaN below 2 samples
  double naive_std_error = kNaN;  // std / sqrt(samples), as if the samples were independent
  double std = kNaN;           // sample standard deviation (n - 1); NaN below 2 samples
  std::size_t block_size = 1;  // samples per block at the chosen level
  bool converged = false;      // false: the series is too short for its correlation time
};

BlockAverage block_average(std::span<const double> series);

// 99 % quantile of the chi-square distribution with `dof` >= 1 degrees of freedom
// (Boost.Math); 0 for dof = 0.
double chi_square_quantile_99(std::size_t dof);

}  // namespace chainscope::graph
