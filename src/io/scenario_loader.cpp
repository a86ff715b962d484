#include "vochart/io/scenario_loader.hpp"

#include <algorithm>
#include <set>

#include "colreg_block.hpp"
#include "overrides_apply.hpp"
#include "scenario_checks.hpp"
#include "scenario_file.hpp"
#include "vochart/avoidance/policy.hpp"
#include "vochart/core/units.hpp"
#include "vochart/io/limits.hpp"
#include "yaml_reader.hpp"

namespace vochart::io {

namespace {

void read_position(const YamlReader& r, ShipSpec& ship) {
  ship.position_m = {r.one_of("x_m", "x_nm", kMetresPerNauticalMile),
                     r.one_of("y_m", "y_nm", kMetresPerNauticalMile)};
}

double read_speed(const YamlReader& r) {
  const double speed = r.one_of("speed_mps", "speed_kn", kMpsPerKnot);
  r.require(speed >= 0.0, r.has("speed_mps") ? "speed_mps" : "speed_kn",
            "speed must not be negative");
  return speed;
}

ShipModel read_model(const YamlReader& ship) {
  if (!ship.has("model")) return *find_ship_model("tian2015");
  const YamlReader m = ship.child("model");
  auto preset = [&](const std::string& name, const YAML::Node& at) {
    const auto found = find_ship_model(name);
    if (!found) {
      std::string names;
      for (const auto& n : ship_model_names()) names += (names.empty() ? "" : ", ") + n;
      m.fail_at(at, "", "unknown ship model preset '" + name + "' (known: " + names + ")");
    }
    return *found;
  };
  if (m.node().IsScalar()) return preset(m.node().Scalar(), m.node());
  m.expect_map({"preset", "nomoto_gain_per_s", "nomoto_time_constant_s", "steering_time_constant_s",
                "rudder_limit_deg", "rudder_rate_limit_dps", "kp", "ki", "kd"});
  ShipModel model = preset(m.text_or("preset", "tian2015"), m.node()["preset"]);
  ShipDynamics& d = model.dynamics;
  d.nomoto_gain_per_s = m.number_or("nomoto_gain_per_s", d.nomoto_gain_per_s);
  d.nomoto_time_constant_s = m.number_or("nomoto_time_constant_s", d.nomoto_time_constant_s);
  d.steering_time_constant_s = m.number_or("steering_time_constant_s", d.steering_time_constant_s);
  d.rudder_limit_deg = m.number_or("rudder_limit_deg", d.rudder_limit_deg);
  d.rudder_rate_limit_dps = m.number_or("rudder_rate_limit_dps", d.rudder_rate_limit_dps);
  model.autopilot.kp = m.number_or("kp", model.autopilot.kp);
  model.autopilot.ki = m.number_or("ki", model.autopilot.ki);
  model.autopilot.kd = m.number_or("kd", model.autopilot.kd);
  m.require(d.nomoto_time_constant_s > 0.0, "nomoto_time_constant_s", "must be positive");
  m.require(d.steering_time_constant_s > 0.0, "steering_time_constant_s", "must be positive");
  m.require(d.rudder_limit_deg > 0.0, "rudder_limit_deg", "must be positive");
  m.require(d.rudder_rate_limit_dps > 0.0, "rudder_rate_limit_dps", "must be positive");
  const std::size_t overrides = m.node().size() - (m.has("preset") ? 1 : 0);
  if (overrides > 0) model.preset += " (modified)";
  return model;
}

ShipSpec read_own_ship(const YamlReader& r) {
  r.expect_map({"name", "x_m", "x_nm", "y_m", "y_nm", "course_deg", "speed_mps", "speed_kn",
                "model", "route"});
  ShipSpec ship;
  ship.name = r.has("name") ? r.name("name") : "OS";
  read_position(r, ship);
  ship.course_deg = r.number("course_deg");
  ship.speed_mps = read_speed(r);
  check_ship(r, ship);
  return ship;
}

// One waypoint written as a pair [x_m, y_m], the short form that fits on a command line
// (`--set own_ship.route=[[0,0],[0,5000]]`).
Eigen::Vector2d read_waypoint_pair(const YamlReader& w) {
  const std::vector<YamlReader> xy = w.elements();
  if (xy.size() != 2) {
    w.fail("a waypoint is {x_m|x_nm, y_m|y_nm} or a pair [x_m, y_m], found a list of " +
           std::to_string(xy.size()) + (xy.size() == 1 ? " element" : " elements"));
  }
  return {xy[0].number(), xy[1].number()};
}

// `own_ship.route`: waypoints after the start position, each {x_m|x_nm, y_m|y_nm} or [x_m, y_m].
std::vector<Eigen::Vector2d> read_route(const YamlReader& own) {
  std::vector<Eigen::Vector2d> route;
  const std::vector<YamlReader> waypoints = own.sequence("route");
  own.require(waypoints.size() <= kMaxWaypoints, "route",
              std::to_string(waypoints.size()) + " waypoints, over the limit kMaxWaypoints = " +
                  std::to_string(kMaxWaypoints) + " (README \"Limits\")");
  for (const YamlReader& w : waypoints) {
    if (w.node().IsSequence()) {
      route.push_back(read_waypoint_pair(w));
      check_waypoint(w, route.back());
      continue;
    }
    w.expect_map({"x_m", "x_nm", "y_m", "y_nm"});
    route.emplace_back(w.one_of("x_m", "x_nm", kMetresPerNauticalMile),
                       w.one_of("y_m", "y_nm", kMetresPerNauticalMile));
    check_waypoint(w, route.back());
  }
  return route;
}

TargetSpec read_target(const YamlReader& r, double default_radius_m) {
  r.expect_map({"name", "kind", "x_m", "x_nm", "y_m", "y_nm", "course_deg", "speed_mps", "speed_kn",
                "radius_m"});
  TargetSpec t;
  t.name = r.name("name");
  const std::string kind = r.text_or("kind", "ship");
  r.require(kind == "ship" || kind == "static", "kind",
            "expected 'ship' or 'static', found '" + kind + "'");
  t.is_static = kind == "static";
  read_position(r, t);
  if (t.is_static) {
    t.course_deg = r.number_or("course_deg", 0.0);
    t.speed_mps = (r.has("speed_mps") || r.has("speed_kn")) ? read_speed(r) : 0.0;
    r.require(t.speed_mps == 0.0, r.has("speed_mps") ? "speed_mps" : "speed_kn",
              "a static target has speed 0");
  } else {
    t.course_deg = r.number("course_deg");
    t.speed_mps = read_speed(r);
  }
  t.radius_m = r.number_or("radius_m", default_radius_m);
  r.require(t.radius_m > 0.0, "radius_m", "radius must be greater than 0");
  check_ship(r, t);
  check_radius(r, "radius_m", t.radius_m);
  return t;
}

void read_avoidance(const YamlReader& r, AvoidanceSettings& a) {
  if (!r.node().IsDefined() || r.node().IsNull()) return;
  r.expect_map({"policy", "margin_deg", "action_range_m", "tcpa_horizon_s", "action_tolerance_deg",
                "reference_course", "clearance_buffer", "min_alteration_deg",
                "stand_on_alteration_deg", "hysteresis_deg", "route_lookahead_m"});
  const std::string policy = r.text_or("policy", std::string(policy_name(a.policy)));
  const std::optional<PolicyKind> kind = find_policy(policy);
  std::string known;
  for (const std::string& name : policy_names()) known += (known.empty() ? "" : ", ") + name;
  r.require(kind.has_value(), "policy", "unknown policy '" + policy + "' (known: " + known + ")");
  a.policy = *kind;
  a.margin_deg = r.number_or("margin_deg", a.margin_deg);
  r.require(a.margin_deg > 0.0 && a.margin_deg < 90.0, "margin_deg",
            "must be greater than 0 and below 90 (with 0 no course is ever admissible)");
  a.action_range_m = r.optional_number("action_range_m");
  r.require(!a.action_range_m || *a.action_range_m > 0.0, "action_range_m", "must be positive");
  a.tcpa_horizon_s = r.optional_number("tcpa_horizon_s");
  r.require(!a.tcpa_horizon_s || *a.tcpa_horizon_s > 0.0, "tcpa_horizon_s", "must be positive");
  a.action_tolerance_deg = r.number_or("action_tolerance_deg", a.action_tolerance_deg);
  const std::string reference = r.text_or("reference_course", "set");
  r.require(reference == "set" || reference == "current", "reference_course",
            "expected 'set' (the autopilot's set course) or 'current' (the heading), found '" +
                reference + "'");
  a.reference = reference == "set" ? AvoidanceSettings::Reference::SetCourse
                                   : AvoidanceSettings::Reference::Current;
  r.require(a.action_tolerance_deg >= 0.0, "action_tolerance_deg", "must not be negative");
  a.clearance_buffer = r.number_or("clearance_buffer", a.clearance_buffer);
  r.require(a.clearance_buffer >= 0.0 && a.clearance_buffer <= 10.0, "clearance_buffer",
            "must lie in [0, 10] (the policy plans with R·(1 + buffer))");
  a.min_alteration_deg = r.number_or("min_alteration_deg", a.min_alteration_deg);
  r.require(a.min_alteration_deg >= 0.0 && a.min_alteration_deg <= 90.0, "min_alteration_deg",
            "must lie in [0, 90] degrees");
  a.stand_on_alteration_deg = r.number_or("stand_on_alteration_deg", a.stand_on_alteration_deg);
  r.require(a.stand_on_alteration_deg >= 0.0 && a.stand_on_alteration_deg <= 180.0,
            "stand_on_alteration_deg", "must lie in [0, 180] degrees");
  a.hysteresis_deg = r.number_or("hysteresis_deg", a.hysteresis_deg);
  r.require(a.hysteresis_deg >= 0.0 && a.hysteresis_deg <= 45.0, "hysteresis_deg",
            "must lie in [0, 45] degrees");
  a.route_lookahead_m = r.number_or("route_lookahead_m", a.route_lookahead_m);
  r.require(a.route_lookahead_m > 0.0, "route_lookahead_m", "must be positive");
  check_avoidance(r, a);
}

void read_timing(const YamlReader& r, Scenario& s) {
  s.duration_s = r.number_or("duration_s", s.duration_s);
  r.require(s.duration_s > 0.0, "duration_s", "must be positive");
  s.step_s = r.number_or("integration_step_s", s.step_s);
  r.require(s.step_s > 0.0, "integration_step_s", "must be positive");
  s.control_period_s = r.number_or("control_period_s", s.control_period_s);
  r.require(s.control_period_s > 0.0, "control_period_s", "must be positive");
  s.output_interval_s = r.number_or("output_interval_s", s.output_interval_s);
  r.require(s.output_interval_s > 0.0, "output_interval_s", "must be positive");
  s.episode_gap_s = r.number_or("episode_gap_s", s.episode_gap_s);
  r.require(s.episode_gap_s >= 0.0, "episode_gap_s", "must not be negative");
  check_timing(r, s);
}

Scenario read_scenario(YAML::Node root, const std::string& file_label,
                       const std::vector<SetOverride>& overrides) {
  if (!root.IsDefined() || root.IsNull())
    throw ScenarioError(file_label, 0, 0, "", "the file is empty");
  try {
    apply_overrides(root, overrides);
  } catch (const InputError& e) {
    throw InputError(file_label + ": " + e.what());
  }
  const YamlReader r(root, file_label, "", &overrides);
  r.expect_map({"name", "title", "description", "source", "seed", "duration_s",
                "integration_step_s", "control_period_s", "output_interval_s", "episode_gap_s",
                "safety_radius_m", "noise", "avoidance", "colreg", "own_ship", "targets",
                "keyframes_s", "origin", "view"});
  Scenario s;
  for (const SetOverride& o : overrides) s.overrides.push_back(o.text());
  s.name = r.name("name");
  s.title = r.text_or("title", s.name);
  s.description = r.text_or("description", "");
  s.source = r.text_or("source", "");
  s.seed = r.whole_or("seed", s.seed);
  read_timing(r, s);

  const double radius = r.number_or("safety_radius_m", 500.0);
  r.require(radius > 0.0, "safety_radius_m", "radius must be greater than 0");
  check_radius(r, "safety_radius_m", radius);
  if (r.has("noise")) {
    const YamlReader n = r.child("noise");
    n.expect_map({"course_mean_deg", "course_std_deg"});
    s.noise.mean_deg = n.number_or("course_mean_deg", s.noise.mean_deg);
    s.noise.stddev_deg = n.number_or("course_std_deg", s.noise.stddev_deg);
    n.require(s.noise.stddev_deg >= 0.0, "course_std_deg", "must not be negative");
    check_noise(n, s.noise);
  }
  read_avoidance(r.child("avoidance"), s.avoidance);
  read_colreg(r.child("colreg"), s.colreg);

  if (!r.has("own_ship")) r.fail_at(root, "own_ship", "missing required section");
  const YamlReader own = r.child("own_ship");
  s.own_ship = read_own_ship(own);
  s.own_route_m = read_route(own);
  s.own_model = read_model(own);
  check_model(r, own, s);

  std::set<std::string> names{s.own_ship.name};
  const std::vector<YamlReader> targets = r.sequence("targets");
  check_target_count(r, targets.size());
  for (const YamlReader& t : targets) {
    s.targets.push_back(read_target(t, radius));
    if (!names.insert(s.targets.back().name).second) {
      t.fail_at(t.node()["name"], "name", "duplicate ship name '" + s.targets.back().name + "'");
    }
  }
  check_work(r, s);
  s.keyframe_times_s = r.numbers("keyframes_s");
  for (double t : s.keyframe_times_s) {
    r.require(t >= 0.0 && t <= s.duration_s, "keyframes_s",
              "key frame times must lie within the run");
  }
  r.require(std::is_sorted(s.keyframe_times_s.begin(), s.keyframe_times_s.end()), "keyframes_s",
            "key frame times must be in increasing order");
  r.require(s.keyframe_times_s.size() <= 26, "keyframes_s", "at most 26 key frames");
  if (r.has("origin")) {
    const YamlReader o = r.child("origin");
    o.expect_map({"latitude_deg", "longitude_deg"});
    s.origin = GeoOrigin{o.number("latitude_deg"), o.number("longitude_deg")};
    check_origin(o, *s.origin);
  }
  if (r.has("view")) {
    const YamlReader v = r.child("view");
    v.expect_map({"center_x_m", "center_y_m", "width_m"});
    s.view = ViewSettings{v.number("center_x_m"), v.number("center_y_m"), v.number("width_m")};
    check_view(v, *s.view);
  }
  return s;
}

}  // namespace

Scenario load_scenario_text(std::string_view text, const std::string& file_label,
                            const std::vector<SetOverride>& overrides) {
  // Bounded before parsing: text from memory (embedded, fuzzed) has no file size to check.
  if (text.size() > kMaxScenarioFileBytes) check_scenario_text(text, file_label);
  Scenario s;
  try {
    s = read_scenario(load_one_document(text, file_label), file_label, overrides);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file_label, e.mark.line + 1, e.mark.column + 1, "",
                        "YAML syntax: " + e.msg);
  } catch (const YAML::Exception& e) {
    // Whatever yaml-cpp still throws (a conversion the reader did not foresee) stays located.
    const bool known = !e.mark.is_null();
    throw ScenarioError(file_label, known ? e.mark.line + 1 : 0, known ? e.mark.column + 1 : 0, "",
                        "cannot read: " + e.msg);
  }
  // Keys and values were checked on the way with their key paths; this finds the rest
  // (comments, unknown bytes between tokens).
  check_scenario_text(text, file_label);
  return s;
}

Scenario load_scenario_file(const std::filesystem::path& file,
                            const std::vector<SetOverride>& overrides) {
  return load_scenario_text(read_scenario_file(file), file.string(), overrides);
}

std::string read_scenario_text(const std::filesystem::path& file) {
  return read_scenario_file(file);
}

}  // namespace vochart::io
