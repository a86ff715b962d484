#include "vochart/io/generator_spec.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support/temp_path.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/units.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

const char* kSpec = R"(name: study
seed: 42
count: 12
types: [HO, CR-GW]
targets: [1, 3]
own_ship: {speed_kn: [10, 12], course_deg: [0, 90]}
target_speed_kn: 15
overtaken_speed_ratio: [0.5, 0.6]
overtaking_speed_ratio: [1.5, 1.6]
safety_radius_m: 926
dcpa_m: [0, 400]
tcpa_s: [600, 900]
start_range_m: [3000, 12000]
static_hazards: {count: [0, 2], dcpa_m: 100, tcpa_s: [300, 500]}
after_cpa_s: 400
sector_margin_deg: 1
)";

GeneratorSpec load(const std::string& text) {
  return io::load_generator_spec_text(text, "spec.yaml", std::filesystem::path("."));
}

ScenarioError error_of(const std::string& text) {
  try {
    load(text);
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  throw std::logic_error("unreachable");
}

std::string spec_with(const std::string& from, const std::string& to) {
  std::string s = kSpec;
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("a generator spec loads every range with its units", "[generate][spec]") {
  const GeneratorSpec g = load(kSpec);
  CHECK(g.name == "study");
  CHECK(g.seed == 42);
  CHECK(g.count == 12);
  CHECK(g.types ==
        std::vector<EncounterType>{EncounterType::HeadOn, EncounterType::CrossingGiveWay});
  CHECK(g.min_targets == 1);
  CHECK(g.max_targets == 3);
  CHECK_THAT(g.own_speed_mps.min, WithinRel(10 * kMpsPerKnot));
  CHECK(g.own_course_deg == ValueRange{0.0, 90.0});
  CHECK_THAT(g.target_speed_mps.max, WithinRel(15 * kMpsPerKnot));
  CHECK(g.radius_m == 926.0);
  CHECK(g.dcpa_m == ValueRange{0.0, 400.0});
  CHECK(g.start_range_m == ValueRange{3000.0, 12000.0});
  CHECK(g.min_static == 0);
  CHECK(g.max_static == 2);
  CHECK(g.static_dcpa_m == ValueRange{100.0, 100.0});
  CHECK(g.after_cpa_s == 400.0);
  CHECK(g.sector_margin_deg == 1.0);
  CHECK(load("name: m\ntypes: [mixed]\n").types.size() == 5);
  const GeneratorSpec defaults = load("count: 3\n");
  CHECK(defaults.name == "generated");
  CHECK(defaults.types.size() == 5);
  CHECK(defaults.base.avoidance.action_range_m == 3000.0);
}

TEST_CASE("mistakes in a generator spec are located by line, column and key",
          "[generate][spec][errors]") {
  ScenarioError e = error_of(spec_with("[HO, CR-GW]", "[HO, crossing]"));
  CHECK(e.line() == 4);
  CHECK(e.column() == 13);
  CHECK(e.key() == "types[1]");
  CHECK_THAT(e.message(), Contains("unknown encounter type 'crossing'") && Contains("CR-SO"));

  e = error_of(spec_with("dcpa_m: [0, 400]", "dcpa_m: [0, 926]"));
  CHECK(e.key() == "dcpa_m");
  CHECK_THAT(e.message(), Contains("near-collision"));
  e = error_of(spec_with("tcpa_s: [600, 900]", "tcpa_s: [900, 600]"));
  CHECK_THAT(e.message(), Contains("must not exceed"));
  e = error_of(spec_with("overtaking_speed_ratio: [1.5, 1.6]", "overtaking_speed_ratio: 0.9"));
  CHECK(e.key() == "overtaking_speed_ratio");
  CHECK_THAT(e.message(), Contains("faster"));
  e = error_of(spec_with("targets: [1, 3]", "targets: [1, 2.5]"));
  CHECK(e.key() == "targets");
  e = error_of(spec_with("count: 12", "count: 0"));
  CHECK(e.key() == "count");
  e = error_of(spec_with("name: study", "name: ../up"));
  CHECK(e.key() == "name");
  e = error_of(spec_with("name: study", "name: " + std::string(101, 'a')));
  CHECK(e.key() == "name");
  CHECK_THAT(e.message(), Contains("at most 100 characters"));
  CHECK_NOTHROW(load(spec_with("name: study", "name: " + std::string(100, 'a'))));
  e = error_of(spec_with("after_cpa_s: 400", "after_cpa: 400"));
  CHECK(e.key() == "after_cpa");
  CHECK(e.line() == 15);
  e = error_of(
      spec_with("own_ship: {speed_kn: [10, 12],", "own_ship: {speed_kn: [10, 12], speed_mps: 5,"));
  CHECK(e.key() == "own_ship.speed_kn");
  e = error_of(
      spec_with("static_hazards: {count: [0, 2],", "static_hazards: {count: [0, 2], x: 1,"));
  CHECK(e.key() == "static_hazards.x");
  e = error_of(std::string(kSpec) + "base: no-such-file.yaml\n");
  CHECK(e.key() == "base");
  CHECK_THAT(e.message(), Contains("no-such-file.yaml"));
}

TEST_CASE("a base scenario gives every generated scenario its settings", "[generate][spec]") {
  const auto dir = vochart::test::temp_path("spec-base");
  std::filesystem::create_directories(dir);
  {
    std::ofstream base(dir / "base.yaml");
    base << "name: base\ncontrol_period_s: 0.2\navoidance: {margin_deg: 2}\n"
            "colreg: {well_clear_ratio: 1.5}\n"
            "own_ship: {name: Own, x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\n";
  }
  {
    std::ofstream spec(dir / "spec.yaml");
    spec << "count: 2\nbase: base.yaml\n";
  }
  const GeneratorSpec g = io::load_generator_spec_file(dir / "spec.yaml");
  CHECK(g.base.control_period_s == 0.2);
  const auto scenarios = generate_encounters(g);
  REQUIRE(scenarios.size() == 2);
  CHECK(scenarios[0].scenario.avoidance.margin_deg == 2.0);
  CHECK(scenarios[1].scenario.colreg.well_clear_ratio == 1.5);
  CHECK(scenarios[1].scenario.own_ship.name == "Own");
  std::filesystem::remove_all(dir);
}
