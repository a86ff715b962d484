#include <catch2/catch.hpp>

#include "support/paths.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;

namespace {

Scenario one_target(const Eigen::Vector2d& target_position, double target_course,
                    double target_speed) {
  Scenario s;
  s.name = "edge";
  s.duration_s = 200.0;
  s.own_model = *find_ship_model("tian2015");
  s.own_ship = {"OS", {0.0, 0.0}, 0.0, 6.0};
  TargetSpec t;
  t.name = "T";
  t.position_m = target_position;
  t.course_deg = target_course;
  t.speed_mps = target_speed;
  s.targets = {t};
  return s;
}

std::size_t count(const SimResult& r, EventKind kind) {
  return static_cast<std::size_t>(std::count_if(r.events.begin(), r.events.end(),
                                                [&](const Event& e) { return e.kind == kind; }));
}

}  // namespace

TEST_CASE("an own ship starting inside a circle is flagged and steers to open the range",
          "[sim][edge]") {
  const double s_margin = 1.0;
  const SimResult r = simulate(one_target({200.0, 0.0}, 90.0, 0.0));
  CHECK(r.outcomes[0].violated);
  CHECK_FALSE(r.verdict.pass());
  CHECK(count(r, EventKind::ViolationStart) == 1);
  CHECK(r.instants[0].decision.targets[0].inside_radius);
  // While inside, every demanded course opens the range (the nearest such course: the policy
  // turns the least). How fast the ship follows is the autopilot's business: the paper's
  // incremental PID, fed back the actual rudder, turns slowly, and the ship may circle.
  std::size_t inside = 0;
  for (const Instant& in : r.instants) {
    const TargetAssessment& a = in.decision.targets[0];
    if (!a.inside_radius) continue;
    ++inside;
    const Eigen::Vector2d p = in.targets[0].position_m - Eigen::Vector2d(in.own.x_m, in.own.y_m);
    REQUIRE(p.dot(course_vector(in.decision.demanded_course_deg)) <= 0.0);
    REQUIRE(std::abs(wrap_180(in.decision.demanded_course_deg - a.bearing_deg)) >=
            90.0 + s_margin - 1e-6);
  }
  CHECK(inside > 10);
}

TEST_CASE("an empty admissible set is flagged and the own ship maximises the least DCPA",
          "[sim][edge]") {
  // A target overtaking from astern at three times our speed with a huge circle: every course
  // leads into it, so no course is admissible.
  Scenario s = one_target({-2000.0, 0.0}, 0.0, 18.0);
  s.targets[0].radius_m = 1500.0;
  s.duration_s = 20.0;
  const SimResult r = simulate(s);
  REQUIRE(r.instants[0].decision.admissible_empty);
  CHECK(count(r, EventKind::NoAdmissibleStart) == 1);
  CHECK_FALSE(r.verdict.pass());
  // Against a faster target from astern the miss distance is largest at cos ψ = Vown / Vtarget
  // (the classic escape course), on either side; the search samples every half degree.
  const double demanded = r.instants[0].decision.demanded_course_deg;
  CHECK(std::abs(std::abs(wrap_180(demanded)) - rad_to_deg(std::acos(6.0 / 18.0))) <= 0.5);
}

TEST_CASE("zero own speed and a target at the own position do not crash", "[sim][edge]") {
  Scenario s = one_target({0.0, 0.0}, 180.0, 5.0);
  s.duration_s = 10.0;
  const SimResult coincident = simulate(s);
  CHECK(coincident.instants[0].decision.targets[0].coincident);
  CHECK(coincident.outcomes[0].violated);

  Scenario still = one_target({2000.0, 0.0}, 180.0, 5.0);
  still.own_ship.speed_mps = 0.0;
  still.duration_s = 10.0;
  const SimResult r = simulate(still);
  CHECK(r.instants[0].decision.admissible_empty);  // no course helps a ship that does not move
  CHECK(r.instants.back().own.x_m == 0.0);
}

TEST_CASE("chattering at a cone edge is debounced into a few episodes", "[sim][events]") {
  // A TCPA horizon makes the paper's policy, read literally (ψd nearest the heading), chatter
  // between acting and free (docs/model.md §4).
  Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                      "/scenarios/tian2015-scenario1.yaml");
  s.avoidance.action_range_m.reset();
  s.avoidance.tcpa_horizon_s = 250.0;
  s.avoidance.reference = AvoidanceSettings::Reference::Current;
  const SimResult r = simulate(s);
  std::size_t toggles = 0;
  for (std::size_t k = 1; k < r.instants.size(); ++k) {
    toggles += r.instants[k].decision.acting != r.instants[k - 1].decision.acting;
  }
  INFO("raw toggles " << toggles << ", episodes " << r.manoeuvres.size());
  CHECK(toggles > 50);
  CHECK(r.manoeuvres.size() < 10);
  CHECK(count(r, EventKind::ManoeuvreStart) == r.manoeuvres.size());
}

TEST_CASE("two runs give byte-identical files and another seed differs", "[sim][determinism]") {
  const Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                            "/scenarios/tian2015-scenario2.yaml");
  const SimResult a = simulate(s), b = simulate(s);
  CHECK(io::trajectory_csv(a) == io::trajectory_csv(b));
  CHECK(io::events_json(a) == io::events_json(b));
  CHECK(io::summary_json(a, "test") == io::summary_json(b, "test"));
  Scenario other = s;
  other.seed = s.seed + 1;
  CHECK(io::trajectory_csv(simulate(other)) != io::trajectory_csv(a));
}

TEST_CASE("the recorded instants cover the run at the control period", "[sim]") {
  Scenario s = one_target({3000.0, 100.0}, 180.0, 5.0);
  s.duration_s = 12.3;
  const SimResult r = simulate(s);
  REQUIRE(r.instants.size() == 124);
  CHECK(std::abs(r.instants.back().t_s - 12.3) < 1e-9);
  CHECK(r.instant_at(5.04) == 50);
  CHECK(r.instant_at(-3.0) == 0);
  CHECK(r.instant_at(1e9) == 123);
}

TEST_CASE("a free own ship holds the course it was last set to", "[sim][reference]") {
  // After the manoeuvres of scenario 1 the own ship sails on: with the set course as the
  // reference its heading stays put; with the heading itself as the reference (the paper read
  // literally) the autopilot sees no error and a residual rudder turns the ship for ever.
  Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                      "/scenarios/tian2015-scenario1.yaml");
  const SimResult held = simulate(s);
  const double at_500 = held.instants[held.instant_at(500.0)].own.course_deg;
  const double at_900 = held.instants.back().own.course_deg;
  CHECK(std::abs(wrap_180(at_900 - at_500)) < 0.05);
  for (const Instant& in : held.instants) {
    if (&in != &held.instants.front())
      REQUIRE(in.decision.reference_course_deg == (&in - 1)->decision.demanded_course_deg);
  }

  s.avoidance.reference = AvoidanceSettings::Reference::Current;
  const SimResult literal = simulate(s);
  for (const Instant& in : literal.instants)
    REQUIRE(in.decision.reference_course_deg == in.decision.course_deg);
  const double drift = wrap_180(literal.instants.back().own.course_deg -
                                literal.instants[literal.instant_at(500.0)].own.course_deg);
  INFO("drift " << drift);
  CHECK(std::abs(drift) > 1.0);
}
