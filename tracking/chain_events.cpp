#include "tracking/chain_events.hpp"

namespace chainscope::tracking {

std::string_view to_string(ChainOrientation o) {
  return o == ChainOrientation::kParallel ? "parallel" : "transverse";
}

Eigen::Vector2d motion_direction(const sim::RunGeometry& geometry) {
  const Eigen::Vector2d travel = geometry.intruder_end - geometry.intruder_start;
  return travel.norm() > 0.0 ? Eigen::Vector2d(travel.normalized()) : Eigen::Vector2d(1.0, 0.0);
}

}  // namespace chainscope::tracking
