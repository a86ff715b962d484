#include "return_parts.hpp"

#include <algorithm>
#include <cmath>

#include "vochart/core/angles.hpp"
#include "vochart/geometry/velocity_obstacle.hpp"

namespace vochart::return_detail {

CourseSet no_return_courses(const TargetView& target, const OwnView& own,
                            const ColregSettings& settings, bool opening, double range_m,
                            double horizon_s) {
  const Eigen::Vector2d relative = target.position_m - own.position_m;
  const double distance_m = relative.norm();
  ObstacleOptions options;
  double radius_m = std::max(settings.risk_dcpa_m, target.radius_m);
  // A circle the own ship is inside forbids exactly the closing courses (docs/model.md §4).
  if (opening) radius_m = std::max(radius_m, 2.0 * distance_m);
  if (distance_m > range_m) options.time_horizon_s = horizon_s;
  return colliding_courses({relative, target.velocity_mps, radius_m}, own.speed_mps, options)
      .courses;
}

std::optional<FreeTurn> free_turn(const CourseSet& blocked, double heading_deg, double goal_deg,
                                  double back_off_deg) {
  if (blocked.contains(heading_deg)) return std::nullopt;
  const double turn = wrap_180(goal_deg - heading_deg);
  const double side = turn >= 0.0 ? 1.0 : -1.0;
  // How far the turn goes before it enters each arc (the heading is in none of them).
  double first_deg = std::abs(turn);
  bool stopped = false;
  for (const CourseArc& arc : blocked.arcs()) {
    const double entry_deg =
        side > 0.0 ? wrap_360(arc.from_deg - heading_deg) : wrap_360(heading_deg - arc.to_deg());
    if (entry_deg <= first_deg) {
      first_deg = entry_deg;
      stopped = true;
    }
  }
  if (!stopped) return FreeTurn{wrap_360(goal_deg), true, 0.0};
  const double course = heading_deg + side * std::max(0.0, first_deg - back_off_deg);
  return FreeTurn{wrap_360(course), false, wrap_360(heading_deg + side * first_deg)};
}

}  // namespace vochart::return_detail
