#include <algorithm>
#include <catch2/catch.hpp>

#include "support/paths.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

Scenario paper(int number) {
  return io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                "/scenarios/tian2015-scenario" + std::to_string(number) + ".yaml");
}

// Time of the first event of a kind for a target, or +inf.
double first_event(const SimResult& r, EventKind kind, std::size_t target) {
  for (const Event& e : r.events) {
    if (e.kind == kind && e.target == target) return e.t_s;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

TEST_CASE("scenario 1 keeps every distance at or above R for 50 seeds, acting for TS1 then TS2",
          "[sim][paper]") {
  Scenario s = paper(1);
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    s.seed = seed;
    const SimResult r = simulate(s);
    INFO("seed " << seed);
    for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
      INFO(s.targets[i].name << " closest " << r.outcomes[i].min_distance_m);
      REQUIRE(r.outcomes[i].min_distance_m >= 500.0);
      REQUIRE_FALSE(r.outcomes[i].violated);
    }
    const double ts1 = first_event(r, EventKind::ActionFor, 0);
    const double ts2 = first_event(r, EventKind::ActionFor, 1);
    REQUIRE(ts1 < ts2);
    REQUIRE(std::isfinite(ts2));
    REQUIRE(r.manoeuvres.front().turn == 1);  // to starboard for the head-on TS1
    REQUIRE(first_event(r, EventKind::Cpa, 0) < first_event(r, EventKind::Cpa, 1));
  }
}

TEST_CASE("scenario 2 passes TS1, TS2 and the static target for 50 seeds", "[sim][paper]") {
  Scenario s = paper(2);
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    s.seed = seed;
    const SimResult r = simulate(s);
    INFO("seed " << seed);
    for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
      INFO(s.targets[i].name << " closest " << r.outcomes[i].min_distance_m);
      REQUIRE(r.outcomes[i].min_distance_m >= 500.0);
      REQUIRE(r.outcomes[i].cpa_time_s.has_value());  // passed: TCPA went through zero
    }
    REQUIRE(first_event(r, EventKind::ActionFor, 0) <= r.manoeuvres.front().start_s);
    REQUIRE(r.manoeuvres.front().causes == std::vector<std::size_t>{0});
    REQUIRE(r.verdict.pass());
  }
}

TEST_CASE("scenario 1 finds the paper's key frames (a)-(d) in order", "[sim][paper][keyframes]") {
  const SimResult r = simulate(paper(1));
  REQUIRE(r.keyframes.size() == 4);
  CHECK(r.keyframes[0].t_s == 0.0);
  // (b) the first action: TS1 enters the 3 km action range at about 118 s.
  CHECK(r.keyframes[1].t_s > 100.0);
  CHECK(r.keyframes[1].t_s < 140.0);
  CHECK(r.keyframes[1].reason == "first action for TS1");
  // (c) clear of TS1: past its CPA; (d) clear of all: past TS2's CPA.
  CHECK(r.keyframes[2].t_s >= *r.outcomes[0].cpa_time_s);
  CHECK(r.keyframes[3].t_s >= *r.outcomes[1].cpa_time_s);
  CHECK(r.keyframes[3].reason == "clear of all targets");
  for (std::size_t i = 1; i < r.keyframes.size(); ++i) {
    CHECK(r.keyframes[i].t_s > r.keyframes[i - 1].t_s);
    CHECK(r.instants[r.keyframes[i].instant].t_s == r.keyframes[i].t_s);
  }
}

TEST_CASE("explicit key frame times from the scenario replace the automatic ones",
          "[sim][keyframes]") {
  Scenario s = paper(1);
  s.keyframe_times_s = {0.0, 50.05, 300.0};
  const SimResult r = simulate(s);
  REQUIRE(r.keyframes.size() == 3);
  CHECK(r.keyframes[1].label == 'b');
  CHECK(std::abs(r.keyframes[1].t_s - 50.05) <= 0.05 + 1e-9);
  CHECK(r.keyframes[2].reason == "explicit");
}

TEST_CASE("without an action range the own ship acts at once, as measured in docs/model.md",
          "[sim][paper]") {
  Scenario s = paper(1);
  s.avoidance.action_range_m.reset();
  const SimResult r = simulate(s);
  CHECK(r.manoeuvres.front().start_s == 0.0);
  CHECK(r.outcomes[0].min_distance_m >= 500.0);
}
