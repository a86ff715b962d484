#pragma once
// The pieces of the colreg policy's return to its route (docs/colreg.md, "Route keeping"): the
// courses a return may not take for a ship already met, and how far a turn may go before it
// sweeps a forbidden course. Private to avoidance/.

#include <optional>
#include <vector>

#include "colreg_parts.hpp"
#include "vochart/avoidance/colreg_settings.hpp"
#include "vochart/avoidance/decision.hpp"
#include "vochart/geometry/course_set.hpp"

namespace vochart::return_detail {

/// The return keeps this factor beyond the tracker's DCPA limit, so that a course steered along
/// a limit's edge does not graze the threshold as the geometry turns (an encounter of seconds).
constexpr double kBeyondRisk = 1.05;

/// The courses a return must not take for a ship it has met. `opening`: the ship is still held
/// but its CPA is behind; every course that closes it (TCPA > 0) is forbidden, so that its CPA
/// stays where it was until the tracker calls it passed. Otherwise (passed): the courses with
/// DCPA below kBeyondRisk · max(risk_dcpa_m, R) and the CPA ahead, and TCPA within `horizon_s`
/// unless the ship is within `range_m` or within that radius (then every closing course): the
/// velocity obstacle of that radius, truncated beyond the range. With the risk thresholds
/// (risk_tcpa_s, risk_range_m) these are the courses on which the tracker would see a new risk of
/// collision, with 5 % to spare.
CourseSet no_return_courses(const TargetView& target, const OwnView& own,
                            const ColregSettings& settings, bool opening, double range_m,
                            double horizon_s);

/// Where a turn from `heading_deg` towards `goal_deg`, the shorter way as the autopilot turns,
/// stops: the goal when no course between them is in `blocked`, else the last course before
/// the first blocked one, `back_off_deg` short of it (never behind the heading).
struct FreeTurn {
  double course_deg = 0.0;
  bool reached = false;   ///< the goal itself
  double edge_deg = 0.0;  ///< when not reached: the first blocked course (the arc's end)
};

/// Nothing when the heading itself is blocked: no turn from it stays free.
std::optional<FreeTurn> free_turn(const CourseSet& blocked, double heading_deg, double goal_deg,
                                  double back_off_deg);

/// What the return steers, and what it was chosen among.
struct ReturnCourse {
  double course_deg = 0.0;
  CourseSet forbidden;  ///< the cones, and the limits when they leave a course free
  CourseSet admissible;
  std::optional<ConeEdge> edge;  ///< the edge the course was placed beside, if any
};

/// ψd on the route or returning to it (docs/colreg.md, "Route keeping"): the route's course, or
/// the course nearest it that the `cones` leave free (the hysteresis beyond a cone's edge,
/// keeping the side of the cone the `held_deg` course is on), turned to from the heading only
/// as far as the return's `limits` leave free; a course clamped at a limit's edge is moved in
/// steps of the hysteresis. Nothing when the cones leave no course free.
std::optional<ReturnCourse> return_course(const std::vector<colreg_detail::Constraint>& cones,
                                          const std::vector<colreg_detail::Constraint>& limits,
                                          double heading_deg, double route_course_deg,
                                          double held_deg, double margin_deg,
                                          double hysteresis_deg);

}  // namespace vochart::return_detail
