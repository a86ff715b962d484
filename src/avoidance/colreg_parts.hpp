#pragma once
// The forbidden arcs of the colreg policy (docs/colreg.md, "The COLREG policy") and what it asks
// of them: who forbids a course, whether a turn crosses an arc, which arc's edge a course is on.
// Private to avoidance/.

#include <optional>
#include <vector>

#include "vochart/avoidance/decision.hpp"
#include "vochart/geometry/course_set.hpp"

namespace vochart::colreg_detail {

// One forbidden arc and who forbids it: a target (or the manoeuvre itself) under a rule.
struct Constraint {
  CourseArc arc;
  std::size_t target = 0;
  BindingRule rule = BindingRule::Safety;
};

/// Whether the closed arc holds `course` within `widen_deg` of it.
bool arc_holds(const CourseArc& arc, double course, double widen_deg);

/// The first constraint whose arc holds `course` within `widen_deg`, if any.
const Constraint* holding(const std::vector<Constraint>& constraints, double course,
                          double widen_deg);

/// The union of the constraints' arcs.
CourseSet union_of(const std::vector<Constraint>& constraints);

/// Whether going the shorter way from course a to course b crosses an arc of `blocked`.
bool separated(const CourseSet& blocked, double a, double b);

/// The constraint whose arc, widened by `margin_deg`, ends at `course` (the edge ψd was placed
/// beside), with that edge in `edge`.
std::optional<Constraint> edge_owner(const std::vector<Constraint>& constraints, double course,
                                     double margin_deg, ConeEdge& edge);

}  // namespace vochart::colreg_detail
