#include "vochart/io/scenario_loader.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "io/loader_fixture.hpp"
#include "support/paths.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/units.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

using namespace vochart::test;

TEST_CASE("a valid scenario loads with defaults for everything optional", "[io][loader]") {
  const Scenario s = io::load_scenario_text(kValid, "ok.yaml");
  CHECK(s.name == "test");
  CHECK(s.seed == 3);
  CHECK(s.duration_s == 1500.0);
  CHECK(s.control_period_s == 0.1);
  CHECK(s.step_s == 0.01);
  CHECK(s.own_model.preset == "tian2015");
  CHECK(s.avoidance.margin_deg == 1.0);
  CHECK_FALSE(s.avoidance.action_range_m.has_value());
  REQUIRE(s.targets.size() == 2);
  CHECK(s.targets[0].radius_m == 500.0);
  CHECK(s.targets[1].is_static);
  CHECK(s.targets[1].speed_mps == 0.0);
  CHECK_THAT(s.targets[1].position_m.x(), WithinAbs(2 * kMetresPerNauticalMile, 1e-9));
  CHECK(s.targets[1].radius_m == 300.0);
}

TEST_CASE("the paper's scenario files load", "[io][loader][paper]") {
  for (int n : {1, 2}) {
    const Scenario s =
        io::load_scenario_file(std::string(vochart::test::source_dir()) +
                               "/scenarios/tian2015-scenario" + std::to_string(n) + ".yaml");
    CHECK(s.targets.size() == (n == 1 ? 2u : 3u));
    CHECK(s.avoidance.action_range_m == 3000.0);
    CHECK_FALSE(s.source.empty());
  }
}

TEST_CASE("model overrides and knots are read with their units", "[io][loader]") {
  const Scenario s = io::load_scenario_text(
      valid_with("  speed_mps: 6\ntargets:",
                 "  speed_kn: 12\n  model: {preset: tian2015, kp: 3}\ntargets:"),
      "ok.yaml");
  CHECK_THAT(s.own_ship.speed_mps, WithinAbs(12 * kMpsPerKnot, 1e-12));
  CHECK(s.own_model.autopilot.kp == 3.0);
  CHECK(s.own_model.preset == "tian2015 (modified)");
}

TEST_CASE("an unknown key is named with its line and column", "[io][loader][errors]") {
  const ScenarioError e = error_of(valid_with("seed: 3", "seed: 3\nsped: 4"));
  CHECK(e.line() == 3);
  CHECK(e.column() == 1);
  CHECK(e.key() == "sped");
  CHECK_THAT(e.what(), Contains("bad.yaml:3:1") && Contains("unknown key"));
}

TEST_CASE("a wrong type is named with the key path", "[io][loader][errors]") {
  const ScenarioError e =
      error_of(valid_with("    speed_mps: 6\n  - name: ST", "    speed_mps: fast\n  - name: ST"));
  CHECK(e.line() == 13);
  CHECK(e.key() == "targets[0].speed_mps");
  CHECK_THAT(e.what(), Contains("expected a number") && Contains("fast"));
  const std::string text = kValid;
  const ScenarioError list = error_of(text.substr(0, text.find("targets:")) + "targets: 5\n");
  CHECK(list.key() == "targets");
  CHECK(list.line() == 8);
  CHECK_THAT(list.what(), Contains("expected a list"));
}

TEST_CASE("a missing field is named at its mapping", "[io][loader][errors]") {
  const ScenarioError e = error_of(valid_with("  course_deg: 0\n", ""));
  CHECK(e.key() == "own_ship.course_deg");
  CHECK(e.line() == 4);
  CHECK_THAT(e.what(), Contains("missing"));
  CHECK(error_of(valid_with("name: test\n", "")).key() == "name");
}

TEST_CASE("non-finite and negative speeds are refused", "[io][loader][errors]") {
  const ScenarioError nan =
      error_of(valid_with("speed_mps: 6\ntargets", "speed_mps: .nan\ntargets"));
  CHECK(nan.key() == "own_ship.speed_mps");
  CHECK(nan.line() == 7);
  CHECK_THAT(nan.what(), Contains("finite"));
  const ScenarioError inf =
      error_of(valid_with("speed_mps: 6\ntargets", "speed_mps: .inf\ntargets"));
  CHECK_THAT(inf.what(), Contains("finite"));
  const ScenarioError neg = error_of(valid_with("speed_mps: 6\ntargets", "speed_mps: -1\ntargets"));
  CHECK(neg.key() == "own_ship.speed_mps");
  CHECK_THAT(neg.what(), Contains("negative"));
}

TEST_CASE("a radius of zero or less is refused", "[io][loader][errors]") {
  const ScenarioError e = error_of(valid_with("radius_m: 300", "radius_m: 0"));
  CHECK(e.key() == "targets[1].radius_m");
  CHECK(e.line() == 18);
  CHECK_THAT(e.what(), Contains("greater than 0"));
  CHECK(error_of(valid_with("seed: 3", "seed: 3\nsafety_radius_m: -5")).key() == "safety_radius_m");
}

TEST_CASE("duplicate ship names are refused at the second name", "[io][loader][errors]") {
  const ScenarioError e = error_of(valid_with("  - name: ST", "  - name: TS1"));
  CHECK(e.key() == "targets[1].name");
  CHECK(e.line() == 14);
  CHECK_THAT(e.what(), Contains("duplicate ship name 'TS1'"));
  CHECK(error_of(valid_with("  - name: ST", "  - name: OS")).key() == "targets[1].name");
}

TEST_CASE("a control period that is not a whole multiple of the step is refused",
          "[io][loader][errors]") {
  const ScenarioError e =
      error_of(valid_with("seed: 3", "seed: 3\nintegration_step_s: 0.03\ncontrol_period_s: 0.1"));
  CHECK(e.key() == "control_period_s");
  CHECK(e.line() == 4);
  CHECK_THAT(e.what(), Contains("whole multiple"));
}

TEST_CASE("an empty file is refused", "[io][loader][errors]") {
  CHECK_THAT(error_of("").what(), Contains("bad.yaml") && Contains("empty"));
  CHECK_THAT(error_of("# only a comment\n").what(), Contains("empty"));
}

TEST_CASE("YAML syntax errors and duplicate keys carry a position", "[io][loader][errors]") {
  const ScenarioError syntax = error_of("name: [unclosed\n");
  CHECK(syntax.line() >= 1);
  CHECK_THAT(syntax.what(), Contains("YAML syntax"));
  const ScenarioError dup = error_of(valid_with("seed: 3", "seed: 3\nseed: 4"));
  CHECK(dup.key() == "seed");
  CHECK(dup.line() == 3);
  CHECK_THAT(dup.what(), Contains("duplicate key"));
}

TEST_CASE("unknown presets, policies and kinds list what is known", "[io][loader][errors]") {
  CHECK_THAT(
      error_of(valid_with("speed_mps: 6\ntargets", "speed_mps: 6\n  model: titanic\ntargets"))
          .what(),
      Contains("known: tian2015"));
  CHECK_THAT(error_of(valid_with("seed: 3", "seed: 3\navoidance: {policy: magic}")).what(),
             Contains("nearest-current"));
  CHECK_THAT(error_of(valid_with("kind: static", "kind: buoy")).what(), Contains("'static'"));
  CHECK_THAT(error_of(valid_with("seed: 3", "seed: 3\navoidance: {margin_deg: 0}")).what(),
             Contains("greater than 0"));
  CHECK_THAT(
      error_of(valid_with("seed: 3", "seed: 3\navoidance: {reference_course: north}")).what(),
      Contains("'set'") && Contains("'current'") && Contains("north"));
  CHECK(io::load_scenario_text(
            valid_with("seed: 3", "seed: 3\navoidance: {reference_course: current}"), "ok.yaml")
            .avoidance.reference == AvoidanceSettings::Reference::Current);
}

TEST_CASE("a file that cannot be read is an input error naming it", "[io][loader][errors]") {
  CHECK_THROWS_WITH(io::load_scenario_file("/nonexistent/x.yaml"), Contains("/nonexistent/x.yaml"));
}
