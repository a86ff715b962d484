#pragma once
// One velocity-obstacle decision (docs/model.md §4 steps 3–5): every target's colliding courses,
// their union, the admissible courses and the demanded course ψd nearest a reference course, with
// a record of why ψd is what it is, so that events, captions and charts read the decision instead
// of working the rule out again.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "vochart/geometry/course_set.hpp"
#include "vochart/geometry/cpa.hpp"

namespace vochart {

/// The course-selection policies (`avoidance.policy`); see avoidance/policy.hpp.
enum class PolicyKind {
  NearestCurrent,  ///< the paper's: the admissible course nearest the current one
  Colreg,          ///< COLREG-aware, after Kuwata et al. (2014), with route keeping
};

struct AvoidanceSettings {
  PolicyKind policy = PolicyKind::NearestCurrent;
  double margin_deg = 1.0;               ///< kept from every forbidden arc (> 0, docs/model.md §4)
  std::optional<double> action_range_m;  ///< targets farther away are ignored (off = paper)
  std::optional<double> tcpa_horizon_s;  ///< truncated VO: conflict only if TCPA ≤ horizon
  double action_tolerance_deg = 0.1;     ///< |ψd − ψ| above this counts as acting
  /// The course ψd is chosen nearest to. SetCourse (ours, default): the course the autopilot was
  /// last set to, so a ship that is free holds its course. Current (the paper read literally):
  /// the present heading ψ; then a free ship has ψd = ψ, the autopilot sees no error and any
  /// residual rudder turns it slowly for ever.
  enum class Reference { SetCourse, Current } reference = Reference::SetCourse;

  // --- The colreg policy only (docs/colreg.md, "The COLREG policy") ---
  /// Plans with R·(1 + this) so that passes are not on the edge of R.
  double clearance_buffer = 0.2;
  /// Rule 8(b): an avoiding manoeuvre alters course by at least this (above the review's
  /// readily-apparent 30°, so that the autopilot's approach to the set course still reaches it).
  double min_alteration_deg = 35.0;
  /// Rule 17(a)(ii)/(c): a stand-on ship that acts does so late, so it alters by at least this
  /// (to starboard for a ship on its port side): a small turn would run alongside the crosser.
  double stand_on_alteration_deg = 90.0;
  /// A held course that becomes blocked is replaced by one this far beyond the nearest edge, and
  /// the route is taken up again only when its course is this far clear of every cone.
  double hysteresis_deg = 5.0;
  /// Line-of-sight guidance back to the route: the lookahead distance along the leg.
  double route_lookahead_m = 500.0;
};

/// The own ship at a control instant, as a decision sees it.
struct OwnView {
  Eigen::Vector2d position_m;
  double course_deg = 0.0;  ///< ψ, the heading sailed now
  double speed_mps = 0.0;
  double reference_course_deg = 0.0;  ///< what ψd is chosen nearest to (the policy sets it)
};

/// A target at a control instant, as a decision sees it.
struct TargetView {
  Eigen::Vector2d position_m;
  Eigen::Vector2d velocity_mps;
  double radius_m = 0.0;
  double course_deg = 0.0;  ///< the heading it shows (COLREG aspect); its velocity's when moving
  bool is_static = false;   ///< a hazard, not a vessel
};

/// Why a decision leaves a target out of the forbidden set (charts draw it as ignored).
enum class Ignored : unsigned char {
  No,                 ///< considered: its colliding courses are forbidden
  BeyondActionRange,  ///< farther than Decision::action_range_m
  StandOn,            ///< colreg policy: a stand-on encounter before Rule 17(a)(ii) lets it act
};

/// What one target contributes to a decision.
struct TargetAssessment {
  /// Colliding courses (truncated when a horizon is set) for the radius the policy planned with:
  /// R, or R·(1 + clearance_buffer) for the colreg policy; inside_radius and the cone's half
  /// angle refer to the same radius.
  CourseSet colliding;
  bool considered = true;  ///< part of the forbidden set (ignored == Ignored::No)
  Ignored ignored = Ignored::No;
  bool conflict = false;       ///< the current course lies in `colliding`
  bool inside_radius = false;  ///< range ≤ R: a violation; the policy opens the range
  bool coincident = false;     ///< the target is at the own position
  double range_m = 0.0;
  double bearing_deg = 0.0;          ///< the cone's axis
  double cone_half_angle_deg = 0.0;  ///< asin(R/d) of the cone decided on; 0 inside R
  ClosestApproach cpa;               ///< for the current own velocity and the target's velocity
};

/// Why ψd is what it is.
enum class DecisionReason {
  Free,          ///< the reference course keeps the margin from every cone: ψd = reference
  ConeEdge,      ///< the reference lies in a widened cone: ψd is the nearest edge outside it
  NoAdmissible,  ///< no course keeps the margin: ψd maximises the least DCPA
  Hold,          ///< colreg policy: the course set for an avoiding manoeuvre is still admissible
  Route,         ///< colreg policy: free, steering along the route (line of sight)
};

/// Which rule bound ψd (the colreg policy; the paper's policy records Safety at a cone edge).
enum class BindingRule : unsigned char {
  None,    ///< nothing bound the course
  Safety,  ///< a target's (buffered) collision cone, no COLREG side: a hazard or no encounter
  Rule8,   ///< the minimum alteration of an avoiding manoeuvre (readily apparent)
  Rule13,  ///< an overtaken ship's cone
  Rule14,  ///< a head-on ship: its cone or the port passage it forbids
  Rule15,  ///< a ship crossing from starboard: its cone or the passage ahead of it it forbids
  Rule17,  ///< a stand-on encounter past Rule 17(a)(ii)'s point: its cone or 17(c)'s port turn
};

/// "none", "safety", "8", "13", "14", "15", "17".
const char* binding_rule_name(BindingRule rule);

/// The edge of one target's colliding courses that ψd was placed beside (ψd = edge ± margin).
struct ConeEdge {
  std::size_t target = 0;
  double course_deg = 0.0;  ///< the edge course, without the margin
  int side = 1;             ///< +1: ψd clockwise (to starboard) of the arc; −1: anticlockwise
};

struct Decision {
  double course_deg = 0.0;            ///< ψ, the heading sailed now
  double reference_course_deg = 0.0;  ///< ψd is the admissible course nearest this one
  double demanded_course_deg = 0.0;   ///< ψd
  CourseSet forbidden;                ///< ψc, the union over considered targets, no margin
  /// Targets farther than this are ignored (Ignored::BeyondActionRange); none: every range is seen.
  std::optional<double> action_range_m;
  CourseSet admissible;           ///< ψa, closure of the complement of ψc widened by the margin
  bool admissible_empty = false;  ///< no course kept the margin: ψd maximises the least DCPA
  std::vector<TargetAssessment> targets;

  DecisionReason reason = DecisionReason::Free;
  std::optional<ConeEdge> edge;          ///< with ConeEdge: the edge ψd sits beside
  BindingRule rule = BindingRule::None;  ///< the rule of that edge (or of the held course)
  /// While acting: the considered targets whose widened colliding courses hold the current course
  /// ψ, i.e. the targets the own ship turns away from (empty when not acting).
  std::vector<std::size_t> acting_for;
  bool acting = false;  ///< |wrap(ψd − ψ)| above the action tolerance

  /// Whether target i is one the own ship acts for at this instant.
  bool acts_for(std::size_t target) const;
};

/// One decision of the paper's rule: ψd is the admissible course nearest
/// `own.reference_course_deg`, keeping `settings.margin_deg` from every considered cone.
Decision decide(const AvoidanceSettings& settings, const OwnView& own,
                std::span<const TargetView> targets);

}  // namespace vochart
