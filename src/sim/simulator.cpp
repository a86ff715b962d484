#include "vochart/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <span>
#include <string>

#include "colreg_monitor.hpp"
#include "episode_spans.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"
#include "vochart/sim/events.hpp"
#include "vochart/sim/keyframes.hpp"

namespace vochart {

namespace {

// printf-style text for a failure message (the core stays free of formatting libraries; the
// process never changes the C locale, so numbers read the same everywhere).
template <class... Args>
std::string text(const char* format, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

constexpr double kPositionBoundM = 1e12;  // far beyond any chart: the state ran away

// Why the own or a target state is not a computed state any more, if it is not.
std::optional<std::string> runaway(const World& world, const SimState& state) {
  const OwnShipState& o = state.own;
  for (double v : {o.x_m, o.y_m, o.course_deg, o.yaw_rate_dps, o.rudder_deg}) {
    if (!std::isfinite(v)) {
      return text(
          "own ship state not finite (x %g m, y %g m, course %g deg, yaw rate %g deg/s, "
          "rudder %g deg)",
          o.x_m, o.y_m, o.course_deg, o.yaw_rate_dps, o.rudder_deg);
    }
  }
  if (std::abs(o.yaw_rate_dps) > world.yaw_rate_bound_dps) {
    return text("own yaw rate %.4g deg/s beyond the model's bound of %.4g deg/s", o.yaw_rate_dps,
                world.yaw_rate_bound_dps);
  }
  if (std::abs(o.x_m) > kPositionBoundM || std::abs(o.y_m) > kPositionBoundM) {
    return text("own position (%.4g, %.4g) m ran away", o.x_m, o.y_m);
  }
  for (std::size_t i = 0; i < state.targets.size(); ++i) {
    const Eigen::Vector2d& p = state.targets[i].position_m();
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > kPositionBoundM) {
      return "target " + world.scenario.targets[i].name +
             text(" position (%.4g, %.4g) m ran away", p.x(), p.y());
    }
  }
  return std::nullopt;
}

// The route facts at a control instant, against the leg being sailed.
double track_route(const Scenario& sc, const OwnShipState& own, OutcomeTracker& outcome) {
  RouteOutcome& route = outcome.route;
  const double cross_track = outcome.route_follower.update({own.x_m, own.y_m});
  route.max_cross_track_m = std::max(route.max_cross_track_m, std::abs(cross_track));
  route.final_cross_track_m = cross_track;
  route.max_course_deviation_deg = std::max(
      route.max_course_deviation_deg, std::abs(wrap_180(own.course_deg - sc.own_ship.course_deg)));
  return cross_track;
}

// One integration step's distances: the running minimum and the spans inside R.
void track_distance(OutcomeTracker& o, std::size_t i, double distance_m, double t_s) {
  TargetOutcome& target = o.targets[i];
  if (distance_m < target.min_distance_m) {
    target.min_distance_m = distance_m;
    target.t_min_distance_s = t_s;
  }
  const bool inside = distance_m < target.radius_m;
  if (inside && !o.inside[i]) target.violations.push_back({t_s, t_s, distance_m});
  if (inside) {
    ViolationSpan& span = target.violations.back();
    span.end_s = t_s;
    span.min_distance_m = std::min(span.min_distance_m, distance_m);
  }
  o.inside[i] = inside;
}

Verdict verdict_of(const std::vector<TargetOutcome>& targets, double no_admissible_s,
                   const std::optional<NumericalFailure>& failure) {
  Verdict v;
  v.no_admissible_s = no_admissible_s;
  v.numerical_failure = failure;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    if (targets[i].violated) v.violated.push_back(i);
    if (!v.tightest || targets[i].closest_ratio < targets[*v.tightest].closest_ratio)
      v.tightest = i;
  }
  if (failure) {
    v.status = VerdictStatus::NumericalFailure;
  } else if (!v.violated.empty() || no_admissible_s > 0.0) {
    v.status = VerdictStatus::Fail;
  }
  return v;
}

}  // namespace

const char* verdict_status_name(VerdictStatus status) {
  switch (status) {
    case VerdictStatus::Pass:
      return "pass";
    case VerdictStatus::Fail:
      return "fail";
    case VerdictStatus::NumericalFailure:
      return "numerical failure";
  }
  return "unknown";
}

bool is_whole_multiple(double value, double unit) {
  if (!(unit > 0.0) || !(value > 0.0)) return false;
  const double ratio = value / unit;
  return std::abs(ratio - std::round(ratio)) <= 1e-9 * std::max(1.0, ratio);
}

World::World(Scenario s) : scenario(std::move(s)) {
  const Scenario& sc = scenario;
  VOCHART_CHECK(is_whole_multiple(sc.control_period_s, sc.step_s),
                "control_period_s " + std::to_string(sc.control_period_s) + " step_s " +
                    std::to_string(sc.step_s));
  VOCHART_CHECK(sc.duration_s >= 0.0, "duration_s " + std::to_string(sc.duration_s));
  substeps_per_control = static_cast<int>(std::lround(sc.control_period_s / sc.step_s));
  controls_total = static_cast<int>(std::floor(sc.duration_s / sc.control_period_s + 1e-9));
  const ShipDynamics& d = sc.own_model.dynamics;
  // A first-order lag driven by |δ| ≤ δmax keeps |r| ≤ K·δmax; twice that means a runaway.
  yaw_rate_bound_dps = 2.0 * std::abs(d.nomoto_gain_per_s) * d.rudder_limit_deg + 1.0;
}

OutcomeTracker::OutcomeTracker(const Scenario& sc)
    : route_follower(Route(sc.own_ship.position_m, sc.own_ship.course_deg, sc.own_route_m)) {}

namespace {

PolicySetup policy_setup(const Scenario& sc) {
  PolicySetup setup;
  setup.initial_course_deg = sc.own_ship.course_deg;
  setup.start_m = sc.own_ship.position_m;
  setup.route_m = sc.own_route_m;
  setup.colreg = sc.colreg;
  return setup;
}

}  // namespace

SimState::SimState(const World& world)
    : policy(make_policy(world.scenario.avoidance, policy_setup(world.scenario))),
      autopilot(world.scenario.own_model.autopilot,
                world.scenario.own_model.dynamics.rudder_limit_deg),
      outcome(world.scenario) {
  const Scenario& sc = world.scenario;
  own.x_m = sc.own_ship.position_m.x();
  own.y_m = sc.own_ship.position_m.y();
  own.course_deg = wrap_360(sc.own_ship.course_deg);
  for (std::size_t i = 0; i < sc.targets.size(); ++i) {
    const TargetSpec& t = sc.targets[i];
    const CourseNoise noise = t.is_static ? CourseNoise{0.0, 0.0} : sc.noise;
    targets.emplace_back(t.position_m, t.course_deg, t.is_static ? 0.0 : t.speed_mps, noise,
                         stream_seed(sc.seed, i));
    TargetOutcome o;
    o.radius_m = t.radius_m;
    o.min_distance_m = (t.position_m - sc.own_ship.position_m).norm();
    outcome.targets.push_back(o);
    outcome.inside.push_back(false);
    outcome.last_interval.push_back({o.min_distance_m, 0.0});
    track_distance(outcome, i, o.min_distance_m, 0.0);
  }
}

Instant step(const World& world, SimState& state) {
  const Scenario& sc = world.scenario;
  Instant instant;
  instant.t_s = state.t_s(world);
  instant.own = state.own;

  std::vector<TargetView>& views = state.views;
  views.clear();
  instant.targets.reserve(state.targets.size());
  for (std::size_t i = 0; i < state.targets.size(); ++i) {
    TargetMotion& target = state.targets[i];
    target.draw_noise();
    views.push_back({target.position_m(), target.velocity_mps(), sc.targets[i].radius_m,
                     target.course_deg(), sc.targets[i].is_static});
    instant.targets.push_back({target.position_m(), target.velocity_mps(), target.course_deg()});
  }
  const OwnView own_view{{state.own.x_m, state.own.y_m},
                         state.own.course_deg,
                         sc.own_ship.speed_mps,
                         state.own.course_deg};
  instant.decision = state.policy->decide(instant.t_s, own_view, views);
  instant.demanded_rudder_deg = state.autopilot.update(instant.decision.demanded_course_deg,
                                                       state.own.course_deg, state.own.rudder_deg);

  OutcomeTracker& outcome = state.outcome;
  instant.cross_track_m = track_route(sc, state.own, outcome);
  if (instant.decision.admissible_empty) outcome.no_admissible_s += sc.control_period_s;
  for (std::size_t i : instant.decision.acting_for) {
    if (!outcome.targets[i].first_action_s) outcome.targets[i].first_action_s = instant.t_s;
  }
  if (state.failure) return instant;  // a failed run does not advance

  for (StepMinimum& m : outcome.last_interval) m = {INFINITY, instant.t_s};
  // Each step's distances are taken as the step is made, so that they overlap the next step's
  // arithmetic (Rk4Run).
  Rk4Run run(state.own, sc.own_model.dynamics, sc.own_ship.speed_mps, instant.demanded_rudder_deg,
             sc.step_s);
  for (int sub = 0; sub < world.substeps_per_control; ++sub) {
    const double t = instant.t_s + (sub + 1) * sc.step_s;
    const Eigen::Vector2d own_position = run.step();
    for (std::size_t i = 0; i < state.targets.size(); ++i) {
      state.targets[i].advance(sc.step_s);
      const double d = (state.targets[i].position_m() - own_position).norm();
      track_distance(outcome, i, d, t);
      if (d < outcome.last_interval[i].distance_m) outcome.last_interval[i] = {d, t};
    }
  }
  state.own = run.state();
  ++state.control_index;
  if (const auto why = runaway(world, state))
    state.failure = NumericalFailure{state.t_s(world), *why};
  return instant;
}

namespace {

// Where the own ship starts to act for a target: a new episode of Decision::acts_for, cut as the
// ActionFor events are (episode_spans.hpp), but over every control instant.
class ActionStarts {
 public:
  ActionStarts(std::size_t targets, double gap_s) : spans_(targets, sim_detail::Spans(gap_s)) {}
  std::span<const colreg_detail::ActionStart> at(const Instant& in) {
    starts_.clear();
    for (std::size_t i : in.decision.acting_for) {
      if (spans_[i].add(instant_, in.t_s)) starts_.push_back({i, in.decision.demanded_course_deg});
    }
    ++instant_;
    return starts_;
  }

 private:
  std::vector<sim_detail::Spans> spans_;
  std::size_t instant_ = 0;
  std::vector<colreg_detail::ActionStart> starts_;
};

}  // namespace

SimResult simulate(const Scenario& scenario, const SimOptions& options) {
  const World world(scenario);
  SimState state(world);
  SimResult result;
  result.scenario = scenario;
  int every = 1;
  if (options.record_interval_s) {
    VOCHART_CHECK(is_whole_multiple(*options.record_interval_s, scenario.control_period_s),
                  "record_interval_s " + std::to_string(*options.record_interval_s));
    every = static_cast<int>(std::lround(*options.record_interval_s / scenario.control_period_s));
  }
  if (options.record_instants) {
    result.instants.reserve(static_cast<std::size_t>(world.controls_total / every) + 2);
  }
  // The COLREG analysis sees every control instant, whatever is recorded.
  colreg_detail::ColregMonitor colreg(world.scenario);
  ActionStarts actions(scenario.targets.size(), scenario.episode_gap_s);
  const auto keep = [&](Instant&& instant) {
    colreg.keep_held();
    result.instants.push_back(std::move(instant));
  };
  for (int k = 0; k < world.controls_total && !state.failure; ++k) {
    Instant instant = step(world, state);
    colreg.observe(instant, actions.at(instant), state.outcome.last_interval);
    if (options.record_instants && k % every == 0) keep(std::move(instant));
  }
  // The instant at the end of the run is recorded from a copy: its integration lies past the
  // end (a failed run records the state it failed in).
  SimState last = state;
  Instant end = step(world, last);
  colreg.observe(end, actions.at(end), {});
  result.end_time_s = end.t_s;
  if (options.record_instants) keep(std::move(end));

  result.outcomes = state.outcome.targets;
  for (TargetOutcome& o : result.outcomes) {
    o.violated = o.min_distance_m < o.radius_m;
    o.closest_ratio = o.min_distance_m / o.radius_m;
  }
  result.route = last.outcome.route;
  result.verdict = verdict_of(result.outcomes, last.outcome.no_admissible_s, state.failure);
  result.colreg = colreg.finish();
  if (options.record_instants) {
    derive_events(result);
    result.events.insert(result.events.end(), colreg.events().begin(), colreg.events().end());
    std::stable_sort(result.events.begin(), result.events.end(),
                     [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
    derive_keyframes(result);
  }
  return result;
}

std::size_t SimResult::instant_at(double t_s) const {
  if (instants.empty()) return 0;
  // Instants are in time order but may be spaced unevenly at the end: search, then pick nearer.
  const auto it = std::lower_bound(instants.begin(), instants.end(), t_s,
                                   [](const Instant& in, double t) { return in.t_s < t; });
  if (it == instants.begin()) return 0;
  if (it == instants.end()) return instants.size() - 1;
  const auto k = static_cast<std::size_t>(it - instants.begin());
  return t_s - instants[k - 1].t_s <= instants[k].t_s - t_s ? k - 1 : k;
}

double SimResult::end_s() const { return instants.empty() ? end_time_s : instants.back().t_s; }

}  // namespace vochart
