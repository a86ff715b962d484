#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "support/generated_encounters.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/errors.hpp"

using namespace vochart;
using Catch::Matchers::Contains;

namespace {

struct Approach {
  double tcpa_s, dcpa_m;
};

// CPA of two straight tracks from the initial states, worked out here: minimise
// |p + v·t| for the relative position p and velocity v of the target.
Approach straight_cpa(const Scenario& s, const TargetSpec& t) {
  const double own = deg_to_rad(s.own_ship.course_deg), tgt = deg_to_rad(t.course_deg);
  const double speed = t.is_static ? 0.0 : t.speed_mps;
  const double px = t.position_m.x() - s.own_ship.position_m.x();
  const double py = t.position_m.y() - s.own_ship.position_m.y();
  const double vx = speed * std::cos(tgt) - s.own_ship.speed_mps * std::cos(own);
  const double vy = speed * std::sin(tgt) - s.own_ship.speed_mps * std::sin(own);
  const double tcpa = -(px * vx + py * vy) / (vx * vx + vy * vy);
  return {tcpa, std::hypot(px + vx * tcpa, py + vy * tcpa)};
}

// The type the tracker fixes on the tracks with nobody manoeuvring, observed every second.
EncounterType no_manoeuvre_type(const Scenario& s, const TargetSpec& t) {
  EncounterTracker tracker(s.colreg);
  for (double time = 0.0; time <= s.duration_s; time += 1.0) {
    EncounterObservation o;
    o.own_course_deg = s.own_ship.course_deg;
    o.own_speed_mps = s.own_ship.speed_mps;
    o.own_position_m =
        s.own_ship.position_m + time * velocity_vector(s.own_ship.speed_mps, s.own_ship.course_deg);
    o.target_velocity_mps = velocity_vector(t.speed_mps, t.course_deg);
    o.target_position_m = t.position_m + time * o.target_velocity_mps;
    o.target_course_deg = t.course_deg;
    o.radius_m = t.radius_m;
    o.is_static = t.is_static;
    const EncounterUpdate u = tracker.update(time, o);
    if (u.fixed) return u.type;
  }
  return EncounterType::None;
}

GeneratorSpec every_type_spec(std::size_t count, std::uint64_t seed) {
  GeneratorSpec spec;
  spec.name = "t";
  spec.seed = seed;
  spec.count = count;
  spec.min_targets = 1;
  spec.max_targets = 3;
  spec.min_static = 0;
  spec.max_static = 2;
  spec.own_course_deg = {0.0, 360.0};
  spec.dcpa_m = {0.0, 400.0};
  spec.tcpa_s = {600.0, 1500.0};
  spec.start_range_m = {2500.0, 12000.0};
  return spec;
}

}  // namespace

TEST_CASE(
    "every generated target is a collision or near-collision course with the requested "
    "DCPA and TCPA",
    "[generate]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const GeneratorSpec spec = every_type_spec(40, seed);
    for (const GeneratedScenario& g : generate_encounters(spec)) {
      REQUIRE(g.intents.size() == g.scenario.targets.size());
      for (std::size_t i = 0; i < g.intents.size(); ++i) {
        const TargetSpec& t = g.scenario.targets[i];
        const Approach a = straight_cpa(g.scenario, t);
        INFO(g.scenario.name << " " << t.name << ": DCPA " << a.dcpa_m << " m at " << a.tcpa_s
                             << " s");
        // Rounding the file's numbers moves the CPA by well under a metre and a second.
        CHECK(std::abs(a.dcpa_m - g.intents[i].dcpa_m) < 1.5);
        CHECK(std::abs(a.tcpa_s - g.intents[i].tcpa_s) < 1.0);
        CHECK(a.dcpa_m < t.radius_m);
        const ValueRange& dcpa = t.is_static ? spec.static_dcpa_m : spec.dcpa_m;
        const ValueRange& tcpa = t.is_static ? spec.static_tcpa_s : spec.tcpa_s;
        CHECK(g.intents[i].dcpa_m >= dcpa.min);
        CHECK(g.intents[i].dcpa_m <= dcpa.max);
        CHECK(g.intents[i].tcpa_s >= tcpa.min);
        CHECK(g.intents[i].tcpa_s <= tcpa.max);
        CHECK(g.scenario.duration_s >= g.intents[i].tcpa_s + spec.after_cpa_s);
        if (!t.is_static) {
          const double start = (t.position_m - g.scenario.own_ship.position_m).norm();
          CHECK(start >= spec.start_range_m.min);
          CHECK(start <= spec.start_range_m.max);
        }
      }
    }
  }
}

TEST_CASE(
    "the classifier fixes the requested type where risk first exists on the "
    "no-manoeuvre tracks",
    "[generate]") {
  std::size_t per_type[6] = {};
  for (std::uint64_t seed : {4u, 5u}) {
    for (const GeneratedScenario& g : generate_encounters(every_type_spec(40, seed))) {
      for (std::size_t i = 0; i < g.intents.size(); ++i) {
        const TargetSpec& t = g.scenario.targets[i];
        INFO(g.scenario.name << " " << t.name);
        CHECK(no_manoeuvre_type(g.scenario, t) == g.intents[i].type);
        CHECK(t.is_static == (g.intents[i].type == EncounterType::None));
        ++per_type[static_cast<int>(g.intents[i].type)];
      }
    }
  }
  for (std::size_t n : per_type) CHECK(n >= 20);  // every type, and hazards, many times
}

TEST_CASE("a scenario without targets says so in its title and description", "[generate]") {
  GeneratorSpec spec = every_type_spec(2, 9);
  spec.min_targets = spec.max_targets = 0;
  spec.duration_s = 600.0;
  for (const std::size_t hazards : {0, 1}) {
    spec.min_static = spec.max_static = hazards;
    for (const GeneratedScenario& g : generate_encounters(spec)) {
      INFO(g.scenario.title << " / " << g.scenario.description);
      CHECK(g.scenario.targets.size() == hazards);
      CHECK_THAT(g.scenario.title,
                 Catch::Matchers::EndsWith(hazards == 0 ? ": no targets" : ": static hazards"));
      CHECK(g.scenario.description.front() != ' ');
      if (hazards == 0) CHECK(g.scenario.description == "No targets: the own ship sails alone.");
    }
  }
}

TEST_CASE("types are given in turn and counts stay within the spec", "[generate]") {
  GeneratorSpec spec = every_type_spec(30, 9);
  spec.types = {EncounterType::CrossingStandOn, EncounterType::OvertakenStandOn};
  std::size_t k = 0;
  for (const GeneratedScenario& g : generate_encounters(spec)) {
    std::size_t ships = 0, hazards = 0;
    for (std::size_t i = 0; i < g.intents.size(); ++i) {
      if (g.scenario.targets[i].is_static) {
        ++hazards;
        continue;
      }
      CHECK(g.intents[i].type == spec.types[k++ % 2]);
      CHECK(g.scenario.targets[i].name == "TS" + std::to_string(++ships));
    }
    CHECK(ships >= 1);
    CHECK(ships <= 3);
    CHECK(hazards <= 2);
  }
}

TEST_CASE("the same seed gives the same scenarios, each independent of the count", "[generate]") {
  const auto a = generate_encounters(every_type_spec(12, 3));
  const auto b = generate_encounters(every_type_spec(12, 3));
  const auto c = generate_encounters(every_type_spec(12, 4));
  GeneratorSpec longer_spec = every_type_spec(20, 3);
  const auto longer = generate_encounters(longer_spec);
  bool differs = false;
  for (std::size_t k = 0; k < a.size(); ++k) {
    REQUIRE(a[k].scenario.targets.size() == b[k].scenario.targets.size());
    for (std::size_t i = 0; i < a[k].scenario.targets.size(); ++i) {
      CHECK(a[k].scenario.targets[i].position_m == b[k].scenario.targets[i].position_m);
      CHECK(a[k].scenario.targets[i].course_deg == longer[k].scenario.targets[i].course_deg);
    }
    differs |= a[k].scenario.own_ship.course_deg != c[k].scenario.own_ship.course_deg;
  }
  CHECK(differs);
  CHECK(a[0].scenario.name == "t-001");
  CHECK(a[11].scenario.name == "t-012");
}

TEST_CASE("a type that cannot fit the ranges is refused with a message that names it",
          "[generate][errors]") {
  GeneratorSpec spec;
  spec.types = {EncounterType::HeadOn};
  spec.dcpa_m = {450.0, 490.0};  // 7° off at the 3.6 km where risk begins: outside ±6°
  spec.tcpa_s = {300.0, 300.0};
  try {
    generate_encounters(spec);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("HO") && Contains("widen"));
  }
}

TEST_CASE("the shared set of generated encounters covers every type with short runs",
          "[generate][support]") {
  const auto set = test::generated_encounters();
  REQUIRE(set.size() == 12);
  std::set<EncounterType> types;
  for (const GeneratedScenario& g : set) {
    for (const TargetIntent& i : g.intents) types.insert(i.type);
    CHECK(g.scenario.duration_s <= 1200.0);
  }
  CHECK(types.size() == 6);
  CHECK(set[0].intents[0].type == EncounterType::HeadOn);
  CHECK(set[4].intents[0].type == EncounterType::OvertakenStandOn);
  CHECK(set.back().scenario.targets.size() >= 3);
}
