#include "vochart/geometry/velocity_obstacle.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"

namespace vochart {

namespace {

// A crossing of the own-speed circle: its course and the own velocity there.
struct Cut {
  double course_deg;
  Eigen::Vector2d velocity;
};

// At most two crossings per edge ray and two with the horizon circle; no heap in the hot path.
struct Cuts {
  std::array<Cut, 6> cut{};
  std::size_t size = 0;
  void push_back(const Eigen::Vector2d& v) { cut[size++] = {bearing_deg(v), v}; }
  // Sorts by course and drops repeats; insertion sort, as there are at most six.
  void sort_unique() {
    for (std::size_t i = 1; i < size; ++i) {
      for (std::size_t j = i; j > 0 && cut[j - 1].course_deg > cut[j].course_deg; --j) {
        std::swap(cut[j - 1], cut[j]);
      }
    }
    std::size_t n = 0;
    for (std::size_t i = 0; i < size; ++i) {
      if (n == 0 || cut[i].course_deg != cut[n - 1].course_deg) cut[n++] = cut[i];
    }
    size = n;
  }
};

// Rotates v by an angle given by its cosine and sine, clockwise on the chart (course increases).
Eigen::Vector2d rotated(const Eigen::Vector2d& v, double c, double s) {
  return {v.x() * c - v.y() * s, v.y() * c + v.x() * s};
}

// The own velocity halfway along the circle from a clockwise to b, `width_deg` apart, found from
// the chord's bisector rather than from cos/sin of the middle course.
Eigen::Vector2d middle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width_deg,
                       double speed) {
  const Eigen::Vector2d sum = a + b;
  const double norm = sum.norm();
  if (width_deg >= 360.0 || norm <= 1e-9 * speed) {
    // Opposite points (or one cut only): the middle is a quarter or half turn on from a.
    return width_deg >= 360.0 ? Eigen::Vector2d(-a) : rotated(a, 0.0, 1.0);
  }
  const Eigen::Vector2d mid = sum * (speed / norm);
  return width_deg < 180.0 ? mid : Eigen::Vector2d(-mid);
}

// Crossings of the own-speed circle |v| = speed with the ray apex + λ·dir, λ ≥ 0 (|dir| = 1):
// λ² + 2λ(apex·dir) + |apex|² − speed² = 0.
void ray_crossings(const Eigen::Vector2d& apex, const Eigen::Vector2d& dir, double speed,
                   Cuts& out) {
  const double b = apex.dot(dir);
  const double c = apex.squaredNorm() - speed * speed;
  const double disc = b * b - c;
  if (disc < 0.0) return;
  const double root = std::sqrt(disc);
  for (double lambda : {-b - root, -b + root}) {
    if (lambda >= 0.0) out.push_back(apex + lambda * dir);
  }
}

// Crossings of the own-speed circle with the circle |v − centre| = radius.
void circle_crossings(const Eigen::Vector2d& centre, double radius, double speed, Cuts& out) {
  const double dist = centre.norm();
  if (dist == 0.0 || dist > speed + radius || dist < std::abs(speed - radius)) return;
  const double along =
      std::clamp((speed * speed - radius * radius + dist * dist) / (2.0 * dist * speed), -1.0, 1.0);
  const double across = std::sqrt(1.0 - along * along);
  const Eigen::Vector2d axis = centre * (speed / dist);
  out.push_back(rotated(axis, along, -across));
  out.push_back(rotated(axis, along, across));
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
  if (own_speed_mps == 0.0) {
    // Every course gives the same relative velocity −vt.
    if (leads_to_collision(obstacle, -vt, options)) result.courses = CourseSet::full();
    return result;
  }

  // The cone's edges: the unit bearing turned by ∓α, with sin α = R/d (a right angle inside R).
  const Eigen::Vector2d unit = p / d;
  const double sin_alpha = result.inside_radius ? 1.0 : obstacle.radius_m / d;
  const double cos_alpha = result.inside_radius ? 0.0 : std::sqrt(1.0 - sin_alpha * sin_alpha);
  Cuts cuts;
  ray_crossings(vt, rotated(unit, cos_alpha, -sin_alpha), own_speed_mps, cuts);
  ray_crossings(vt, rotated(unit, cos_alpha, sin_alpha), own_speed_mps, cuts);
  if (std::isfinite(options.time_horizon_s) && !result.inside_radius) {
    // TCPA ≤ H ⇔ |vr − p/(2H)| ≥ d/(2H): outside a circle through the origin of vr-space.
    const Eigen::Vector2d centre = vt + p / (2.0 * options.time_horizon_s);
    circle_crossings(centre, d / (2.0 * options.time_horizon_s), own_speed_mps, cuts);
  }
  cuts.sort_unique();
  const std::size_t n = cuts.size;

  auto collides_at = [&](const Eigen::Vector2d& own_velocity) {
    return leads_to_collision(obstacle, own_velocity - vt, options);
  };
  if (n == 0) {
    if (collides_at({own_speed_mps, 0.0})) result.courses = CourseSet::full();
    return result;
  }
  ArcList arcs;
  for (std::size_t i = 0; i < n; ++i) {
    const Cut& from = cuts.cut[i];
    const Cut& to = cuts.cut[(i + 1) % n];
    const double width = n == 1 ? 360.0 : wrap_360(to.course_deg - from.course_deg);
    if (collides_at(middle(from.velocity, to.velocity, width, own_speed_mps))) {
      arcs.push_back({from.course_deg, width});
    }
  }
  if (n == 1 && !arcs.empty()) {
    arcs = {{0.0, 360.0}};  // a tangent touch: everything but one course, closed up
  }
  result.courses = CourseSet::from_arcs(arcs);
  return result;
}

}  // namespace vochart
