#include "colreg_parts.hpp"

#include <cmath>

#include "vochart/core/angles.hpp"

namespace vochart::colreg_detail {

// Whether the closed arc holds `course` within `widen_deg` of it.
bool arc_holds(const CourseArc& arc, double course, double widen_deg) {
  if (arc.width_deg >= 360.0) return true;
  const double into = wrap_360(course - arc.from_deg);
  return into <= arc.width_deg + widen_deg || into >= 360.0 - widen_deg;
}

// The first constraint whose arc holds `course` within `widen_deg`, if any.
const Constraint* holding(const std::vector<Constraint>& constraints, double course,
                          double widen_deg) {
  for (const Constraint& c : constraints) {
    if (arc_holds(c.arc, course, widen_deg)) return &c;
  }
  return nullptr;
}

// The union of the constraints' arcs.
CourseSet union_of(const std::vector<Constraint>& constraints) {
  std::vector<CourseArc> arcs;
  arcs.reserve(constraints.size());
  for (const Constraint& c : constraints) arcs.push_back(c.arc);
  return CourseSet::from_arcs(std::move(arcs));
}

// Whether going the shorter way from course a to course b crosses an arc of `blocked`.
bool separated(const CourseSet& blocked, double a, double b) {
  const double span = wrap_180(b - a);
  for (const CourseArc& arc : blocked.arcs()) {
    const double mid = wrap_180(arc.from_deg + arc.width_deg / 2.0 - a);
    if (span > 0.0 ? (mid > 0.0 && mid < span) : (mid < 0.0 && mid > span)) return true;
  }
  return false;
}

// The constraint whose widened edge is `course` (the edge ψd was placed beside).
std::optional<Constraint> edge_owner(const std::vector<Constraint>& constraints, double course,
                                     double margin_deg, ConeEdge& edge) {
  constexpr double kOnEdgeDeg = 1e-9;
  for (const Constraint& c : constraints) {
    if (c.arc.width_deg >= 360.0) continue;
    if (std::abs(wrap_180(c.arc.to_deg() + margin_deg - course)) <= kOnEdgeDeg) {
      edge = ConeEdge{c.target, c.arc.to_deg(), 1};
      return c;
    }
    if (std::abs(wrap_180(c.arc.from_deg - margin_deg - course)) <= kOnEdgeDeg) {
      edge = ConeEdge{c.target, c.arc.from_deg, -1};
      return c;
    }
  }
  return std::nullopt;
}

}  // namespace vochart::colreg_detail
