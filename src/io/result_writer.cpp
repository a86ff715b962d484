#include "vochart/io/result_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>

#include "colreg_json.hpp"
#include "fixed_decimals.hpp"
#include "json_numbers.hpp"
#include "vochart/avoidance/policy.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/output_names.hpp"

namespace vochart::io {

namespace {

using nlohmann::ordered_json;

// The route's waypoints ([] for the line of the initial course).
ordered_json route_json(const std::vector<Eigen::Vector2d>& route_m) {
  ordered_json out = ordered_json::array();
  for (const Eigen::Vector2d& w : route_m) {
    out.push_back({{"x_m", rounded(w.x())}, {"y_m", rounded(w.y())}});
  }
  return out;
}

ordered_json scenario_parameters(const Scenario& s) {
  const AvoidanceSettings& a = s.avoidance;
  const ShipDynamics& d = s.own_model.dynamics;
  ordered_json targets = ordered_json::array();
  for (const TargetSpec& t : s.targets) {
    targets.push_back({{"name", t.name},
                       {"kind", t.is_static ? "static" : "ship"},
                       {"x_m", rounded(t.position_m.x())},
                       {"y_m", rounded(t.position_m.y())},
                       {"course_deg", rounded(t.course_deg)},
                       {"speed_mps", rounded(t.speed_mps)},
                       {"radius_m", rounded(t.radius_m)}});
  }
  return {
      {"duration_s", rounded(s.duration_s)},
      {"integration_step_s", rounded(s.step_s, 6)},
      {"control_period_s", rounded(s.control_period_s, 6)},
      {"output_interval_s", rounded(s.output_interval_s, 6)},
      {"episode_gap_s", rounded(s.episode_gap_s)},
      {"noise",
       {{"course_mean_deg", rounded(s.noise.mean_deg, 6)},
        {"course_std_deg", rounded(s.noise.stddev_deg, 6)}}},
      {"avoidance",
       {{"policy", std::string(policy_name(a.policy))},
        {"margin_deg", rounded(a.margin_deg, 6)},
        {"action_range_m", optional_number(a.action_range_m)},
        {"tcpa_horizon_s", optional_number(a.tcpa_horizon_s)},
        {"action_tolerance_deg", rounded(a.action_tolerance_deg, 6)},
        {"reference_course",
         a.reference == AvoidanceSettings::Reference::SetCourse ? "set" : "current"},
        {"clearance_buffer", rounded(a.clearance_buffer, 6)},
        {"min_alteration_deg", rounded(a.min_alteration_deg, 6)},
        {"stand_on_alteration_deg", rounded(a.stand_on_alteration_deg, 6)},
        {"hysteresis_deg", rounded(a.hysteresis_deg, 6)},
        {"route_lookahead_m", rounded(a.route_lookahead_m, 6)}}},
      {"own_ship",
       {{"name", s.own_ship.name},
        {"x_m", rounded(s.own_ship.position_m.x())},
        {"y_m", rounded(s.own_ship.position_m.y())},
        {"course_deg", rounded(s.own_ship.course_deg)},
        {"speed_mps", rounded(s.own_ship.speed_mps)},
        {"route", route_json(s.own_route_m)}}},
      {"own_model",
       {{"preset", s.own_model.preset},
        {"nomoto_gain_per_s", rounded(d.nomoto_gain_per_s, 6)},
        {"nomoto_time_constant_s", rounded(d.nomoto_time_constant_s, 6)},
        {"steering_time_constant_s", rounded(d.steering_time_constant_s, 6)},
        {"rudder_limit_deg", rounded(d.rudder_limit_deg, 6)},
        {"rudder_rate_limit_dps", std::isfinite(d.rudder_rate_limit_dps)
                                      ? ordered_json(rounded(d.rudder_rate_limit_dps, 6))
                                      : ordered_json(nullptr)},
        {"kp", rounded(s.own_model.autopilot.kp, 6)},
        {"ki", rounded(s.own_model.autopilot.ki, 6)},
        {"kd", rounded(s.own_model.autopilot.kd, 6)}}},
      {"targets", targets},
      {"overrides", s.overrides},
      {"colreg", colreg_parameters_json(s.colreg)},
  };
}

// The encounter type held at instant k ("none" for a run without a COLREG record).
std::string_view held_encounter(const SimResult& r, std::size_t target, std::size_t k) {
  if (target >= r.colreg.targets.size() || k >= r.colreg.targets[target].held.size()) return "none";
  return encounter_name(r.colreg.targets[target].held[k]);
}

ordered_json keyframes(const SimResult& r) {
  ordered_json out = ordered_json::array();
  for (const KeyFrame& k : r.keyframes) {
    out.push_back(
        {{"label", std::string(1, k.label)}, {"t_s", rounded(k.t_s)}, {"reason", k.reason}});
  }
  return out;
}

}  // namespace

std::string trajectory_csv(const SimResult& r) {
  const Scenario& s = r.scenario;
  std::string out =
      "t_s,x_m,y_m,course_deg,yaw_rate_dps,rudder_deg,rudder_demand_deg,"
      "course_demand_deg,acting,no_admissible,cross_track_m,course_rule";
  std::vector<std::string> names;
  for (const TargetSpec& t : s.targets) names.push_back(t.name);
  for (const std::string& c : unique_column_stems(names)) {
    for (const char* field : {"_x_m", "_y_m", "_course_deg", "_range_m", "_bearing_deg", "_tcpa_s",
                              "_dcpa_m", "_conflict", "_encounter"}) {
      out += "," + c + field;
    }
  }
  out += "\n";
  const auto every =
      static_cast<std::size_t>(std::lround(s.output_interval_s / s.control_period_s));
  // Every field is formatted straight into one buffer: a 75-minute run has 4500 rows of up to
  // 40 numbers, and a string per number cost more than the formatting.
  out.reserve(out.size() + (r.instants.size() / every + 1) * (90 + 90 * s.targets.size()));
  fmt::memory_buffer buf;
  const auto put = [&buf](double x, int decimals) {
    buf.push_back(',');
    append_fixed(buf, x, decimals);
  };
  const auto put_text = [&buf](std::string_view text) {
    buf.push_back(',');
    buf.append(text);
  };
  for (std::size_t k = 0; k < r.instants.size(); k += every) {
    const Instant& in = r.instants[k];
    const Decision& d = in.decision;
    buf.clear();
    append_fixed(buf, in.t_s, 2);
    put(in.own.x_m, 3);
    put(in.own.y_m, 3);
    put(in.own.course_deg, 4);
    put(in.own.yaw_rate_dps, 4);
    put(in.own.rudder_deg, 4);
    put(in.demanded_rudder_deg, 4);
    put(d.demanded_course_deg, 4);
    put_text(d.acting ? "1" : "0");
    put_text(d.admissible_empty ? "1" : "0");
    put(in.cross_track_m, 3);
    put_text(binding_rule_name(d.rule));
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
      const TargetAssessment& a = d.targets[i];
      put(in.targets[i].position_m.x(), 3);
      put(in.targets[i].position_m.y(), 3);
      put(in.targets[i].course_deg, 4);
      put(a.range_m, 3);
      put(a.bearing_deg, 4);
      if (a.cpa.defined) {
        put(a.cpa.tcpa_s, 3);
      } else {
        buf.push_back(',');
      }
      put(a.cpa.dcpa_m, 3);
      put_text(a.conflict ? "1" : "0");
      put_text(held_encounter(r, i, k));
    }
    buf.push_back('\n');
    out.append(buf.data(), buf.size());
  }
  return out;
}

std::string events_json(const SimResult& r) {
  ordered_json events = ordered_json::array();
  for (const Event& e : r.events) {
    ordered_json j{{"t_s", rounded(e.t_s)}, {"kind", event_kind_name(e.kind)}};
    if (e.target) j["target"] = r.scenario.targets[*e.target].name;
    switch (e.kind) {
      case EventKind::ManoeuvreStart:
      case EventKind::ActionFor:
        j["demanded_course_deg"] = rounded(e.value);
        break;
      case EventKind::ManoeuvreEnd:
        j["course_deg"] = rounded(e.value);
        break;
      case EventKind::Cpa:
        j["range_m"] = rounded(e.value);
        break;
      case EventKind::EncounterFixed:
      case EventKind::EncounterPassed:
        j["encounter"] = encounter_name(e.encounter);
        j["range_m"] = rounded(e.value);
        break;
      default:
        break;
    }
    events.push_back(std::move(j));
  }
  ordered_json manoeuvres = ordered_json::array();
  for (const ManoeuvreEpisode& m : r.manoeuvres) {
    ordered_json causes = ordered_json::array();
    for (std::size_t i : m.causes) causes.push_back(r.scenario.targets[i].name);
    manoeuvres.push_back({{"start_s", rounded(m.start_s)},
                          {"end_s", rounded(m.end_s)},
                          {"turn", m.turn > 0 ? "starboard" : "port"},
                          {"course_start_deg", rounded(m.course_start_deg)},
                          {"course_end_deg", rounded(m.course_end_deg)},
                          {"for", causes}});
  }
  const ordered_json doc{{"scenario", r.scenario.name},
                         {"seed", r.scenario.seed},
                         {"events", events},
                         {"manoeuvres", manoeuvres},
                         {"keyframes", keyframes(r)}};
  return doc.dump(2) + "\n";
}

std::string summary_json(const SimResult& r, std::string_view tool_version) {
  const Scenario& s = r.scenario;
  ordered_json targets = ordered_json::array();
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const TargetOutcome& o = r.outcomes[i];
    ordered_json spans = ordered_json::array();
    for (const ViolationSpan& v : o.violations) {
      spans.push_back({{"start_s", rounded(v.start_s, 2)},
                       {"end_s", rounded(v.end_s, 2)},
                       {"min_distance_m", rounded(v.min_distance_m)}});
    }
    targets.push_back({{"name", s.targets[i].name},
                       {"kind", s.targets[i].is_static ? "static" : "ship"},
                       {"min_distance_m", rounded(o.min_distance_m)},
                       {"t_min_distance_s", rounded(o.t_min_distance_s)},
                       {"radius_m", rounded(o.radius_m)},
                       {"closest_ratio", rounded(o.closest_ratio, 4)},
                       {"violated", o.violated},
                       {"violations", spans},
                       {"cpa_time_s", optional_number(o.cpa_time_s)},
                       {"cpa_distance_m", optional_number(o.cpa_distance_m)},
                       {"first_action_s", optional_number(o.first_action_s)}});
    add_colreg_json(targets.back(), r, i);
  }
  const Verdict& v = r.verdict;
  ordered_json failure = nullptr;
  if (v.numerical_failure) {
    failure = {{"t_s", rounded(v.numerical_failure->t_s)}, {"what", v.numerical_failure->what}};
  }
  const ordered_json doc{
      {"scenario", s.name},
      {"title", s.title},
      {"seed", s.seed},
      {"tool", {{"name", "vochart"}, {"version", std::string(tool_version)}}},
      {"verdict", verdict_status_name(v.status)},
      {"numerical_failure", failure},
      {"end_s", rounded(r.end_s())},
      {"tightest_target",
       v.tightest ? ordered_json(s.targets[*v.tightest].name) : ordered_json(nullptr)},
      {"targets", targets},
      {"manoeuvres", r.manoeuvres.size()},
      {"no_admissible_s", rounded(v.no_admissible_s, 1)},
      {"route",
       {{"max_cross_track_m", rounded(r.route.max_cross_track_m)},
        {"final_cross_track_m", rounded(r.route.final_cross_track_m)},
        {"max_course_deviation_deg", rounded(r.route.max_course_deviation_deg)}}},
      {"colreg",
       {{"checks", r.colreg.checks()},
        {"failed", r.colreg.failures()},
        {"verdict", r.colreg.checks() == 0     ? "none"
                    : r.colreg.failures() == 0 ? "pass"
                                               : "fail"}}},
      {"keyframes", keyframes(r)},
      {"parameters", scenario_parameters(s)},
  };
  return doc.dump(2) + "\n";
}

std::string parameters_json(const Scenario& scenario) {
  return scenario_parameters(scenario).dump(2);
}

}  // namespace vochart::io
