// Parameter sets that cannot run, and the bounds of README "Limits": each refused at load with
// its line, column and key, naming the limit or the reason.
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "io/loader_fixture.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/limits.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using namespace vochart::test;
using Catch::Matchers::Contains;
using io::kMaxScenarioFileBytes;
using io::kMaxTargets;

namespace {

struct Refusal {
  std::string text;
  std::string key;
  int line;
  std::string says;
};

void check_refusal(const Refusal& r) {
  INFO(r.text);
  const ScenarioError e = error_of(r.text);
  CHECK(e.key() == r.key);
  CHECK(e.line() == r.line);
  CHECK(e.column() >= 1);
  CHECK_THAT(e.what(), Contains(r.says));
  CHECK_THAT(e.what(), Contains("bad.yaml:" + std::to_string(r.line) + ":"));
}

std::string model(const std::string& fields) {
  return valid_with("  speed_mps: 6\ntargets:",
                    "  speed_mps: 6\n  model: {" + fields + "}\ntargets:");
}

// A scenario with `count` targets in a row, well apart.
std::string with_targets(std::size_t count, const std::string& top = "") {
  std::string s =
      "name: many\n" + top + "own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\n";
  s += "targets:\n";
  for (std::size_t i = 0; i < count; ++i) {
    s += "  - {name: T" + std::to_string(i) + ", x_m: " + std::to_string(5000 + 10 * i) +
         ", y_m: 9000, course_deg: 0, speed_mps: 1}\n";
  }
  return s;
}

}  // namespace

TEST_CASE("step counts that overflow or round to zero are refused at the step",
          "[io][limits][errors]") {
  for (const char* step : {"1e-300", "1e-9", "1e-7"}) {
    check_refusal({valid_plus(std::string("integration_step_s: ") + step), "integration_step_s", 3,
                   "kMaxIntegrationSteps"});
  }
  check_refusal({valid_plus("integration_step_s: 1e-5\ncontrol_period_s: 10\nduration_s: 20\n"
                            "output_interval_s: 10"),
                 "control_period_s", 4, "kMaxStepsPerControlPeriod"});
  check_refusal({valid_plus("duration_s: 86400\ncontrol_period_s: 0.01\nintegration_step_s: 0.01"),
                 "control_period_s", 4, "kMaxControlInstants"});
}

TEST_CASE("an output interval that is not a whole multiple of at least one period is refused",
          "[io][limits][errors]") {
  // 1e-12 / 0.1 rounds to 0: once accepted as a "whole multiple", it made the writer loop.
  check_refusal(
      {valid_plus("output_interval_s: 1.0e-12"), "output_interval_s", 3, "whole multiple"});
  check_refusal({valid_plus("output_interval_s: 0.05"), "output_interval_s", 3, "whole multiple"});
  check_refusal({valid_plus("output_interval_s: 0.25"), "output_interval_s", 3, "whole multiple"});
  check_refusal({valid_plus("output_interval_s: 0"), "output_interval_s", 3, "positive"});
  CHECK(io::load_scenario_text(valid_plus("output_interval_s: 0.3"), "ok.yaml").output_interval_s ==
        0.3);
  // A control period shorter than the step rounds to 0 steps.
  check_refusal({valid_plus("integration_step_s: 0.1\ncontrol_period_s: 0.01"), "control_period_s",
                 4, "whole multiple"});
  // A value just over a limit is written with the digits that tell it from the limit.
  check_refusal({valid_plus("safety_radius_m: 100000.5"), "safety_radius_m", 3,
                 "100000.5 m is over the limit kMaxRadiusM = 100000 m"});
  // The message names both periods the way round they are, whichever key the file has.
  check_refusal({valid_plus("control_period_s: 0.03"), "control_period_s", 3,
                 "output_interval_s (1 s) must be a whole multiple (1, 2, 3, …) of "
                 "control_period_s (0.03 s)"});
  check_refusal({valid_plus("integration_step_s: 1"), "integration_step_s", 3,
                 "control_period_s (0.1 s) must be a whole multiple (1, 2, 3, …) of "
                 "integration_step_s (1 s)"});
}

TEST_CASE("a run shorter than one control period is refused, so validate catches it",
          "[io][limits][errors]") {
  check_refusal({valid_plus("duration_s: 0.05"), "duration_s", 3, "two control instants"});
  check_refusal({valid_plus("duration_s: 10\ncontrol_period_s: 20\nintegration_step_s: 0.01\n"
                            "output_interval_s: 20"),
                 "duration_s", 3, "shorter than one control period"});
  const Scenario two = io::load_scenario_text(valid_plus("duration_s: 0.1"), "ok.yaml");
  CHECK(simulate(two).instants.size() == 2);
}

TEST_CASE("the paper's autopilot loads at control periods to 0.2 s and is refused at 1 s",
          "[io][limits][stability]") {
  for (const char* period : {"0.05", "0.1", "0.2"}) {
    INFO(period);
    CHECK_NOTHROW(io::load_scenario_text(
        valid_plus(std::string("control_period_s: ") + period + "\noutput_interval_s: 1.0"),
        "ok.yaml"));
  }
  const ScenarioError e = error_of(valid_plus("control_period_s: 1.0"));
  CHECK(e.key() == "control_period_s");
  CHECK(e.line() == 3);
  CHECK_THAT(e.what(),
             Contains("autopilot diverges") && Contains("stable for control_period_s up to"));
  // The hint is true: the period it names loads.
  const std::string said = e.what();
  const auto at = said.find("up to ") + 6;
  const double largest = std::stod(said.substr(at));
  CHECK(largest >= 0.2);
  CHECK(largest < 1.0);
  CHECK_NOTHROW(
      io::load_scenario_text(valid_plus("control_period_s: " + std::to_string(largest) +
                                        "\noutput_interval_s: " + std::to_string(largest)),
                             "ok.yaml"));
  // The paper's loop is unstable at one 1 ms step per control period but not at two: the hint
  // names the longer period, and that period loads.
  const ScenarioError shortest =
      error_of(valid_plus("integration_step_s: 0.001\ncontrol_period_s: 0.001\nduration_s: 100"));
  CHECK(shortest.key() == "control_period_s");
  CHECK_THAT(shortest.what(), Contains("the shortest longer one that is: control_period_s = "));
  const std::string hinted = shortest.what();
  const double longer = std::stod(hinted.substr(hinted.rfind("= ") + 2));
  CHECK(longer > 0.001);
  CHECK_NOTHROW(io::load_scenario_text(
      valid_plus("integration_step_s: 0.001\ncontrol_period_s: " + std::to_string(longer) +
                 "\nduration_s: 100\noutput_interval_s: 1"),
      "ok.yaml"));
  // Gains that cannot hold a course at the default period are blamed on the model.
  const ScenarioError gains = error_of(model("kp: -2"));
  CHECK(gains.key() == "own_ship.model");
  CHECK_THAT(gains.what(), Contains("autopilot diverges"));
}

TEST_CASE("model values that overflow the integration are refused at their key",
          "[io][limits][stability]") {
  check_refusal(
      {model("nomoto_time_constant_s: 1e-9"), "own_ship.model.nomoto_time_constant_s", 8, "RK4"});
  check_refusal({model("steering_time_constant_s: 1e-6"), "own_ship.model.steering_time_constant_s",
                 8, "RK4"});
  check_refusal({model("kp: 1e308"), "own_ship.model.kp", 8, "kMaxAutopilotGain"});
  check_refusal({model("kd: -1e5"), "own_ship.model.kd", 8, "kMaxAutopilotGain"});
  check_refusal({model("nomoto_gain_per_s: 1e9"), "own_ship.model.nomoto_gain_per_s", 8,
                 "kMaxNomotoGainPerS"});
  check_refusal({model("nomoto_gain_per_s: 0"), "own_ship.model.nomoto_gain_per_s", 8, "positive"});
  check_refusal({model("rudder_limit_deg: 400"), "own_ship.model.rudder_limit_deg", 8, "90"});
  check_refusal({model("nomoto_time_constant_s: 1e9"), "own_ship.model.nomoto_time_constant_s", 8,
                 "kMaxTimeConstantS"});
}

TEST_CASE("radii, positions, speeds, courses and views beyond their bounds are refused",
          "[io][limits][errors]") {
  check_refusal(
      {valid_with("radius_m: 300", "radius_m: 1e308"), "targets[1].radius_m", 18, "kMaxRadiusM"});
  check_refusal({valid_plus("safety_radius_m: 1e6"), "safety_radius_m", 3, "kMaxRadiusM"});
  check_refusal({valid_with("x_m: 4000", "x_m: 1.0e10"), "targets[0].x_m", 10, "kMaxCoordinateM"});
  check_refusal({valid_with("x_nm: 2", "x_nm: 1000"), "targets[1].x_nm", 16, "kMaxCoordinateM"});
  check_refusal({valid_with("  y_m: 0\n", "  y_m: -2e6\n"), "own_ship.y_m", 5, "kMaxCoordinateM"});
  check_refusal({valid_with("    speed_mps: 6", "    speed_mps: 1e5"), "targets[0].speed_mps", 13,
                 "kMaxSpeedMps"});
  check_refusal({valid_with("course_deg: 180", "course_deg: 1e300"), "targets[0].course_deg", 12,
                 "kMaxCourseDeg"});
  check_refusal({valid_plus("view: {center_x_m: 0, center_y_m: 0, width_m: 1e12}"), "view.width_m",
                 3, "kMaxViewWidthM"});
  check_refusal({valid_plus("view: {center_x_m: 0, center_y_m: 0, width_m: 1e-300}"),
                 "view.width_m", 3, "kMinViewWidthM"});
  for (const char* centre : {"1e308", "-1e308"}) {
    check_refusal({valid_plus(std::string("view: {center_x_m: ") + centre +
                              ", center_y_m: 0, width_m: 1000}"),
                   "view.center_x_m", 3, "kMaxCoordinateM"});
  }
  check_refusal({valid_plus("avoidance: {action_range_m: 1e300}"), "avoidance.action_range_m", 3,
                 "kMaxActionRangeM"});
  check_refusal({valid_plus("avoidance: {tcpa_horizon_s: 1e300}"), "avoidance.tcpa_horizon_s", 3,
                 "kMaxDurationS"});
  check_refusal({valid_plus("noise: {course_std_deg: 1e9}"), "noise.course_std_deg", 3, "180"});
}

TEST_CASE("latitude and longitude outside the globe are refused", "[io][limits][errors]") {
  check_refusal({valid_plus("origin: {latitude_deg: 10, longitude_deg: 1e66}"),
                 "origin.longitude_deg", 3, "±180°"});
  check_refusal({valid_plus("origin: {latitude_deg: -90, longitude_deg: 10}"),
                 "origin.latitude_deg", 3, "±85°"});
  CHECK(io::load_scenario_text(valid_plus("origin: {latitude_deg: 59.5, longitude_deg: -180}"),
                               "ok.yaml")
            .origin->longitude_deg == -180.0);
}

TEST_CASE("non-finite numbers are refused wherever a number goes", "[io][limits][errors]") {
  for (const char* bad : {".nan", ".NaN", ".inf", "-.inf"}) {
    INFO(bad);
    check_refusal({valid_plus(std::string("duration_s: ") + bad), "duration_s", 3, "finite"});
    check_refusal(
        {valid_with("x_m: 4000", std::string("x_m: ") + bad), "targets[0].x_m", 10, "finite"});
    check_refusal({model(std::string("kp: ") + bad), "own_ship.model.kp", 8, "finite"});
  }
  // Beyond the range of a double: not a number yaml-cpp converts.
  check_refusal({valid_plus("duration_s: 1e999"), "duration_s", 3, "expected a number"});
}

TEST_CASE("a duration beyond one day and too many targets are refused", "[io][limits][errors]") {
  check_refusal({valid_plus("duration_s: 1e6"), "duration_s", 3, "kMaxDurationS"});
  CHECK(io::load_scenario_text(with_targets(kMaxTargets), "ok.yaml").targets.size() == kMaxTargets);
  const ScenarioError e = error_of(with_targets(kMaxTargets + 1));
  CHECK(e.key() == "targets");
  CHECK(e.line() == 4);
  CHECK_THAT(e.what(), Contains("1001 targets") && Contains("kMaxTargets"));
  // 500 targets may run, but not for a day at the default step.
  const ScenarioError work = error_of(with_targets(500, "duration_s: 86400\n"));
  CHECK(work.key() == "targets");
  CHECK_THAT(work.what(), Contains("kMaxShipSteps"));
}

TEST_CASE("a scenario text larger than the file limit is refused naming the limit",
          "[io][limits][errors]") {
  std::string big = kValid;
  big += "# " + std::string(kMaxScenarioFileBytes, 'x') + "\n";
  CHECK_THROWS_WITH(io::load_scenario_text(big, "big.yaml"),
                    Contains("big.yaml") && Contains("kMaxScenarioFileBytes"));
}

TEST_CASE("every generated parameter set either is refused or runs with finite, bounded state",
          "[io][limits][stability]") {
  // Random timing and autopilot gains around the paper's: the loader is the only guard, so
  // whatever it accepts must simulate without blowing up.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int accepted = 0, refused = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int substeps = 1 + static_cast<int>(unit(rng) * 60);
    const double step_s = std::pow(10.0, -2.5 + 2.0 * unit(rng));
    const double period_s = substeps * step_s;
    const double kp = 2.1 * std::pow(10.0, unit(rng) * 2 - 1);
    const double kd = 0.9 * std::pow(10.0, unit(rng) * 2 - 1);
    const auto exact = [](double x) {
      std::ostringstream out;
      out << std::setprecision(17) << x;
      return out.str();
    };
    const std::string text =
        "name: gen\nduration_s: " + exact(std::max(60.0, 2 * period_s)) +
        "\nintegration_step_s: " + exact(step_s) + "\ncontrol_period_s: " + exact(period_s) +
        "\noutput_interval_s: " + exact(period_s) +
        "\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6, model: {kp: " + exact(kp) +
        ", kd: " + exact(kd) +
        "}}\ntargets:\n  - {name: T, x_m: 3000, y_m: 300, course_deg: 180, speed_mps: 6}\n";
    Scenario s;
    try {
      s = io::load_scenario_text(text, "gen.yaml");
    } catch (const ScenarioError&) {
      ++refused;
      continue;
    }
    ++accepted;
    const SimResult r = simulate(s);
    INFO(text);
    for (const Instant& in : r.instants) {
      REQUIRE(std::isfinite(in.own.x_m));
      REQUIRE(std::isfinite(in.own.course_deg));
      REQUIRE(std::abs(in.own.rudder_deg) <= s.own_model.dynamics.rudder_limit_deg + 1e-9);
      // The steady turn at full rudder bounds the yaw rate of a working loop.
      const ShipDynamics& d = s.own_model.dynamics;
      REQUIRE(std::abs(in.own.yaw_rate_dps) <= d.nomoto_gain_per_s * d.rudder_limit_deg * 1.01);
    }
  }
  CHECK(accepted >= 5);
  CHECK(refused >= 5);
}
