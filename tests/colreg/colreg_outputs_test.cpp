#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/paths.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/result_writer.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using Catch::Matchers::Contains;

namespace {

Scenario paper_scenario_1() {
  return io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                "/scenarios/tian2015-scenario1.yaml");
}

const char* kWithColreg = R"(name: c
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
colreg:
  head_on_sector_deg: 10
  risk_tcpa_s: 600
  well_clear_ratio: 1.5
)";

ScenarioError error_of(const std::string& text) {
  try {
    io::load_scenario_text(text, "c.yaml");
  } catch (const ScenarioError& e) {
    return e;
  }
  FAIL("no error for:\n" << text);
  throw std::logic_error("unreachable");
}

}  // namespace

TEST_CASE("the colreg block overrides the named thresholds and keeps the rest",
          "[colreg][loader]") {
  const Scenario s = io::load_scenario_text(kWithColreg, "c.yaml");
  CHECK(s.colreg.head_on_sector_deg == 10.0);
  CHECK(s.colreg.risk_tcpa_s == 600.0);
  CHECK(s.colreg.well_clear_ratio == 1.5);
  CHECK(s.colreg.overtaking_abaft_beam_deg == ColregSettings{}.overtaking_abaft_beam_deg);
  CHECK(io::load_scenario_text("name: d\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\n",
                               "d.yaml")
            .colreg == ColregSettings{});
}

TEST_CASE("mistakes in the colreg block are located by file, line, column and key",
          "[colreg][loader][errors]") {
  std::string text = kWithColreg;
  const ScenarioError unknown = error_of(text + "  head_on_deg: 5\n");
  CHECK(unknown.line() == 7);
  CHECK(unknown.key() == "colreg.head_on_deg");
  CHECK_THAT(unknown.message(), Contains("unknown key") && Contains("head_on_sector_deg"));

  text.replace(text.find("1.5"), 3, "0.9");
  const ScenarioError ratio = error_of(text);
  CHECK(ratio.line() == 6);
  CHECK(ratio.column() == 21);
  CHECK(ratio.key() == "colreg.well_clear_ratio");
  CHECK_THAT(ratio.message(), Contains("greater than 1"));

  const ScenarioError sector = error_of(
      "name: c\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\n"
      "colreg: {head_on_sector_deg: 95}\n");
  CHECK(sector.key() == "colreg.head_on_sector_deg");
  const ScenarioError type = error_of(
      "name: c\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\n"
      "colreg: {risk_dcpa_m: far}\n");
  CHECK_THAT(type.message(), Contains("expected a number"));
}

TEST_CASE("summary.json carries each target's encounter and rule checks, and the thresholds",
          "[colreg][writer]") {
  const SimResult r = simulate(paper_scenario_1());
  const auto doc = nlohmann::json::parse(io::summary_json(r, "0"));
  const auto& ts1 = doc["targets"][0];
  CHECK(ts1["encounter"] == "HO");
  CHECK(doc["targets"][1]["encounter"] == "CR-GW");
  CHECK(ts1["first_action"]["turn"] == "starboard");
  CHECK(ts1["first_action"]["t_s"].get<double>() == Approx(118.0).margin(1.0));
  REQUIRE(ts1["encounters"].size() == 1);
  CHECK(ts1["encounters"][0]["type"] == "HO");
  REQUIRE(!ts1["colreg"].empty());
  std::size_t checks = 0, failed = 0;
  for (const auto& target : doc["targets"]) {
    for (const auto& c : target["colreg"]) {
      ++checks;
      failed += c["verdict"] == "fail" ? 1 : 0;
      CHECK((c["verdict"] == "pass" || c["verdict"] == "fail"));
      CHECK(c["score"].get<double>() >= 0.0);
      CHECK(c["score"].get<double>() <= 1.0);
      for (const char* key : {"rule", "t_s", "value", "threshold", "unit", "text"})
        CHECK(c.contains(key));
    }
  }
  CHECK(doc["colreg"]["checks"] == checks);
  CHECK(doc["colreg"]["failed"] == failed);
  CHECK(doc["parameters"]["colreg"]["head_on_sector_deg"] == 6.0);
  CHECK(doc["parameters"]["colreg"].size() == kColregParameters.size());
}

TEST_CASE("trajectory.csv has an encounter column per target holding the tracked type",
          "[colreg][writer]") {
  const SimResult r = simulate(paper_scenario_1());
  std::istringstream csv(io::trajectory_csv(r));
  std::string header, line;
  std::getline(csv, header);
  CHECK_THAT(header, Contains("TS1_encounter") && Contains("TS2_encounter"));
  const auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::istringstream in(text);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  const std::vector<std::string> names = split(header);
  const auto column = static_cast<std::size_t>(
      std::find(names.begin(), names.end(), "TS1_encounter") - names.begin());
  REQUIRE(column < names.size());
  std::vector<std::string> seen;
  std::size_t row = 0;
  const auto every =
      static_cast<std::size_t>(r.scenario.output_interval_s / r.scenario.control_period_s);
  while (std::getline(csv, line)) {
    const std::vector<std::string> cells = split(line);
    REQUIRE(cells.size() == names.size());
    CHECK(cells[column] == encounter_name(r.colreg.targets[0].held[row * every]));
    if (seen.empty() || seen.back() != cells[column]) seen.push_back(cells[column]);
    ++row;
  }
  // TS1 is held head-on from the start until passed, then none.
  CHECK(seen == std::vector<std::string>{"HO", "none"});
}

TEST_CASE("events.json records when each encounter is fixed and passed", "[colreg][writer]") {
  const SimResult r = simulate(paper_scenario_1());
  const auto doc = nlohmann::json::parse(io::events_json(r));
  std::vector<std::string> fixed, passed;
  double last_t = -1.0;
  for (const auto& e : doc["events"]) {
    CHECK(e["t_s"].get<double>() >= last_t);
    last_t = e["t_s"].get<double>();
    if (e["kind"] == "encounter")
      fixed.push_back(e["target"].get<std::string>() + " " + e["encounter"].get<std::string>());
    if (e["kind"] == "encounter_passed") passed.push_back(e["target"].get<std::string>());
  }
  CHECK(fixed == std::vector<std::string>{"TS1 HO", "TS2 CR-GW"});
  CHECK(passed == std::vector<std::string>{"TS1", "TS2"});
}
