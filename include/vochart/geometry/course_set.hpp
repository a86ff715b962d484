#pragma once
// Sets of courses on the circle [0, 360) as unions of closed arcs (docs/model.md §4 steps 3–5).

#include <optional>
#include <span>

#include "vochart/geometry/arc_list.hpp"

namespace vochart {

/// A union of closed arcs, kept normalised: disjoint, not touching, sorted by start; an arc that
/// crosses 360 is one arc; the whole circle is the single arc {0, 360}.
class CourseSet {
 public:
  CourseSet() = default;
  static CourseSet full();
  /// The closed arc from `from_deg` clockwise to `to_deg` (any real numbers; wrapped).
  /// from == to gives one course; pass width 360 via full() for the circle.
  static CourseSet arc(double from_deg, double to_deg);
  static CourseSet from_arcs(std::span<const CourseArc> arcs);

  std::span<const CourseArc> arcs() const { return arcs_; }
  bool empty() const { return arcs_.empty(); }
  bool is_full() const;
  bool contains(double course_deg) const;
  /// Whether the course lies within `margin_deg` of the set (as expanded(margin).contains, without
  /// building the widened set).
  bool contains_within(double course_deg, double margin_deg) const;
  /// Total angular measure in degrees, in [0, 360].
  double measure_deg() const;

  CourseSet united(const CourseSet& other) const;
  /// The closure of the complement: the complement of a union of closed arcs is open, and its
  /// closure shares the boundary courses with this set (docs/model.md §4: why a margin is needed).
  CourseSet complement() const;
  /// Every arc widened by `margin_deg` on both sides (margin ≥ 0).
  CourseSet expanded(double margin_deg) const;

  bool operator==(const CourseSet&) const = default;

 private:
  explicit CourseSet(ArcList arcs) : arcs_(std::move(arcs)) {}
  static CourseSet normalised(ArcList arcs);
  ArcList arcs_;
};

/// The course nearest `reference_deg` that keeps at least `margin_deg` from every forbidden arc:
/// the reference itself when it is that far out already, else the nearer end of the widened
/// forbidden arc holding it; an exact tie goes to starboard (the larger course). Empty when the
/// widened forbidden set is the whole circle.
std::optional<double> nearest_admissible(const CourseSet& forbidden, double reference_deg,
                                         double margin_deg);

/// The same for a set already widened by the margin: the reference when outside `blocked`, else
/// the nearer end of the arc holding it (starboard on a tie); empty when `blocked` is full.
std::optional<double> nearest_outside(const CourseSet& blocked, double reference_deg);

}  // namespace vochart
