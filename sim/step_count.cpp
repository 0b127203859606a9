#include "sim/step_count.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "sim/model/errors.hpp"

namespace chainscope::sim {

namespace {
constexpr double kMaxStepsReal = static_cast<double>(kMaxSteps);
}

std::int64_t run_steps(double seconds, double dt, std::string_view key) {
  const double steps = seconds / dt;
  if (!(steps <= kMaxStepsReal))
    throw InputError(fmt::format("`{}` = {:.4g} s is {:.3g} steps of dt = {:.4g} s; a run counts at most 2^53 = "
                                 "{:.3g} steps, so at this dt `{}` must be at most {:.4g} s",
                                 key, seconds, steps, dt, kMaxStepsReal, key, kMaxStepsReal * dt));
  return std::max<std::int64_t>(1, std::llround(steps));
}

std::int64_t interval_steps(double seconds, double dt) {
  return std::max<std::int64_t>(1, std::llround(std::min(seconds / dt, kMaxStepsReal)));
}

}  // namespace chainscope::sim
