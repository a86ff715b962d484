#include "vochart/avoidance/decision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "decision_parts.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/geometry/velocity_obstacle.hpp"

namespace vochart {

namespace decision_detail {

TargetAssessment assess(const TargetView& target, const OwnView& own,
                        const Eigen::Vector2d& own_velocity_mps, double radius_m,
                        const ObstacleOptions& options) {
  const Obstacle obstacle{target.position_m - own.position_m, target.velocity_mps, radius_m};
  const CollidingCourses colliding = colliding_courses(obstacle, own.speed_mps, options);
  TargetAssessment a;
  a.colliding = colliding.courses;
  a.inside_radius = colliding.inside_radius;
  a.coincident = colliding.coincident;
  a.range_m = obstacle.relative_position_m.norm();
  a.bearing_deg = bearing_deg(obstacle.relative_position_m);
  a.cone_half_angle_deg = a.inside_radius || a.coincident
                              ? 0.0
                              : rad_to_deg(std::asin(std::min(1.0, radius_m / a.range_m)));
  a.conflict = a.colliding.contains(wrap_360(own.course_deg));
  a.cpa = closest_approach(obstacle.relative_position_m, own_velocity_mps - target.velocity_mps);
  return a;
}

namespace {

// The smallest future miss distance over the considered targets if the own ship sailed `course`.
double least_miss_m(const OwnView& own, std::span<const TargetView> targets,
                    const std::vector<TargetAssessment>& assessed, double course) {
  const Eigen::Vector2d own_velocity = velocity_vector(own.speed_mps, course);
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (!assessed[t].considered) continue;
    const Eigen::Vector2d p = targets[t].position_m - own.position_m;
    const ClosestApproach cpa = closest_approach(p, own_velocity - targets[t].velocity_mps);
    least = std::min(least, cpa.defined && cpa.tcpa_s > 0.0 ? cpa.dcpa_m : p.norm());
  }
  return least;
}

}  // namespace

std::optional<ConeEdge> edge_at(const std::vector<TargetAssessment>& assessed, double course,
                                double margin_deg) {
  constexpr double kOnEdgeDeg = 1e-9;
  for (std::size_t i = 0; i < assessed.size(); ++i) {
    if (!assessed[i].considered) continue;
    for (const CourseArc& arc : assessed[i].colliding.arcs()) {
      if (arc.width_deg >= 360.0) continue;
      if (std::abs(wrap_180(arc.to_deg() + margin_deg - course)) <= kOnEdgeDeg)
        return ConeEdge{i, arc.to_deg(), 1};
      if (std::abs(wrap_180(arc.from_deg - margin_deg - course)) <= kOnEdgeDeg)
        return ConeEdge{i, arc.from_deg, -1};
    }
  }
  return std::nullopt;
}

double max_min_miss_course(const OwnView& own, double reference_deg,
                           std::span<const TargetView> targets,
                           const std::vector<TargetAssessment>& assessed) {
  double best_course = wrap_360(reference_deg);
  double best_miss = -1.0;
  auto search = [&](double centre, double step, int half_count) {
    for (int i = 0; i <= 2 * half_count; ++i) {
      const int k = i % 2 == 0 ? i / 2 : -(i + 1) / 2;
      const double course = wrap_360(centre + step * k);
      const double miss = least_miss_m(own, targets, assessed, course);
      if (miss > best_miss) {
        best_miss = miss;
        best_course = course;
      }
    }
  };
  search(best_course, 5.0, 36);
  search(best_course, 0.25, 20);
  return best_course;
}

}  // namespace decision_detail

const char* binding_rule_name(BindingRule rule) {
  switch (rule) {
    case BindingRule::None:
      return "none";
    case BindingRule::Safety:
      return "safety";
    case BindingRule::Rule8:
      return "8";
    case BindingRule::Rule13:
      return "13";
    case BindingRule::Rule14:
      return "14";
    case BindingRule::Rule15:
      return "15";
    case BindingRule::Rule17:
      return "17";
  }
  return "none";
}

bool Decision::acts_for(std::size_t target) const {
  return std::find(acting_for.begin(), acting_for.end(), target) != acting_for.end();
}

Decision decide(const AvoidanceSettings& settings, const OwnView& own,
                std::span<const TargetView> targets) {
  Decision decision;
  decision.course_deg = wrap_360(own.course_deg);
  decision.reference_course_deg = wrap_360(own.reference_course_deg);
  decision.action_range_m = settings.action_range_m;
  ObstacleOptions options;
  if (settings.tcpa_horizon_s) options.time_horizon_s = *settings.tcpa_horizon_s;
  const Eigen::Vector2d own_velocity = velocity_vector(own.speed_mps, own.course_deg);

  ArcList forbidden_arcs;
  decision.targets.reserve(targets.size());
  for (const TargetView& target : targets) {
    TargetAssessment a =
        decision_detail::assess(target, own, own_velocity, target.radius_m, options);
    a.considered = !settings.action_range_m || a.range_m <= *settings.action_range_m;
    if (!a.considered) a.ignored = Ignored::BeyondActionRange;
    if (a.considered) {
      forbidden_arcs.append(a.colliding.arcs());
    }
    decision.targets.push_back(std::move(a));
  }

  // One normalisation for all targets: uniting pairwise would cost O(n²) for n targets.
  decision.forbidden = CourseSet::from_arcs(forbidden_arcs);
  const CourseSet blocked = decision.forbidden.expanded(settings.margin_deg);
  decision.admissible = blocked.complement();
  const std::optional<double> nearest = nearest_outside(blocked, decision.reference_course_deg);
  decision.admissible_empty = !nearest.has_value();
  decision.demanded_course_deg =
      nearest ? *nearest
              : decision_detail::max_min_miss_course(own, own.reference_course_deg, targets,
                                                     decision.targets);

  // The record of why: the reason, the edge used, and the targets turned away from.
  if (!nearest) {
    decision.reason = DecisionReason::NoAdmissible;
  } else if (blocked.contains(decision.reference_course_deg)) {
    decision.reason = DecisionReason::ConeEdge;
    decision.edge = decision_detail::edge_at(decision.targets, decision.demanded_course_deg,
                                             settings.margin_deg);
    decision.rule = BindingRule::Safety;
  }
  decision.acting = std::abs(wrap_180(decision.demanded_course_deg - decision.course_deg)) >
                    settings.action_tolerance_deg;
  if (decision.acting) {
    for (std::size_t i = 0; i < decision.targets.size(); ++i) {
      const TargetAssessment& a = decision.targets[i];
      if (a.considered && a.colliding.contains_within(decision.course_deg, settings.margin_deg))
        decision.acting_for.push_back(i);
    }
  }
  return decision;
}

}  // namespace vochart
