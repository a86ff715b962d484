#include "vochart/geometry/cpa.hpp"

namespace vochart {

ClosestApproach closest_approach(const Eigen::Vector2d& relative_position_m,
                                 const Eigen::Vector2d& relative_velocity_mps) {
  const double speed_sq = relative_velocity_mps.squaredNorm();
  if (speed_sq == 0.0) return {false, 0.0, relative_position_m.norm()};
  const double tcpa = relative_position_m.dot(relative_velocity_mps) / speed_sq;
  return {true, tcpa, (relative_position_m - tcpa * relative_velocity_mps).norm()};
}

}  // namespace vochart
