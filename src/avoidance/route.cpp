#include "vochart/avoidance/route.hpp"

#include <cmath>
#include <limits>

#include "vochart/core/angles.hpp"

namespace vochart {

Route::Route(const Eigen::Vector2d& start_m, double initial_course_deg,
             const std::vector<Eigen::Vector2d>& waypoints_m) {
  points_.push_back(start_m);
  for (const Eigen::Vector2d& w : waypoints_m) {
    // A waypoint on top of the previous point has no direction: it adds no leg.
    if ((w - points_.back()).norm() > 0.0) points_.push_back(w);
  }
  if (points_.size() == 1) {
    course_deg_.push_back(wrap_360(initial_course_deg));
    length_m_.push_back(std::numeric_limits<double>::infinity());
    return;
  }
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d leg = points_[i + 1] - points_[i];
    course_deg_.push_back(bearing_deg(leg));
    length_m_.push_back(leg.norm());
  }
  length_m_.back() = std::numeric_limits<double>::infinity();
}

Eigen::Vector2d Route::along_and_across_m(std::size_t leg, const Eigen::Vector2d& p) const {
  const double c = deg_to_rad(course_deg_[leg]);
  const Eigen::Vector2d off = p - points_[leg];
  return {off.dot(Eigen::Vector2d(std::cos(c), std::sin(c))),
          off.dot(Eigen::Vector2d(-std::sin(c), std::cos(c)))};
}

double RouteFollower::update(const Eigen::Vector2d& position_m) {
  for (;;) {
    const Eigen::Vector2d at = route_.along_and_across_m(leg_, position_m);
    cross_track_m_ = at.y();
    if (leg_ + 1 >= route_.legs() || at.x() < route_.leg_length_m(leg_)) return cross_track_m_;
    ++leg_;
  }
}

double RouteFollower::los_course_deg(double lookahead_m) const {
  return wrap_360(route_.leg_course_deg(leg_) -
                  rad_to_deg(std::atan2(cross_track_m_, lookahead_m)));
}

}  // namespace vochart
