#include "return_parts.hpp"

#include <algorithm>
#include <cmath>

#include "vochart/core/angles.hpp"
#include "vochart/geometry/velocity_obstacle.hpp"

namespace vochart::return_detail {

using namespace colreg_detail;

CourseSet no_return_courses(const TargetView& target, const OwnView& own,
                            const ColregSettings& settings, bool opening, double range_m,
                            double horizon_s) {
  const Eigen::Vector2d relative = target.position_m - own.position_m;
  const double distance_m = relative.norm();
  ObstacleOptions options;
  double radius_m = kBeyondRisk * std::max(settings.risk_dcpa_m, target.radius_m);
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

std::optional<ReturnCourse> return_course(const std::vector<Constraint>& cones,
                                          const std::vector<Constraint>& limits, double heading_deg,
                                          double route_course_deg, double held_deg,
                                          double margin_deg, double hysteresis_deg) {
  ReturnCourse r;
  // The goal: the route's course, or the course nearest it that the cones leave free.
  r.forbidden = union_of(cones);
  const CourseSet cones_blocked = r.forbidden.expanded(margin_deg);
  const std::optional<double> goal = nearest_outside(cones_blocked, route_course_deg);
  if (!goal) return std::nullopt;
  r.admissible = cones_blocked.complement();
  r.course_deg = *goal;
  if (*goal != route_course_deg) {
    ConeEdge edge;
    if (edge_owner(cones, *goal, margin_deg, edge)) {
      r.edge = edge;
      const double pushed = wrap_360(*goal + edge.side * hysteresis_deg);
      if (!cones_blocked.contains(pushed)) r.course_deg = pushed;
    }
    // Hysteresis of side: with the route's course behind a cone, its nearest edge may jump from
    // one side of the cone to the other; keep the course held while it is free and the jump
    // would cross a cone.
    if (!cones_blocked.contains(held_deg) && separated(cones_blocked, held_deg, r.course_deg))
      r.course_deg = held_deg;
  }
  if (limits.empty()) return r;
  // The turn there may sweep a cone (for an instant, at range) but not a limit of the return:
  // the tracker judges the risk of collision at every instant of the turn. So it stops in the
  // free arc the heading is in, the hysteresis short of its end. When the limits leave nothing
  // free, the cones alone decide (safety before the wish not to start a new encounter).
  const CourseSet limit_blocked = union_of(limits).expanded(margin_deg);
  std::vector<Constraint> all = cones;
  all.insert(all.end(), limits.begin(), limits.end());
  const CourseSet all_forbidden = union_of(all);
  const CourseSet all_blocked = all_forbidden.expanded(margin_deg);
  if (all_blocked.is_full()) return r;
  r.forbidden = all_forbidden;
  r.admissible = all_blocked.complement();
  const std::optional<FreeTurn> turn =
      free_turn(limit_blocked, heading_deg, r.course_deg, hysteresis_deg);
  if (turn && turn->reached) return r;
  if (!turn) {
    // A limit has swept over the heading: the nearest course outside it and every cone.
    r.course_deg = nearest_outside(all_blocked, heading_deg).value_or(r.course_deg);
  } else {
    r.course_deg = turn->course_deg;
    ConeEdge edge;
    if (edge_owner(limits, turn->edge_deg, margin_deg, edge)) r.edge = edge;
    // Short of a cone too, if the limit's edge lies inside one.
    if (all_blocked.contains(r.course_deg)) {
      const std::optional<FreeTurn> short_of =
          free_turn(all_blocked, heading_deg, r.course_deg, hysteresis_deg);
      // A heading inside a cone: out of it by the nearest way (safety before the limits).
      r.course_deg = short_of ? short_of->course_deg
                              : nearest_outside(all_blocked, heading_deg).value_or(heading_deg);
    }
  }
  // A clamped course follows the limit's edge as the geometry turns it: in steps of the
  // hysteresis, not at every instant.
  if (!all_blocked.contains(held_deg) &&
      std::abs(wrap_180(r.course_deg - held_deg)) < hysteresis_deg) {
    const std::optional<FreeTurn> to_held = free_turn(limit_blocked, heading_deg, held_deg, 0.0);
    if (to_held && to_held->reached) r.course_deg = held_deg;
  }
  return r;
}

}  // namespace vochart::return_detail
