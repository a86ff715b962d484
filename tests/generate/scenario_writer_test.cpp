#include "vochart//io/scenario_writer.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <sstream>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/io/sweep_spec.hpp"

using namespace vochart;

namespace {

// Every field the loader fills, compared exactly.
void require_same(const Scenario& a, const Scenario& b) {
  CHECK(a.name == b.name);
  CHECK(a.title == b.title);
  CHECK(a.description == b.description);
  CHECK(a.source == b.source);
  CHECK(a.seed == b.seed);
  CHECK(a.duration_s == b.duration_s);
  CHECK(a.step_s == b.step_s);
  CHECK(a.control_period_s == b.control_period_s);
  CHECK(a.output_interval_s == b.output_interval_s);
  CHECK(a.episode_gap_s == b.episode_gap_s);
  CHECK(a.own_ship.name == b.own_ship.name);
  CHECK(a.own_ship.position_m == b.own_ship.position_m);
  CHECK(a.own_ship.course_deg == b.own_ship.course_deg);
  CHECK(a.own_ship.speed_mps == b.own_ship.speed_mps);
  CHECK(a.own_model.preset == b.own_model.preset);
  CHECK(a.own_model.dynamics.nomoto_gain_per_s == b.own_model.dynamics.nomoto_gain_per_s);
  CHECK(a.own_model.dynamics.nomoto_time_constant_s == b.own_model.dynamics.nomoto_time_constant_s);
  CHECK(a.own_model.dynamics.steering_time_constant_s ==
        b.own_model.dynamics.steering_time_constant_s);
  CHECK(a.own_model.dynamics.rudder_limit_deg == b.own_model.dynamics.rudder_limit_deg);
  CHECK(a.own_model.dynamics.rudder_rate_limit_dps == b.own_model.dynamics.rudder_rate_limit_dps);
  CHECK(a.own_model.autopilot.kp == b.own_model.autopilot.kp);
  CHECK(a.own_model.autopilot.ki == b.own_model.autopilot.ki);
  CHECK(a.own_model.autopilot.kd == b.own_model.autopilot.kd);
  CHECK(a.noise.mean_deg == b.noise.mean_deg);
  CHECK(a.noise.stddev_deg == b.noise.stddev_deg);
  CHECK(a.avoidance.margin_deg == b.avoidance.margin_deg);
  CHECK(a.avoidance.action_range_m == b.avoidance.action_range_m);
  CHECK(a.avoidance.tcpa_horizon_s == b.avoidance.tcpa_horizon_s);
  CHECK(a.avoidance.action_tolerance_deg == b.avoidance.action_tolerance_deg);
  CHECK(a.avoidance.reference == b.avoidance.reference);
  CHECK(a.avoidance.policy == b.avoidance.policy);
  CHECK(a.avoidance.clearance_buffer == b.avoidance.clearance_buffer);
  CHECK(a.avoidance.min_alteration_deg == b.avoidance.min_alteration_deg);
  CHECK(a.avoidance.stand_on_alteration_deg == b.avoidance.stand_on_alteration_deg);
  CHECK(a.avoidance.hysteresis_deg == b.avoidance.hysteresis_deg);
  CHECK(a.avoidance.route_lookahead_m == b.avoidance.route_lookahead_m);
  CHECK(a.own_route_m == b.own_route_m);
  CHECK(a.colreg == b.colreg);
  REQUIRE(a.targets.size() == b.targets.size());
  for (std::size_t i = 0; i < a.targets.size(); ++i) {
    CHECK(a.targets[i].name == b.targets[i].name);
    CHECK(a.targets[i].is_static == b.targets[i].is_static);
    CHECK(a.targets[i].position_m == b.targets[i].position_m);
    CHECK(a.targets[i].course_deg == b.targets[i].course_deg);
    CHECK(a.targets[i].speed_mps == b.targets[i].speed_mps);
    CHECK(a.targets[i].radius_m == b.targets[i].radius_m);
  }
  CHECK(a.keyframe_times_s == b.keyframe_times_s);
  CHECK(a.origin.has_value() == b.origin.has_value());
  if (a.origin && b.origin) {
    CHECK(a.origin->latitude_deg == b.origin->latitude_deg);
    CHECK(a.origin->longitude_deg == b.origin->longitude_deg);
  }
  CHECK(a.view.has_value() == b.view.has_value());
  if (a.view && b.view) {
    CHECK(a.view->center_x_m == b.view->center_x_m);
    CHECK(a.view->width_m == b.view->width_m);
  }
}

}  // namespace

TEST_CASE("every generated scenario written as YAML loads back to the same scenario",
          "[generate][writer]") {
  for (const GeneratedScenario& g : test::generated_encounters()) {
    const std::string text = io::scenario_yaml(g.scenario, "a comment\nof two lines");
    INFO(text);
    CHECK(text.rfind("# a comment\n# of two lines\nname: ", 0) == 0);
    const Scenario back = io::load_scenario_text(text, g.scenario.name + ".yaml");
    require_same(g.scenario, back);
    CHECK(io::scenario_yaml(back, "a comment\nof two lines") == text);
  }
}

namespace {

// The first number in `text` with more than three digits after its decimal point, or empty.
std::string long_fraction(const std::string& text) {
  auto digit = [&](std::size_t i) { return i < text.size() && text[i] >= '0' && text[i] <= '9'; };
  for (std::size_t i = 1; i + 1 < text.size(); ++i) {
    if (text[i] != '.' || !digit(i - 1)) continue;
    std::size_t end = i + 1;
    while (digit(end)) ++end;
    if (end - i - 1 > 3) {
      std::size_t begin = i - 1;
      while (begin > 0 && digit(begin - 1)) --begin;
      return text.substr(begin, end - begin);
    }
  }
  return {};
}

}  // namespace

TEST_CASE("generated positions, courses and speeds read as the decimals they were rounded to",
          "[generate][writer]") {
  // Positions 0.1 m, courses 0.01°, speeds 1 mm/s: at most three decimals in the file, never a
  // double's binary residue such as 3981.7000000000003 or 246.14000000000001.
  CHECK(long_fraction("x_m: -3981.7000000000003\n") == "3981.7000000000003");
  CHECK(long_fraction("speed_mps: 5.244\nradius_m: 500\n").empty());
  std::size_t files = 0;
  for (const GeneratedScenario& g : test::generated_encounters()) {
    std::string body;  // the YAML without its comments, whose text may quote other numbers
    std::istringstream lines(io::scenario_yaml(g.scenario));
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind('#', 0) != 0 && line.find("description:") == std::string::npos)
        body += line + "\n";
    }
    INFO(body);
    CHECK(long_fraction(body).empty());
    ++files;
  }
  CHECK(files >= 10);
}

TEST_CASE("every shipped scenario survives writing and loading unchanged", "[generate][writer]") {
  std::size_t files = 0;
  for (const std::filesystem::path& file : test::shipped_scenario_files()) {
    const Scenario s = io::load_scenario_file(file);
    INFO(file);
    require_same(s, io::load_scenario_text(io::scenario_yaml(s), "back.yaml"));
    ++files;
  }
  CHECK(files >= 24);
}

TEST_CASE("odd names, modified models and every optional block survive a round trip",
          "[generate][writer]") {
  Scenario s = io::load_scenario_text(R"(name: odd
title: "quote \" backslash \\ tab\t line\nbreak ünïcode"
seed: 12345678901234
avoidance: {action_range_m: 2500.5, tcpa_horizon_s: 300, reference_course: current,
            policy: colreg, clearance_buffer: 0.35, hysteresis_deg: 2.5, route_lookahead_m: 900}
colreg: {head_on_sector_deg: 12.5, risk_range_m: 0}
own_ship:
  x_m: -1e-7
  y_m: 1e6
  course_deg: 359.99
  speed_mps: 0.1
  model: {preset: tian2015, kp: 2.1, rudder_rate_limit_dps: 4}
  route: [{x_m: 100, y_m: 0.25}, {x_nm: 1.5, y_nm: -2}]
targets:
  - {name: "A: b", x_m: 1, y_m: 2, course_deg: 3, speed_mps: 4, radius_m: 0.3}
  - {name: ST, kind: static, x_m: 5, y_m: 6, course_deg: 7}
keyframes_s: [0, 0.1, 1000]
origin: {latitude_deg: -33.3, longitude_deg: 151.2}
view: {center_x_m: 1, center_y_m: 2, width_m: 30.5}
)",
                                      "odd.yaml");
  require_same(s, io::load_scenario_text(io::scenario_yaml(s), "back.yaml"));
  // An override equal to the preset still marks the model modified, and keeps it so.
  s = io::load_scenario_text(
      "name: m\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6, model: {kp: 2.1}}\n",
      "m.yaml");
  REQUIRE(s.own_model.preset == "tian2015 (modified)");
  require_same(s, io::load_scenario_text(io::scenario_yaml(s), "back.yaml"));
}

TEST_CASE("YAML quoting escapes what a plain scalar could not hold", "[generate][writer]") {
  CHECK(io::yaml_quoted("plain") == "\"plain\"");
  CHECK(io::yaml_quoted("a\"b\\c") == "\"a\\\"b\\\\c\"");
  CHECK(io::yaml_quoted(std::string("x\ny\x01", 4)) == "\"x\\x0Ay\\x01\"");
}
