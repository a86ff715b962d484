// own_ship.route and the colreg policy's avoidance keys: read with their units, written into the
// run's parameters, and every mistake located by file, line, column and key.
#include <catch2/catch.hpp>

#include "loader_fixture.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using test::error_of;
using test::valid_plus;
using test::valid_with;

namespace {

const char* kRouteLine = "  speed_mps: 6\ntargets:";

}  // namespace

TEST_CASE("own_ship.route is read in metres or nautical miles after the start position",
          "[io][loader][route]") {
  const Scenario s = io::load_scenario_text(
      valid_with(kRouteLine,
                 "  speed_mps: 6\n  route:\n    - {x_m: 5000, y_m: 0}\n    - {x_nm: 3, y_nm: 2}\n"
                 "targets:"),
      "route.yaml");
  REQUIRE(s.own_route_m.size() == 2);
  CHECK(s.own_route_m[0] == Eigen::Vector2d(5000.0, 0.0));
  CHECK(s.own_route_m[1] == Eigen::Vector2d(3.0 * 1852.0, 2.0 * 1852.0));
  CHECK(io::load_scenario_text(test::kValid, "v.yaml").own_route_m.empty());
}

TEST_CASE("a bad waypoint is named with its line, column and key path",
          "[io][loader][route][errors]") {
  SECTION("not a list") {
    const ScenarioError e =
        error_of(valid_with(kRouteLine, "  speed_mps: 6\n  route: 5\ntargets:"));
    CHECK(e.key() == "own_ship.route");
    CHECK(e.line() == 8);
    CHECK_THAT(e.what(), Contains("expected a list"));
  }
  SECTION("a missing coordinate") {
    const ScenarioError e =
        error_of(valid_with(kRouteLine, "  speed_mps: 6\n  route:\n    - {x_m: 5000}\ntargets:"));
    CHECK(e.key() == "own_ship.route[0].y_m");
    CHECK(e.line() == 9);
  }
  SECTION("an unknown key") {
    const ScenarioError e = error_of(valid_with(
        kRouteLine, "  speed_mps: 6\n  route:\n    - {x_m: 1, y_m: 2, z_m: 3}\ntargets:"));
    CHECK(e.key() == "own_ship.route[0].z_m");
    CHECK(e.line() == 9);
    CHECK_THAT(e.what(), Contains("unknown key"));
  }
  SECTION("beyond the coordinate limit") {
    const ScenarioError e = error_of(
        valid_with(kRouteLine, "  speed_mps: 6\n  route:\n    - {x_m: 1e9, y_m: 2}\ntargets:"));
    CHECK(e.key() == "own_ship.route[0].x_m");
    CHECK_THAT(e.what(), Contains("kMaxCoordinateM"));
  }
}

TEST_CASE("the colreg policy's keys are read, checked and written into the parameters",
          "[io][loader][policy]") {
  const Scenario s = io::load_scenario_text(
      valid_plus("avoidance:\n  policy: colreg\n  clearance_buffer: 0.3\n  min_alteration_deg: 40\n"
                 "  stand_on_alteration_deg: 60\n  hysteresis_deg: 2\n  route_lookahead_m: 800"),
      "p.yaml");
  CHECK(s.avoidance.policy == PolicyKind::Colreg);
  CHECK(s.avoidance.clearance_buffer == 0.3);
  CHECK(s.avoidance.min_alteration_deg == 40.0);
  CHECK(s.avoidance.stand_on_alteration_deg == 60.0);
  CHECK(s.avoidance.hysteresis_deg == 2.0);
  CHECK(s.avoidance.route_lookahead_m == 800.0);
  Scenario shorter = s;
  shorter.duration_s = 5.0;
  const std::string summary = io::summary_json(simulate(shorter), "test");
  CHECK_THAT(summary, Contains("\"policy\": \"colreg\"") && Contains("\"clearance_buffer\": 0.3") &&
                          Contains("\"route_lookahead_m\": 800.0") && Contains("\"route\": []"));
  const std::string csv = io::trajectory_csv(simulate(shorter));
  CHECK_THAT(csv.substr(0, csv.find('\n')), Contains(",cross_track_m,course_rule,"));

  struct Bad {
    const char* line;
    const char* key;
  };
  for (const Bad& b : {Bad{"  clearance_buffer: -0.1", "avoidance.clearance_buffer"},
                       Bad{"  min_alteration_deg: 100", "avoidance.min_alteration_deg"},
                       Bad{"  stand_on_alteration_deg: 200", "avoidance.stand_on_alteration_deg"},
                       Bad{"  hysteresis_deg: -1", "avoidance.hysteresis_deg"},
                       Bad{"  route_lookahead_m: 0", "avoidance.route_lookahead_m"},
                       Bad{"  policy: kuwata", "avoidance.policy"}}) {
    INFO(b.line);
    const ScenarioError e = error_of(valid_plus(std::string("avoidance:\n") + b.line));
    CHECK(e.key() == b.key);
    CHECK(e.line() == 4);
  }
  CHECK_THAT(error_of(valid_plus("avoidance:\n  policy: kuwata")).what(),
             Contains("known: nearest-current, colreg"));
}

TEST_CASE("a waypoint may be written as a pair x_m, y_m in the file", "[io][loader][route]") {
  const Scenario s = io::load_scenario_text(
      valid_with(kRouteLine, "  speed_mps: 6\n  route: [[5000, 0], {x_nm: 3, y_nm: 2}]\ntargets:"),
      "route.yaml");
  CHECK(s.own_route_m == std::vector<Eigen::Vector2d>{{5000.0, 0.0}, {3.0 * 1852.0, 2.0 * 1852.0}});
  const ScenarioError e =
      error_of(valid_with(kRouteLine, "  speed_mps: 6\n  route:\n    - [5000]\ntargets:"));
  CHECK(e.key() == "own_ship.route[0]");
  CHECK(e.line() == 9);
  CHECK(e.column() == 7);
  CHECK_THAT(e.what(), Contains("or a pair [x_m, y_m], found a list of 1 element"));
  const ScenarioError f =
      error_of(valid_with(kRouteLine, "  speed_mps: 6\n  route:\n    - [5000, x]\ntargets:"));
  CHECK(f.key() == "own_ship.route[0][1]");
  CHECK(f.line() == 9);
  CHECK(f.column() == 14);
}
