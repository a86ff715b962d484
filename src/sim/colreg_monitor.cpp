#include "colreg_monitor.hpp"

#include <algorithm>

#include "vochart/core/angles.hpp"

namespace vochart::colreg_detail {

EncounterObservation observation_of(const Scenario& scenario, const Instant& in, std::size_t i) {
  const TargetSpec& spec = scenario.targets[i];
  const TargetState& target = in.targets[i];
  EncounterObservation o;
  o.own_position_m = {in.own.x_m, in.own.y_m};
  o.own_course_deg = in.own.course_deg;
  o.own_speed_mps = scenario.own_ship.speed_mps;
  o.target_position_m = target.position_m;
  o.target_velocity_mps = target.velocity_mps;
  o.target_course_deg = target.course_deg;
  o.radius_m = spec.radius_m;
  o.is_static = spec.is_static;
  return o;
}

void ColregMonitor::Crossing::feed(const EncounterObservation& o, double t_s) {
  const double speed = o.target_velocity_mps.norm();
  if (!(speed > 0.0)) return;  // a stopped target has no track to cross
  const Eigen::Vector2d from_target = o.own_position_m - o.target_position_m;
  const Eigen::Vector2d heading = o.target_velocity_mps / speed;  // along its course, no trig
  const double a = from_target.dot(heading);
  const double l = from_target.dot(Eigen::Vector2d(-heading.y(), heading.x()));
  if (started && (lateral < 0.0) != (l < 0.0)) {
    // Where the lateral offset changes sign the own ship is on the target's track line.
    const double f = lateral / (lateral - l);
    const double ahead = along + f * (a - along);
    if (ahead > 0.0 && (!best || ahead < best->value)) best = Extreme{ahead, t_s};
  }
  started = true;
  lateral = l;
  along = a;
}

ColregMonitor::ColregMonitor(const Scenario& scenario) : scenario_(scenario) {
  targets_.reserve(scenario.targets.size());
  for (std::size_t i = 0; i < scenario.targets.size(); ++i) targets_.emplace_back(scenario.colreg);
}

void ColregMonitor::observe(const Instant& in, std::span<const ActionStart> actions,
                            std::span<const StepMinimum> closest) {
  last_t_s_ = in.t_s;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const ActionStart* action = nullptr;
    for (const ActionStart& a : actions) {
      if (a.target == i) action = &a;
    }
    observe_target(i, in, observation_of(scenario_, in, i), action,
                   i < closest.size() ? &closest[i] : nullptr);
  }
}

void ColregMonitor::observe_target(std::size_t i, const Instant& in, const EncounterObservation& o,
                                   const ActionStart* action, const StepMinimum* step_closest) {
  const ColregSettings& s = scenario_.colreg;
  Target& m = targets_[i];
  const double t = in.t_s, course = in.own.course_deg;
  // The decision assessed the same positions and velocities: its range and CPA are the tracker's.
  const std::vector<TargetAssessment>& assessed = in.decision.targets;
  const EncounterUpdate u = i < assessed.size()
                                ? m.tracker.update(t, o, assessed[i].range_m, assessed[i].cpa)
                                : m.tracker.update(t, o);

  if (action) {
    const int turn = wrap_180(action->demanded_course_deg - course) >= 0.0 ? 1 : -1;
    if (!m.record.first_action) m.record.first_action = FirstAction{t, turn};
    if (!m.action) {
      ActionEvidence a;
      a.t_s = t;
      a.turn = turn;
      a.course_deg = course;
      a.geometry = encounter_geometry(o);
      a.most_port = {0.0, t};
      m.action = a;
      m.window_open = true;
      if (!m.running) m.running = Running::begin(t, course, o);
    }
  }
  if (u.fixed) {
    if (m.after) {  // the previous encounter's crossing ends before this one's fix
      m.ended.back().crossing_ahead = m.after->best;
      m.after.reset();
    }
    m.held = EncounterEpisode{u.type, t, std::nullopt, t, u.geometry};
    if (!m.running) m.running = Running::begin(t, course, o);
    m.course_at_fix = o.target_course_deg;
    m.may_act_decided = false;
    m.may_act_s.reset();
    m.at_cpa.reset();
    events_.push_back({t, EventKind::EncounterFixed, i, u.geometry.range_m, u.type});
  }

  if (m.running) {
    Running& r = *m.running;
    const double port = wrap_180(course - r.reference_deg);
    if (port < r.most_port.value) r.most_port = {port, t};
    if (u.geometry.range_m < r.closest.value) {
      r.closest = {u.geometry.range_m, t};
      r.at_closest = o;
    }
    if (step_closest && step_closest->distance_m < r.closest.value) {
      r.closest = {step_closest->distance_m, step_closest->t_s};
      r.at_closest = o;
    }
    r.crossing.feed(o, t);
  }
  if (m.after) m.after->feed(o, t);
  if (m.action) {
    ActionEvidence& a = *m.action;
    const double change = wrap_180(course - a.course_deg);
    if (change < a.most_port.value) a.most_port = {change, t};
    // The window's last instant is the one nearest its end (Δc/2 on either side).
    m.window_open =
        m.window_open && t - (a.t_s + s.apparent_window_s) < 0.5 * scenario_.control_period_s;
    if (m.window_open) a.apparent_change_deg = std::max(a.apparent_change_deg, std::abs(change));
  }
  if (m.held && !m.may_act_decided) {
    if (std::abs(wrap_180(o.target_course_deg - m.course_at_fix)) >= s.give_way_action_deg) {
      m.may_act_decided = true;  // the give-way ship acted: the stand-on ship keeps holding on
    } else {
      const ClosestApproach& cpa = u.geometry.cpa;
      const bool close_in_time =
          cpa.defined && cpa.tcpa_s > 0.0 && cpa.tcpa_s <= s.stand_on_action_tcpa_s;
      if (close_in_time || u.geometry.range_m <= s.stand_on_action_range_m) {
        m.may_act_decided = true;
        m.may_act_s = t;
      }
    }
  }
  // The CPA candidate: TCPA went ≤ 0 at this instant (and stayed so, if the pass is confirmed).
  const std::optional<double> past_since =
      u.passed ? std::optional<double>(u.passed_at_s) : m.tracker.past_cpa_since_s();
  if (m.held && past_since && *past_since == t) {
    m.at_cpa = AtCpa{t, u.geometry.range_m, m.running->most_port,
                     m.action ? m.action->most_port : Extreme{0.0, t}};
  }
  if (u.passed) end_episode(i, t, u.passed_at_s);
}

void ColregMonitor::end_episode(std::size_t i, double t_s, std::optional<double> passed_s) {
  Target& m = targets_[i];
  EpisodeEvidence e;
  e.episode = *m.held;
  e.episode.passed_s = passed_s;
  e.episode.end_s = t_s;
  const Running& r = *m.running;
  e.begin_s = r.begin_s;
  e.reference_course_deg = r.reference_deg;
  e.pass_s = passed_s.value_or(t_s);
  const bool at_cpa = passed_s && m.at_cpa && m.at_cpa->t_s == *passed_s;
  e.most_port = at_cpa ? m.at_cpa->most_port : r.most_port;
  if (m.action && m.action->t_s <= e.pass_s) {
    e.action = m.action;
    if (at_cpa) e.action->most_port = m.at_cpa->action_most_port;
  }
  e.closest = r.closest;
  e.closest_relative_bearing_deg = encounter_geometry(r.at_closest).relative_bearing_deg;
  e.stand_on_may_act_s = m.may_act_s;
  if (passed_s) {
    const double range = at_cpa ? m.at_cpa->range_m : r.closest.value;
    events_.push_back({*passed_s, EventKind::EncounterPassed, i, range, e.episode.type});
  }
  m.ended.push_back(e);
  m.after = r.crossing;
  m.running.reset();
  m.action.reset();
  m.held.reset();
  m.at_cpa.reset();
}

void ColregMonitor::keep_held() {
  for (Target& m : targets_) m.record.held.push_back(m.tracker.type());
}

ColregRecord ColregMonitor::finish() {
  ColregRecord record;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    Target& m = targets_[i];
    if (m.held) end_episode(i, last_t_s_, std::nullopt);
    if (m.after) m.ended.back().crossing_ahead = m.after->best;
    const ReviewedTarget who{scenario_.colreg, scenario_.targets[i].name,
                             scenario_.targets[i].radius_m};
    for (std::size_t e = 0; e < m.ended.size(); ++e) {
      m.record.episodes.push_back(m.ended[e].episode);
      for (RuleCheck& c : review_episode(who, m.ended[e], e))
        m.record.checks.push_back(std::move(c));
    }
    record.targets.push_back(std::move(m.record));
  }
  return record;
}

}  // namespace vochart::colreg_detail
