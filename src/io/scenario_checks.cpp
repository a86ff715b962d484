#include "scenario_checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <optional>

#include "vochart/io/limits.hpp"
#include "vochart/model/loop_stability.hpp"

namespace vochart::io {

namespace {

// A key that may carry the blame for a failure.
struct Culprit {
  const YamlReader& reader;
  const char* key;
};

// Fails at the first culprit present in the file; with none present, at the last one's mapping.
[[noreturn]] void fail_first(std::initializer_list<Culprit> culprits, const std::string& message) {
  for (const Culprit& c : culprits) {
    if (c.reader.has(c.key)) c.reader.fail_at(c.reader.node()[c.key], c.key, message);
  }
  const Culprit& last = *(culprits.end() - 1);
  last.reader.fail_at(last.reader.node(), last.key, message);
}

std::string limit_text(const char* name, double value, const char* unit) {
  return fmt::format("over the limit {} = {:g}{}{} (README \"Limits\")", name, value,
                     *unit ? " " : "", unit);
}

// Fails at `key` when |value| exceeds the limit.
void require_at_most(const YamlReader& r, const char* key, double value, double limit,
                     const char* name, const char* unit) {
  if (std::abs(value) <= limit) return;
  // Six digits may round a value just over the limit to the limit ("1e+06 is over 1e+06"): then
  // all the digits it takes to tell them apart.
  std::string shown = fmt::format("{:g}", value);
  if (shown == fmt::format("{:g}", std::copysign(limit, value))) shown = fmt::format("{}", value);
  const std::string message =
      fmt::format("{}{}{} is {}", shown, *unit ? " " : "", unit, limit_text(name, limit, unit));
  fail_first({{r, key}}, message);
}

// The whole number k ≥ 1 with value = k·unit (to 1e-9 relative), if there is one.
std::optional<double> whole_ratio(double value, double unit) {
  const double ratio = value / unit;
  const double k = std::round(ratio);
  if (!(k >= 1.0) || std::abs(ratio - k) > 1e-9 * ratio) return std::nullopt;
  return k;
}

}  // namespace

void check_timing(const YamlReader& root, const Scenario& s) {
  require_at_most(root, "duration_s", s.duration_s, kMaxDurationS, "kMaxDurationS", "s");
  const double steps = s.duration_s / s.step_s;
  if (!(steps <= kMaxIntegrationSteps)) {
    fail_first({{root, "integration_step_s"}, {root, "duration_s"}},
               fmt::format("duration_s / integration_step_s is {:g} RK4 steps, {}", steps,
                           limit_text("kMaxIntegrationSteps", kMaxIntegrationSteps, "steps")));
  }
  const std::optional<double> substeps = whole_ratio(s.control_period_s, s.step_s);
  if (!substeps) {
    fail_first({{root, "control_period_s"}, {root, "integration_step_s"}},
               fmt::format("control_period_s ({:g} s) must be a whole multiple (1, 2, 3, …) of "
                           "integration_step_s ({:g} s)",
                           s.control_period_s, s.step_s));
  }
  if (*substeps > kMaxStepsPerControlPeriod) {
    fail_first(
        {{root, "control_period_s"}, {root, "integration_step_s"}},
        fmt::format("control_period_s / integration_step_s is {:g} RK4 steps per control "
                    "period, {}",
                    *substeps,
                    limit_text("kMaxStepsPerControlPeriod", kMaxStepsPerControlPeriod, "steps")));
  }
  if (!whole_ratio(s.output_interval_s, s.control_period_s)) {
    fail_first({{root, "output_interval_s"}, {root, "control_period_s"}},
               fmt::format("output_interval_s ({:g} s) must be a whole multiple (1, 2, 3, …) of "
                           "control_period_s ({:g} s)",
                           s.output_interval_s, s.control_period_s));
  }
  if (s.control_period_s > s.duration_s * (1.0 + 1e-9)) {
    fail_first({{root, "duration_s"}, {root, "control_period_s"}},
               fmt::format("a run of {:g} s is shorter than one control period ({:g} s): it needs "
                           "at least two control instants",
                           s.duration_s, s.control_period_s));
  }
  const double instants = s.duration_s / s.control_period_s;
  if (!(instants <= kMaxControlInstants)) {
    fail_first({{root, "control_period_s"}, {root, "duration_s"}},
               fmt::format("duration_s / control_period_s is {:g} control instants, {}", instants,
                           limit_text("kMaxControlInstants", kMaxControlInstants, "instants")));
  }
  require_at_most(root, "episode_gap_s", s.episode_gap_s, kMaxDurationS, "kMaxDurationS", "s");
}

void check_ship(const YamlReader& ship, const ShipSpec& spec) {
  const char* x_key = ship.has("x_nm") ? "x_nm" : "x_m";
  const char* y_key = ship.has("y_nm") ? "y_nm" : "y_m";
  require_at_most(ship, x_key, spec.position_m.x(), kMaxCoordinateM, "kMaxCoordinateM", "m");
  require_at_most(ship, y_key, spec.position_m.y(), kMaxCoordinateM, "kMaxCoordinateM", "m");
  require_at_most(ship, "course_deg", spec.course_deg, kMaxCourseDeg, "kMaxCourseDeg", "deg");
  require_at_most(ship, ship.has("speed_kn") ? "speed_kn" : "speed_mps", spec.speed_mps,
                  kMaxSpeedMps, "kMaxSpeedMps", "m/s");
}

void check_target_count(const YamlReader& root, std::size_t count) {
  if (count <= kMaxTargets) return;
  root.fail_at(root.node()["targets"], "targets",
               fmt::format("{} targets, {}", count,
                           limit_text("kMaxTargets", static_cast<double>(kMaxTargets), "targets")));
}

void check_work(const YamlReader& root, const Scenario& s) {
  const double ship_steps = static_cast<double>(s.targets.size() + 1) * (s.duration_s / s.step_s);
  if (ship_steps <= kMaxShipSteps) return;
  fail_first({{root, "targets"}, {root, "duration_s"}},
             fmt::format("{} ships for {:g} RK4 steps are {:g} ship-steps, {}",
                         s.targets.size() + 1, s.duration_s / s.step_s, ship_steps,
                         limit_text("kMaxShipSteps", kMaxShipSteps, "ship-steps")));
}

void check_radius(const YamlReader& r, const char* key, double radius_m) {
  require_at_most(r, key, radius_m, kMaxRadiusM, "kMaxRadiusM", "m");
}

void check_noise(const YamlReader& noise, const CourseNoise& n) {
  noise.require(std::abs(n.mean_deg) <= 180.0, "course_mean_deg", "must lie within ±180°");
  noise.require(n.stddev_deg <= 180.0, "course_std_deg", "must be at most 180°");
}

void check_avoidance(const YamlReader& avoidance, const AvoidanceSettings& a) {
  if (a.action_range_m) {
    require_at_most(avoidance, "action_range_m", *a.action_range_m, kMaxActionRangeM,
                    "kMaxActionRangeM", "m");
  }
  if (a.tcpa_horizon_s) {
    require_at_most(avoidance, "tcpa_horizon_s", *a.tcpa_horizon_s, kMaxDurationS, "kMaxDurationS",
                    "s");
  }
  avoidance.require(a.action_tolerance_deg <= 180.0, "action_tolerance_deg",
                    "must be at most 180°");
  require_at_most(avoidance, "route_lookahead_m", a.route_lookahead_m, kMaxActionRangeM,
                  "kMaxActionRangeM", "m");
}

void check_waypoint(const YamlReader& waypoint, const Eigen::Vector2d& position_m) {
  if (waypoint.node().IsSequence()) {  // a pair [x_m, y_m]: blame the element
    const std::vector<YamlReader> xy = waypoint.elements();
    require_at_most(xy[0], "", position_m.x(), kMaxCoordinateM, "kMaxCoordinateM", "m");
    require_at_most(xy[1], "", position_m.y(), kMaxCoordinateM, "kMaxCoordinateM", "m");
    return;
  }
  require_at_most(waypoint, waypoint.has("x_nm") ? "x_nm" : "x_m", position_m.x(), kMaxCoordinateM,
                  "kMaxCoordinateM", "m");
  require_at_most(waypoint, waypoint.has("y_nm") ? "y_nm" : "y_m", position_m.y(), kMaxCoordinateM,
                  "kMaxCoordinateM", "m");
}

void check_model(const YamlReader& root, const YamlReader& own, const Scenario& s) {
  const YamlReader m = own.child("model");
  const ShipDynamics& d = s.own_model.dynamics;
  const AutopilotGains& g = s.own_model.autopilot;
  if (m.node().IsDefined() && m.node().IsMap()) {
    m.require(d.nomoto_gain_per_s > 0.0, "nomoto_gain_per_s", "must be positive");
    require_at_most(m, "nomoto_gain_per_s", d.nomoto_gain_per_s, kMaxNomotoGainPerS,
                    "kMaxNomotoGainPerS", "1/s");
    require_at_most(m, "nomoto_time_constant_s", d.nomoto_time_constant_s, kMaxTimeConstantS,
                    "kMaxTimeConstantS", "s");
    require_at_most(m, "steering_time_constant_s", d.steering_time_constant_s, kMaxTimeConstantS,
                    "kMaxTimeConstantS", "s");
    m.require(d.rudder_limit_deg <= 90.0, "rudder_limit_deg", "must be at most 90°");
    if (std::isfinite(d.rudder_rate_limit_dps)) {
      require_at_most(m, "rudder_rate_limit_dps", d.rudder_rate_limit_dps, kMaxRudderRateDps,
                      "kMaxRudderRateDps", "deg/s");
    }
    for (const char* key : {"kp", "ki", "kd"}) {
      const double gain = key[1] == 'p' ? g.kp : key[1] == 'i' ? g.ki : g.kd;
      require_at_most(m, key, gain, kMaxAutopilotGain, "kMaxAutopilotGain", "deg/deg");
    }
  }
  const double lag_radius = rk4_lag_spectral_radius(d, s.step_s);
  if (!(lag_radius < 1.0)) {
    fail_first(
        {{m, "nomoto_time_constant_s"},
         {m, "steering_time_constant_s"},
         {root, "integration_step_s"},
         {own, "model"}},
        fmt::format("RK4 at integration_step_s = {:g} s diverges for the own ship's lags "
                    "(T = {:g} s, τ = {:g} s; step spectral radius {:.3g} ≥ 1): the step "
                    "must be below about 2.78·min(T, τ) = {:.3g} s",
                    s.step_s, d.nomoto_time_constant_s, d.steering_time_constant_s, lag_radius,
                    2.78 * std::min(d.nomoto_time_constant_s, d.steering_time_constant_s)));
  }
  const int substeps = static_cast<int>(std::lround(s.control_period_s / s.step_s));
  const double loop_radius = closed_loop_spectral_radius(s.own_model, s.step_s, substeps);
  if (loop_radius < 1.0) return;
  const int stable = largest_stable_steps_per_control(s.own_model, s.step_s, substeps - 1);
  std::string hint;
  if (stable > 0) {
    hint = fmt::format("with this model it is stable for control_period_s up to {:g} s",
                       stable * s.step_s);
  } else {
    // Unstable at every shorter period: a longer one may hold (the search is bounded).
    const int longest =
        static_cast<int>(std::min(kMaxStepsPerControlPeriod, 100.0 * substeps + 1000.0));
    const int above = smallest_stable_steps_above(s.own_model, s.step_s, substeps, longest);
    hint = above > 0 ? fmt::format(
                           "no shorter control period is stable with this integration step; "
                           "the shortest longer one that is: control_period_s = {:g} s",
                           above * s.step_s)
                     : fmt::format(
                           "no control period up to {:g} s is stable with this integration "
                           "step",
                           longest * s.step_s);
  }
  fail_first({{root, "control_period_s"}, {own, "model"}, {root, "integration_step_s"}},
             fmt::format("the autopilot diverges at control_period_s = {:g} s (model {}: K = {:g} "
                         "1/s, T = {:g} s, τ = {:g} s, KP/KI/KD = {:g}/{:g}/{:g}; closed-loop "
                         "spectral radius {:.3g} ≥ 1); {}",
                         s.control_period_s, s.own_model.preset, d.nomoto_gain_per_s,
                         d.nomoto_time_constant_s, d.steering_time_constant_s, g.kp, g.ki, g.kd,
                         loop_radius, hint));
}

void check_origin(const YamlReader& origin, const GeoOrigin& o) {
  origin.require(std::abs(o.latitude_deg) < 85.0, "latitude_deg", "must lie within ±85°");
  origin.require(std::abs(o.longitude_deg) <= 180.0, "longitude_deg", "must lie within ±180°");
}

void check_view(const YamlReader& view, const ViewSettings& v) {
  require_at_most(view, "center_x_m", v.center_x_m, kMaxCoordinateM, "kMaxCoordinateM", "m");
  require_at_most(view, "center_y_m", v.center_y_m, kMaxCoordinateM, "kMaxCoordinateM", "m");
  view.require(v.width_m >= kMinViewWidthM, "width_m",
               fmt::format("must be at least {:g} m (kMinViewWidthM)", kMinViewWidthM));
  require_at_most(view, "width_m", v.width_m, kMaxViewWidthM, "kMaxViewWidthM", "m");
}

}  // namespace vochart::io
