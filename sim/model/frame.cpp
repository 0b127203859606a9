#include "sim/model/frame.hpp"

#include <algorithm>

namespace chainscope::sim {

std::size_t Bodies::grain_count() const {
  return static_cast<std::size_t>(
      std::count(kind.begin(), kind.end(), static_cast<std::uint8_t>(BodyKind::kGrain)));
}

std::int64_t Bodies::intruder_index() const {
  for (std::size_t i = 0; i < kind.size(); ++i)
    if (kind[i] == static_cast<std::uint8_t>(BodyKind::kIntruder)) return static_cast<std::int64_t>(i);
  return -1;
}

}  // namespace chainscope::sim
