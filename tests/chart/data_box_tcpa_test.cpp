// The data box's TCPA cell, as a navigator reads it (docs/chart-conventions.md "Times"): a time
// in the figures' compact format while the target closes, "opening" once its CPA is past,
// "≥ 1 h" beyond an hour, "—" without relative motion; never a negative or a runaway time.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "frame_parts.hpp"
#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/core/time_text.hpp"
#include "vochart/geometry/cpa.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

const std::string kMinus = "\xE2\x88\x92";

// Seconds read back from "S s", "S.s s", "M min SS s" or "H h MM min SS s" with sscanf (not with
// the formatter's code); NaN when the text is none of them.
double read_seconds(const std::string& text) {
  int h = 0, min = 0;
  double s = 0.0;
  char tail[4] = {};
  if (std::sscanf(text.c_str(), "%d h %d min %lf %3s", &h, &min, &s, tail) == 4 &&
      std::string(tail) == "s")
    return h * 3600.0 + min * 60.0 + s;
  if (std::sscanf(text.c_str(), "%d min %lf %3s", &min, &s, tail) == 3 && std::string(tail) == "s")
    return min * 60.0 + s;
  if (std::sscanf(text.c_str(), "%lf %3s", &s, tail) == 2 && std::string(tail) == "s" &&
      text.find("min") == std::string::npos)
    return s;
  return std::nan("");
}

// Own ship north at 12 kn from the origin; target at (north, east) with its course and speed.
ClosestApproach cpa_of(double north_m, double east_m, double course_deg, double speed_mps) {
  const double own_speed_mps = 6.173;
  const double c = course_deg * 3.14159265358979323846 / 180.0;
  const Eigen::Vector2d target_velocity(speed_mps * std::cos(c), speed_mps * std::sin(c));
  return closest_approach({north_m, east_m}, Eigen::Vector2d(own_speed_mps, 0.0) - target_velocity);
}

// The cell's text for what the decision recorded, checked against its own TCPA.
void check_cell(const std::string& text, const ClosestApproach& cpa) {
  INFO("TCPA " << cpa.tcpa_s << " s (defined " << cpa.defined << ") -> '" << text << "'");
  CHECK(text.find(kMinus) == std::string::npos);
  CHECK(text.find('-') == std::string::npos);
  if (!cpa.defined) {
    CHECK(text == "—");
  } else if (cpa.tcpa_s <= 0.0) {
    CHECK(text == "opening");
  } else if (std::round(cpa.tcpa_s) >= 3600.0) {
    CHECK(text == "≥ 1 h");
  } else {
    const double read_s = read_seconds(text);
    REQUIRE_FALSE(std::isnan(read_s));
    CHECK(std::abs(read_s - cpa.tcpa_s) <= 0.5);
    CHECK(text == compact_time_text(cpa.tcpa_s));  // the figures' one format
  }
}

Scenario one_target(double north_m, double east_m, double course_deg, double speed_mps) {
  Scenario s = test::collision_scenario();
  s.name = "tcpa-cell";
  s.duration_s = 60.0;
  s.own_ship.speed_mps = 6.173;
  s.targets.front().position_m = {north_m, east_m};
  s.targets.front().course_deg = course_deg;
  s.targets.front().speed_mps = speed_mps;
  return s;
}

// The TCPA cell of `target` in frame f; checks that the value keeps clear of its label and
// inside the data box.
std::string frame_tcpa(const SimResult& r, const KeyFrame& f, const std::string& target) {
  const DisplayList list = build_keyframe(r, f);
  const Item* value = list.find("data:" + target + ":cpa:b-value");
  const Item* label = list.find("data:" + target + ":cpa:b");
  const Item* box = list.find("data-box");
  REQUIRE(value);
  REQUIRE(label);
  REQUIRE(box);
  const TextMetrics& m = default_text_metrics();
  const RectMm value_box = text_box(std::get<Text>(value->shape), m);
  CHECK_FALSE(value_box.intersects(text_box(std::get<Text>(label->shape), m)));
  const RectMm panel = shape_bounds(box->shape, m);
  CHECK(value_box.x_mm >= panel.x_mm);
  CHECK(value_box.right_mm() <= panel.right_mm());
  return std::get<Text>(value->shape).text;
}

}  // namespace

TEST_CASE("a closing target's TCPA is a time in the figures' format", "[chart][data-box]") {
  // Head-on at 4 km, both at 12 kn: the CPA is 4000 / 12.35 ≈ 324 s away.
  const ClosestApproach head_on = cpa_of(4000.0, 0.0, 180.0, 6.173);
  REQUIRE(head_on.defined);
  CHECK(detail::tcpa_text(head_on) == "5 min 24 s");
  check_cell(detail::tcpa_text(head_on), head_on);
  // A crossing from starboard, closing within a minute.
  const ClosestApproach close = cpa_of(200.0, 150.0, 270.0, 5.0);
  check_cell(detail::tcpa_text(close), close);
  CHECK(detail::tcpa_text(close).find("min") == std::string::npos);
}

TEST_CASE("a target past its CPA reads 'opening', never a negative time", "[chart][data-box]") {
  // Astern and sailing away: the CPA was in the past.
  const ClosestApproach astern = cpa_of(-1500.0, 300.0, 180.0, 6.0);
  REQUIRE(astern.tcpa_s < 0.0);
  CHECK(detail::tcpa_text(astern) == "opening");
  // The case that read "TCPA −264 min": abeam, on a course 0.3° off ours and 0.2 kn slower,
  // a little behind: the range opens by centimetres a second.
  const ClosestApproach parallel_behind = cpa_of(-20.0, 1500.0, 0.3, 6.07);
  REQUIRE(parallel_behind.tcpa_s < -3600.0);
  CHECK(detail::tcpa_text(parallel_behind) == "opening");
}

TEST_CASE("a near-parallel target closing over hours reads '≥ 1 h'", "[chart][data-box]") {
  const ClosestApproach parallel_ahead = cpa_of(300.0, 1500.0, 359.7, 6.07);
  REQUIRE(parallel_ahead.tcpa_s > 3600.0);
  CHECK(detail::tcpa_text(parallel_ahead) == "≥ 1 h");
  // The last time shown is 59 min 59 s; what rounds to an hour is "≥ 1 h".
  CHECK(detail::tcpa_text({true, 3599.4, 10.0}) == "59 min 59 s");
  CHECK(detail::tcpa_text({true, 3599.5, 10.0}) == "≥ 1 h");
  CHECK(detail::tcpa_text({true, 3600.0, 10.0}) == "≥ 1 h");
}

TEST_CASE("a target without relative motion has no TCPA: '—'", "[chart][data-box]") {
  const ClosestApproach same_motion = cpa_of(1000.0, 1000.0, 0.0, 6.173);
  REQUIRE_FALSE(same_motion.defined);
  CHECK(detail::tcpa_text(same_motion) == "—");
  CHECK(detail::tcpa_text({true, std::nan(""), 0.0}) == "—");
}

TEST_CASE("constructed targets on a chart show the TCPA a navigator expects", "[chart][data-box]") {
  struct Case {
    const char* what;
    Scenario scenario;
    std::string expected;  ///< at t = 0; empty: a time
  };
  const Case cases[] = {
      {"closing head-on", one_target(4000.0, 0.0, 180.0, 6.173), ""},
      // The widest time the cell shows: about 59 min 50 s.
      {"closing head-on in an hour", one_target(44300.0, 0.0, 180.0, 6.173), ""},
      {"opening astern", one_target(-1500.0, 300.0, 180.0, 6.0), "opening"},
      {"parallel, behind", one_target(-20.0, 1500.0, 0.3, 6.07), "opening"},
      {"parallel, ahead", one_target(300.0, 1500.0, 359.7, 6.07), "≥ 1 h"},
      {"same course and speed", one_target(0.0, 1500.0, 0.0, 6.173), ""},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    Scenario s = c.scenario;
    s.targets.front().name = "TS";
    const SimResult r = simulate(s);
    const std::string text = frame_tcpa(r, r.keyframes.front(), "TS");
    check_cell(text, r.instants.front().decision.targets.front().cpa);
    if (!c.expected.empty()) CHECK(text == c.expected);
  }
}

TEST_CASE("every TCPA cell of every shipped and generated run follows the rule",
          "[chart][data-box][generated]") {
  std::vector<SimResult> runs;
  for (const auto& f : test::shipped_scenario_files())
    runs.push_back(simulate(io::load_scenario_file(f)));
  for (const GeneratedScenario& g : test::generated_encounters())
    runs.push_back(simulate(g.scenario));
  int opening = 0, times = 0;
  for (const SimResult& r : runs) {
    INFO(r.scenario.name);
    // Every recorded instant, by the cell's function …
    for (const Instant& in : r.instants)
      for (const TargetAssessment& a : in.decision.targets) {
        const std::string text = detail::tcpa_text(a.cpa);
        if (text.find(kMinus) != std::string::npos || text.find('-') != std::string::npos)
          FAIL_CHECK("t = " << in.t_s << " s: '" << text << "'");
      }
    // … and the cells drawn in every key frame.
    for (const KeyFrame& f : r.keyframes) {
      INFO("frame " << f.label << " (" << f.reason << ")");
      for (std::size_t i = 0; i < r.scenario.targets.size(); ++i) {
        const std::string text = frame_tcpa(r, f, r.scenario.targets[i].name);
        check_cell(text, r.instants[f.instant].decision.targets[i].cpa);
        opening += text == "opening";
        times += !std::isnan(read_seconds(text));
        // Clear of all targets: each is past its CPA, so none reads a time to come.
        if (f.kind == KeyFrameKind::AllClear) CHECK((text == "opening" || text == "—"));
      }
    }
  }
  // The set has both closing and passed targets, so both forms were checked.
  CHECK(opening > 10);
  CHECK(times > 10);
}
