#include "vochart/geometry/velocity_obstacle.hpp"

#include <algorithm>
#include <cmath>

#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"

namespace vochart {

namespace {

// Courses at which the own-speed circle |v| = speed meets the ray apex + λ·dir, λ ≥ 0
// (|dir| = 1): λ² + 2λ(apex·dir) + |apex|² − speed² = 0.
void ray_crossings(const Eigen::Vector2d& apex, const Eigen::Vector2d& dir, double speed,
                   std::vector<double>& out) {
  const double b = apex.dot(dir);
  const double c = apex.squaredNorm() - speed * speed;
  const double disc = b * b - c;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  for (double lambda : {-b - root, -b + root}) {
    if (lambda >= 0.0) out.push_back(bearing_deg(apex + lambda * dir));
  }
}

// Courses at which the own-speed circle meets the circle |v − centre| = radius.
void circle_crossings(const Eigen::Vector2d& centre, double radius, double speed,
                      std::vector<double>& out) {
  const double dist = centre.norm();
  if (dist == 0.0 || dist > speed + radius || dist < std::abs(speed - radius)) return;
  const double along = (speed * speed - radius * radius + dist * dist) / (2.0 * dist);
  const double half_angle = rad_to_deg(std::acos(std::clamp(along / speed, -1.0, 1.0)));
  const double axis = bearing_deg(centre);
  out.push_back(wrap_360(axis - half_angle));
  out.push_back(wrap_360(axis + half_angle));
}

}  // namespace

bool leads_to_collision(const Obstacle& obstacle, const Eigen::Vector2d& relative_velocity_mps,
                        const ObstacleOptions& options) {
  const Eigen::Vector2d& p = obstacle.relative_position_m;
  const Eigen::Vector2d& vr = relative_velocity_mps;
  const double d = p.norm();
  const double closing = p.dot(vr);
  if (d == 0.0 || closing <= 0.0) return false;  // coincident, at rest relative, or opening
  if (d <= obstacle.radius_m) return true;
  // Inside the cone ⇔ the angle between vr and p is at most α = asin(R/d) ⇔ cos ≥ cos α.
  const double cos_alpha = std::sqrt(1.0 - (obstacle.radius_m / d) * (obstacle.radius_m / d));
  if (closing < cos_alpha * d * vr.norm()) return false;
  const double tcpa = closing / vr.squaredNorm();
  return tcpa <= options.time_horizon_s;
}

CollidingCourses colliding_courses(const Obstacle& obstacle, double own_speed_mps,
                                   const ObstacleOptions& options) {
  VOCHART_CHECK(obstacle.radius_m > 0.0, "radius_m " + std::to_string(obstacle.radius_m));
  VOCHART_CHECK(own_speed_mps >= 0.0, "own_speed_mps " + std::to_string(own_speed_mps));
  CollidingCourses result;
  const Eigen::Vector2d& p = obstacle.relative_position_m;
  const Eigen::Vector2d& vt = obstacle.velocity_mps;
  const double d = p.norm();
  if (d == 0.0) {
    result.coincident = true;
    return result;
  }
  result.inside_radius = d <= obstacle.radius_m;
  auto collides = [&](double course_deg) {
    return leads_to_collision(obstacle, velocity_vector(own_speed_mps, course_deg) - vt, options);
  };
  if (own_speed_mps == 0.0) {
    // Every course gives the same relative velocity −vt.
    if (collides(0.0)) result.courses = CourseSet::full();
    return result;
  }

  const double axis = bearing_deg(p);
  const double half_angle = result.inside_radius ? 90.0 : rad_to_deg(std::asin(obstacle.radius_m / d));
  std::vector<double> cuts;
  for (double edge : {axis - half_angle, axis + half_angle}) {
    ray_crossings(vt, course_vector(edge), own_speed_mps, cuts);
  }
  if (std::isfinite(options.time_horizon_s) && !result.inside_radius) {
    // TCPA ≤ H ⇔ |vr − p/(2H)| ≥ d/(2H): outside a circle through the origin of vr-space.
    const Eigen::Vector2d centre = vt + p / (2.0 * options.time_horizon_s);
    circle_crossings(centre, d / (2.0 * options.time_horizon_s), own_speed_mps, cuts);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  if (cuts.empty()) {
    if (collides(0.0)) result.courses = CourseSet::full();
    return result;
  }
  std::vector<CourseArc> arcs;
  for (std::size_t i = 0; i < cuts.size(); ++i) {
    const double from = cuts[i];
    const double width = cuts.size() == 1 ? 360.0 : wrap_360(cuts[(i + 1) % cuts.size()] - from);
    if (collides(from + width / 2.0)) arcs.push_back({from, width});
  }
  if (cuts.size() == 1 && !arcs.empty()) {
    arcs = {{0.0, 360.0}};  // a tangent touch: everything but one course, closed up
  }
  result.courses = CourseSet::from_arcs(arcs);
  return result;
}

}  // namespace vochart
