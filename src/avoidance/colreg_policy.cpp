// The COLREG-aware policy (docs/colreg.md, "The COLREG policy"): velocity obstacles with the
// passages the rules forbid added to the forbidden courses, after Kuwata et al. (2014), a
// minimum alteration, a clearance buffer, a held course with hysteresis, and line-of-sight
// guidance back to the route once every encounter is over.

#include "colreg_policy.hpp"

#include <algorithm>
#include <cmath>

#include "colreg_parts.hpp"
#include "decision_parts.hpp"
#include "return_parts.hpp"
#include "vochart/avoidance/encounter.hpp"
#include "vochart/avoidance/route.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/geometry/velocity_obstacle.hpp"

namespace vochart {

namespace {

using namespace colreg_detail;

// What the policy remembers of one target between instants.
struct TargetMemory {
  EncounterTracker tracker;
  double course_at_fix_deg = 0.0;      // the target's, for Rule 17(a)(ii)
  double own_course_at_fix_deg = 0.0;  // the set course then: Rules 14/15 forbid port turns from it
  bool may_act = false;  // stand-on: Rule 17(a)(ii)'s point reached (latched for the encounter)
  double course_at_point_deg = 0.0;  // the set course then: 17(c) forbids port turns from it
  bool acted = false;                // acted for in the current manoeuvre
  // Held, but past its CPA and opening for passed_hold_s: it binds the manoeuvre no longer, so
  // the return may begin before the tracker's range test calls it passed (its cone still counts,
  // and the return may not close it).
  bool opening = false;
  // Overtaking, held, and the route's course is clear of it: on that course no new risk of
  // collision with it would begin (a ship of nearly the own speed abeam keeps its CPA ahead for
  // as long as the run lasts). It no longer holds the own ship off its route; the return keeps
  // clear of it as of a ship overtaken and passed.
  bool kept_clear = false;
  // When kept_clear: the courses on which the return would start a new risk with it, as worked
  // out at this instant for the test (the return keeps clear of exactly these).
  CourseSet kept_clear_courses{};
  EncounterType met = EncounterType::None;  // the type of the last encounter with it
};

// The rule a target's constraints stand for, by its held encounter type.
BindingRule rule_of(EncounterType type) {
  switch (type) {
    case EncounterType::HeadOn:
      return BindingRule::Rule14;
    case EncounterType::CrossingGiveWay:
      return BindingRule::Rule15;
    case EncounterType::OvertakingGiveWay:
      return BindingRule::Rule13;
    case EncounterType::CrossingStandOn:
    case EncounterType::OvertakenStandOn:
      return BindingRule::Rule17;
    case EncounterType::None:
      break;
  }
  return BindingRule::Safety;
}

// Kuwata et al.'s COLREG constraint for a give-way or head-on ship: the relative velocity must
// not point to port of the line of sight (that passage leaves the target to starboard: ahead of
// a crosser, starboard to starboard head-on). With n the line of sight turned 90° to starboard,
// the forbidden courses satisfy Vos·cos(ψ − (b + 90°)) < vt·n, an arc centred on b − 90°.
// Nothing when no course can break it; nothing either when no course can keep it (then the
// rules cannot be met by turning and the cone alone decides).
std::optional<CourseArc> wrong_side_arc(double bearing_deg_, const Eigen::Vector2d& target_mps,
                                        double own_speed_mps) {
  if (!(own_speed_mps > 0.0)) return std::nullopt;
  const double c = target_mps.dot(course_vector(bearing_deg_ + 90.0)) / own_speed_mps;
  if (c <= -1.0 || c >= 1.0) return std::nullopt;
  const double half_deg = 180.0 - rad_to_deg(std::acos(c));
  return CourseArc{wrap_360(bearing_deg_ - 90.0 - half_deg), 2.0 * half_deg};
}

class ColregPolicy final : public Policy {
 public:
  ColregPolicy(const AvoidanceSettings& settings, const PolicySetup& setup)
      : settings_(settings),
        colreg_(setup.colreg),
        follower_(Route(setup.start_m, setup.initial_course_deg, setup.route_m)),
        set_course_deg_(wrap_360(setup.initial_course_deg)) {}

  Decision decide(double t_s, const OwnView& own, std::span<const TargetView> targets) override;

  std::unique_ptr<Policy> clone() const override { return std::make_unique<ColregPolicy>(*this); }

 private:
  // The courses more than half the review's port-turn tolerance to port of `course_deg` (Rules
  // 14, 15 and 17(c): no turn to port), so that the margin still leaves the course itself.
  CourseArc port_of(double course_deg) const {
    const double to = course_deg - colreg_.port_turn_tolerance_deg / 2.0;
    return {wrap_360(to - 180.0), 180.0};
  }

  // Classifies every target, assesses its planning cone and collects what each forbids.
  void assess_all(double t_s, const OwnView& own, std::span<const TargetView> targets, Decision& d);
  // Whether target i is an encounter the own ship must act in now (a give-way or head-on ship,
  // or a stand-on one past the point of action).
  bool binding_encounter(std::size_t i) const;
  // The ship is not between the own ship and its route (its leg), or lies beyond the route by
  // the risk DCPA: the own ship on its route keeps clear of it.
  bool clear_of_route(const TargetView& target) const;
  // ψd while avoiding: the held course, or the nearest admissible one beyond it.
  void choose_avoiding(const OwnView& own, std::span<const TargetView> targets, Decision& d);
  // ψd on the route or returning to it once no encounter binds: the route's course when the turn
  // to it sweeps only free courses, else the free course nearest it on the heading's side.
  void choose_returning(const OwnView& own, std::span<const TargetView> targets,
                        double route_course, Decision& d);
  // What the return may not do to a ship already met (return_parts.hpp).
  std::vector<Constraint> return_constraints(const OwnView& own,
                                             std::span<const TargetView> targets) const;
  void record_acting(Decision& d) const;

  AvoidanceSettings settings_;
  ColregSettings colreg_;
  RouteFollower follower_;
  double set_course_deg_;
  bool avoiding_ = false;
  std::optional<double> base_course_deg_;  // the course the manoeuvre altered from (Rule 8)
  std::size_t base_target_ = 0;            // the target it altered for
  BindingRule manoeuvre_rule_ = BindingRule::None;  // the rule the manoeuvre is for
  std::vector<TargetMemory> memory_;
  std::vector<std::size_t> causes_;      // the targets that blocked the course held before
  std::vector<Constraint> constraints_;  // scratch, refilled every instant
};

bool ColregPolicy::clear_of_route(const TargetView& target) const {
  const double clear_m =
      return_detail::kBeyondRisk * std::max(colreg_.risk_dcpa_m, target.radius_m);
  const double target_xte =
      follower_.route().along_and_across_m(follower_.leg(), target.position_m).y();
  const double own_xte = follower_.cross_track_m();
  const double side = own_xte < 0.0 ? -1.0 : 1.0;  // of the route the own ship is on
  // Farther from the route than the own ship, or beyond it by the clearance.
  return side * (own_xte - target_xte) <= 0.0 || -side * target_xte >= clear_m;
}

bool ColregPolicy::binding_encounter(std::size_t i) const {
  const EncounterType type = memory_[i].tracker.type();
  if (type == EncounterType::None || memory_[i].opening) return false;
  return !is_stand_on(type) || memory_[i].may_act;
}

void ColregPolicy::assess_all(double t_s, const OwnView& own, std::span<const TargetView> targets,
                              Decision& d) {
  ObstacleOptions options;
  if (settings_.tcpa_horizon_s) options.time_horizon_s = *settings_.tcpa_horizon_s;
  const Eigen::Vector2d own_velocity = velocity_vector(own.speed_mps, own.course_deg);
  const double scale = 1.0 + settings_.clearance_buffer;
  constraints_.clear();
  d.targets.reserve(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const TargetView& tv = targets[i];
    TargetMemory& m = memory_[i];
    // Assessed first: the tracker takes the assessment's range and CPA, not computing them again.
    TargetAssessment a =
        decision_detail::assess(tv, own, own_velocity, tv.radius_m * scale, options);
    const EncounterUpdate u =
        m.tracker.update(t_s,
                         {own.position_m, own.course_deg, own.speed_mps, tv.position_m,
                          tv.velocity_mps, tv.course_deg, tv.radius_m, tv.is_static},
                         a.range_m, a.cpa);
    if (u.fixed) {
      m.course_at_fix_deg = tv.course_deg;
      m.own_course_at_fix_deg = own.course_deg;  // the heading: the review measures from it
      m.may_act = false;
      m.acted = false;  // a new encounter: a new alteration for it
      m.met = u.type;
    }
    const std::optional<double> past_cpa = m.tracker.past_cpa_since_s();
    m.opening =
        u.type != EncounterType::None && past_cpa && t_s - *past_cpa >= colreg_.passed_hold_s;
    const EncounterType type = u.type;
    // Rule 17(a)(ii), as the review states it: the give-way ship has not altered course and is
    // close in time or range.
    if (is_stand_on(type) && !m.may_act) {
      const EncounterGeometry& g = u.geometry;
      const bool not_acting =
          std::abs(wrap_180(tv.course_deg - m.course_at_fix_deg)) < colreg_.give_way_action_deg;
      const bool close =
          (g.cpa.defined && g.cpa.tcpa_s > 0.0 && g.cpa.tcpa_s <= colreg_.stand_on_action_tcpa_s) ||
          g.range_m <= colreg_.stand_on_action_range_m;
      if (not_acting && close) {
        m.may_act = true;
        m.course_at_point_deg = own.course_deg;
      }
    }

    const bool safety_only = tv.is_static || type == EncounterType::None || m.opening;
    if (safety_only) {
      // A hazard, a ship in no encounter or one past and opening: safety only, within the range
      // at which a risk of collision is judged (not the paper's action range: the rules may
      // leave few courses free, so hazards are seen as early as ships).
      a.considered = a.range_m <= colreg_.risk_range_m;
      if (!a.considered) a.ignored = Ignored::BeyondActionRange;
    } else {
      a.considered = binding_encounter(i);
      if (!a.considered) a.ignored = Ignored::StandOn;
    }
    if (a.considered) {
      const BindingRule rule = safety_only ? BindingRule::Safety : rule_of(type);
      for (const CourseArc& arc : a.colliding.arcs()) constraints_.push_back({arc, i, rule});
      if (safety_only) {
        d.targets.push_back(std::move(a));
        continue;
      }
      const bool closing = a.cpa.defined && a.cpa.tcpa_s > 0.0 && !a.inside_radius;
      const bool give_way = type == EncounterType::HeadOn || type == EncounterType::CrossingGiveWay;
      if (closing && give_way) {
        if (const auto arc = wrong_side_arc(a.bearing_deg, tv.velocity_mps, own.speed_mps))
          constraints_.push_back({*arc, i, rule});
      }
      // Rules 14 and 15: no turn to port until the ship is passed.
      if (give_way) constraints_.push_back({port_of(m.own_course_at_fix_deg), i, rule});
      // Rule 17(c): no turn to port for a ship on the own port side.
      if (is_stand_on(type) && wrap_180(a.bearing_deg - own.course_deg) < 0.0)
        constraints_.push_back({port_of(m.course_at_point_deg), i, rule});
    }
    d.targets.push_back(std::move(a));
  }
}

void ColregPolicy::choose_avoiding(const OwnView& own, std::span<const TargetView> targets,
                                   Decision& d) {
  const double margin = settings_.margin_deg;
  const double held = set_course_deg_;
  // A target that now blocks the held course and was not acted for in this manoeuvre starts a
  // new alteration from the held course, readily apparent again (Rule 8(b)).
  for (const Constraint& c : constraints_) {
    if (c.rule != BindingRule::Safety && !memory_[c.target].acted &&
        arc_holds(c.arc, held, margin)) {
      // From the heading, not the set course: the ship may still be turning towards the course
      // it was set to, and the alteration is what it shows.
      base_course_deg_ = wrap_360(own.course_deg);
      base_target_ = c.target;
      manoeuvre_rule_ = c.rule;
      break;
    }
  }
  std::vector<Constraint> all = constraints_;
  const double a = manoeuvre_rule_ == BindingRule::Rule17 ? settings_.stand_on_alteration_deg
                                                          : settings_.min_alteration_deg;
  if (base_course_deg_ && a > margin) {
    // The courses closer than the minimum alteration to the base: (base − A, base + A), so that
    // the margin puts the nearest admissible course exactly A away.
    all.push_back({{wrap_360(*base_course_deg_ - a + margin), 2.0 * (a - margin)},
                   base_target_,
                   BindingRule::Rule8});
  }
  std::vector<CourseArc> arcs;
  arcs.reserve(all.size());
  for (const Constraint& c : all) arcs.push_back(c.arc);
  d.forbidden = CourseSet::from_arcs(std::move(arcs));
  const CourseSet blocked = d.forbidden.expanded(margin);
  d.admissible = blocked.complement();
  d.reference_course_deg = held;
  if (!blocked.contains(held)) {
    d.demanded_course_deg = held;
    d.reason = DecisionReason::Hold;
    d.rule = manoeuvre_rule_;
    return;
  }
  // The held course is blocked: the targets that block it are what the own ship turns from.
  causes_.clear();
  for (const Constraint& c : constraints_) {
    if (arc_holds(c.arc, held, margin) &&
        std::find(causes_.begin(), causes_.end(), c.target) == causes_.end())
      causes_.push_back(c.target);
  }
  std::sort(causes_.begin(), causes_.end());
  if (const std::optional<double> nearest = nearest_outside(blocked, held)) {
    ConeEdge edge;
    const std::optional<Constraint> owner = edge_owner(all, *nearest, margin, edge);
    d.reason = DecisionReason::ConeEdge;
    d.demanded_course_deg = *nearest;
    if (owner) {
      d.edge = edge;
      d.rule = owner->rule;
      // Beyond a cone or a side line, go the hysteresis further so that the growing cone does
      // not block the new course at once; the minimum alteration's edge does not move.
      const double pushed = wrap_360(*nearest + edge.side * settings_.hysteresis_deg);
      if (owner->rule != BindingRule::Rule8 && !blocked.contains(pushed))
        d.demanded_course_deg = pushed;
    }
    return;
  }
  // Nothing keeps every rule: safety first. The buffered cones alone, then the paper's decision
  // with the true radii (and its max-min-miss course when even that is empty).
  CourseSet safety;
  {
    std::vector<CourseArc> only_cones;
    for (const auto& target : d.targets) {
      if (!target.considered) continue;
      for (const CourseArc& arc : target.colliding.arcs()) only_cones.push_back(arc);
    }
    safety = CourseSet::from_arcs(std::move(only_cones));
  }
  if (const std::optional<double> nearest = nearest_outside(safety.expanded(margin), held)) {
    d.demanded_course_deg = *nearest;
    d.reason = DecisionReason::ConeEdge;
    d.rule = BindingRule::Safety;
    d.edge = decision_detail::edge_at(d.targets, *nearest, margin);
    return;
  }
  OwnView view = own;
  view.reference_course_deg = held;
  Decision paper = vochart::decide(settings_, view, targets);
  d.demanded_course_deg = paper.demanded_course_deg;
  d.admissible_empty = paper.admissible_empty;
  d.reason = paper.reason;
  d.edge = paper.edge;
  d.rule = BindingRule::Safety;
}

std::vector<Constraint> ColregPolicy::return_constraints(
    const OwnView& own, std::span<const TargetView> targets) const {
  std::vector<Constraint> out;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const TargetMemory& m = memory_[i];
    // A ship never met is left to the tracker (its encounter begins when its risk does); one
    // held and not yet opening is avoided or stood on by its own rules.
    const bool held = m.tracker.type() != EncounterType::None;
    if (targets[i].is_static || (held && !m.opening && !m.kept_clear)) continue;
    if (!held && m.met == EncounterType::None) continue;
    // A ship it was overtaking: no new risk of collision at all (the return would otherwise
    // zigzag behind it, one encounter after another). Any other: none that would call for
    // action at once (Rule 17(a)(ii)'s time or range), so that a ship running beside does not
    // hold it off its route for good.
    const bool overtaken = m.met == EncounterType::OvertakingGiveWay;
    // A ship kept clear of is one being overtaken, held and not opening: its set is the test's.
    const CourseSet courses =
        m.kept_clear ? m.kept_clear_courses
                     : return_detail::no_return_courses(
                           targets[i], own, colreg_, held && m.opening,
                           overtaken ? colreg_.risk_range_m : colreg_.stand_on_action_range_m,
                           overtaken ? colreg_.risk_tcpa_s : colreg_.stand_on_action_tcpa_s);
    for (const CourseArc& arc : courses.arcs()) out.push_back({arc, i, BindingRule::Safety});
  }
  return out;
}

void ColregPolicy::choose_returning(const OwnView& own, std::span<const TargetView> targets,
                                    double route_course, Decision& d) {
  causes_.clear();  // on the route or steering back to it: acting for no target
  const std::optional<return_detail::ReturnCourse> r = return_detail::return_course(
      constraints_, return_constraints(own, targets), wrap_360(own.course_deg), route_course,
      set_course_deg_, settings_.margin_deg, settings_.hysteresis_deg);
  if (!r) {
    choose_avoiding(own, targets, d);
    return;
  }
  d.reference_course_deg = route_course;
  d.rule = BindingRule::Safety;
  d.demanded_course_deg = r->course_deg;
  d.forbidden = r->forbidden;
  d.admissible = r->admissible;
  d.edge = r->edge;
  d.reason = r->course_deg == route_course ? DecisionReason::Route : DecisionReason::ConeEdge;
}

void ColregPolicy::record_acting(Decision& d) const {
  d.acting =
      std::abs(wrap_180(d.demanded_course_deg - d.course_deg)) > settings_.action_tolerance_deg;
  // Steering back to the route is acting for no target.
  if (!d.acting || d.reason == DecisionReason::Route) return;
  // The targets turned away from: those that blocked the course held before the alteration
  // (a cone the turn sweeps through on its way is not one the own ship acts for).
  d.acting_for = causes_;
}

Decision ColregPolicy::decide(double t_s, const OwnView& own, std::span<const TargetView> targets) {
  if (memory_.size() != targets.size()) {
    memory_.assign(targets.size(), TargetMemory{EncounterTracker(colreg_)});
  }
  Decision d;
  d.course_deg = wrap_360(own.course_deg);
  d.action_range_m = colreg_.risk_range_m;  // hazards and ships in no encounter are seen within it
  follower_.update(own.position_m);
  const double route_course = follower_.los_course_deg(settings_.route_lookahead_m);
  assess_all(t_s, own, targets, d);

  bool encounter_active = false;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    TargetMemory& m = memory_[i];
    m.kept_clear = false;
    if (m.tracker.type() == EncounterType::OvertakingGiveWay && !m.opening &&
        clear_of_route(targets[i])) {
      m.kept_clear_courses = return_detail::no_return_courses(
          targets[i], own, colreg_, false, colreg_.risk_range_m, colreg_.risk_tcpa_s);
      m.kept_clear = !m.kept_clear_courses.contains(route_course);
    }
    encounter_active |= binding_encounter(i) && !m.kept_clear;
  }
  const double margin = settings_.margin_deg;
  if (!avoiding_) {
    if (const Constraint* c = holding(constraints_, route_course, margin)) {
      // The route's course is blocked: keep the course being steered while it is admissible
      // (a hazard or a passed ship ahead of the route only delays the return to it).
      avoiding_ = true;
      manoeuvre_rule_ = c->rule;
      if (c->rule != BindingRule::Safety) {
        base_course_deg_ = wrap_360(own.course_deg);
        base_target_ = c->target;
      }
    }
  }
  bool returning = false;
  if (avoiding_ && !encounter_active) {
    // Every encounter is over or past and opening: the manoeuvre ends. Take the route up again
    // when its course is clear by the hysteresis, else steer towards it as far as is free.
    base_course_deg_.reset();
    for (TargetMemory& m : memory_) m.acted = false;
    returning = holding(constraints_, route_course, margin + settings_.hysteresis_deg) != nullptr;
    avoiding_ = returning;
  }
  if (avoiding_ && !returning) {
    choose_avoiding(own, targets, d);
  } else {
    choose_returning(own, targets, route_course, d);
  }
  set_course_deg_ = d.demanded_course_deg;
  record_acting(d);
  for (std::size_t i : d.acting_for) memory_[i].acted = true;
  return d;
}

}  // namespace

std::unique_ptr<Policy> make_colreg_policy(const AvoidanceSettings& settings,
                                           const PolicySetup& setup) {
  return std::make_unique<ColregPolicy>(settings, setup);
}

}  // namespace vochart
