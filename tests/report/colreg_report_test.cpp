#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "report/report_fixture.hpp"
#include "support/paths.hpp"
#include "support/temp_path.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/colreg_text.hpp"
#include "vochart/report/scenario_page.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using vochart::test::count_of;

namespace {

SimResult paper_1() {
  return simulate(io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                         "/scenarios/tian2015-scenario1.yaml"));
}

// A crossing from starboard that nobody needs to avoid (DCPA 1.2 km): one encounter, every
// check passes.
SimResult clear_crossing() {
  return simulate(io::load_scenario_text(R"(name: clear
duration_s: 900
avoidance: {action_range_m: 3000}
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 2800, y_m: 4000, course_deg: 270, speed_mps: 6}
)",
                                         "clear.yaml"));
}

}  // namespace

TEST_CASE("the scenario page has a COLREG section with a row per check and a sentence per rule",
          "[report][colreg]") {
  const SimResult r = paper_1();
  report::ScenarioPage page;
  page.result = &r;
  const std::string html = report::render_scenario_page(page, report::load_templates(std::nullopt));
  CHECK_THAT(html, Contains("id=\"colreg\"") && Contains("href=\"#colreg\""));
  CHECK_THAT(html, Contains(report::colreg_summary(r)));
  const auto section = html.substr(html.find("id=\"colreg\""));
  CHECK(count_of(section.substr(0, section.find("</section>")), "<tr class=\"") ==
        r.colreg.checks());
  for (const char* rule : {"Rule 8</b>", "Rule 14</b>", "Rule 15</b>", "Rule 16</b>"})
    CHECK_THAT(section, Contains(rule));
  CHECK_THAT(section, Contains("head-on: alter course to starboard"));
  CHECK_THAT(section, Contains("<td>TS1</td><td>HO</td>"));
}

TEST_CASE("the COLREG words summarise and list the failures", "[report][colreg]") {
  const SimResult r = paper_1();
  const auto failures = report::colreg_failures(r);
  CHECK(failures.size() == r.colreg.failures());
  REQUIRE_FALSE(failures.empty());
  CHECK_THAT(failures.front(), Contains("Rule ") && Contains("TS"));
  CHECK_THAT(report::colreg_summary(r),
             Contains(std::to_string(r.colreg.checks()) + " rule checks for 2 targets"));
  CHECK(report::colreg_cell(r) == std::to_string(r.colreg.failures()) + " of " +
                                      std::to_string(r.colreg.checks()) + " failed");
  const SimResult clear = clear_crossing();
  INFO(report::colreg_summary(clear));
  CHECK(clear.colreg.targets[0].encounter() == EncounterType::CrossingGiveWay);
  CHECK(report::colreg_cell(clear) == "pass (" + std::to_string(clear.colreg.checks()) + ")");
  CHECK(report::colreg_failures(clear).empty());
  for (const char* rule : {"8", "13", "14", "15", "16", "17"})
    CHECK_FALSE(report::rule_meaning(rule).empty());
}

TEST_CASE("the batch index, summary and junit carry the COLREG review", "[report][colreg]") {
  const SimResult a = paper_1(), b = clear_crossing();
  const std::vector<report::BatchEntry> entries{{&a, "a.yaml", "a", "", 0.0},
                                                {&b, "b.yaml", "b", "", 0.0}};
  const std::string index =
      report::render_index_page(entries, report::load_templates(std::nullopt), "t", "v");
  CHECK_THAT(index, Contains("COLREG rule checks") && Contains(report::colreg_cell(a)) &&
                        Contains(report::colreg_cell(b)));
  const auto summary = nlohmann::json::parse(report::batch_summary_json(entries, "v"));
  CHECK(summary["scenarios"][0]["colreg"]["failed"] == a.colreg.failures());
  CHECK(summary["scenarios"][0]["targets"][0]["encounter"] == "HO");
  const std::string xml = report::junit_xml(entries);
  CHECK(count_of(xml, "<properties>") == 2);
  CHECK_THAT(xml, Contains("<property name=\"colreg.failed\" value=\"" +
                           std::to_string(a.colreg.failures()) + "\"/>"));
  CHECK_THAT(xml, Contains("name=\"colreg.TS1.HO.rule14\" value=\"pass"));
  CHECK(count_of(xml, "name=\"colreg.TS") == a.colreg.checks() + b.colreg.checks());
  const auto file = vochart::test::temp_path("junit-colreg.xml");
  std::ofstream(file) << xml;
  CHECK(std::system(("xmllint --noout " + file.string()).c_str()) == 0);
  std::filesystem::remove(file);
}

TEST_CASE("the parameters table names the policy that steered the run, with its own settings",
          "[report][colreg]") {
  for (const PolicyKind policy : {PolicyKind::NearestCurrent, PolicyKind::Colreg}) {
    Scenario s = io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                        "/scenarios/tian2015-scenario1.yaml");
    s.avoidance.policy = policy;
    const SimResult r = simulate(s);
    report::ScenarioPage page;
    page.result = &r;
    const std::string html =
        report::render_scenario_page(page, report::load_templates(std::nullopt));
    const bool colreg = policy == PolicyKind::Colreg;
    INFO((colreg ? "colreg" : "nearest-current"));
    CHECK_THAT(html, Contains(std::string("<tr><td>policy</td><td class=\"num\">") +
                              (colreg ? "colreg" : "nearest-current") + "</td>"));
    CHECK((html.find("<tr><td>least alteration</td>") != std::string::npos) == colreg);
    CHECK((html.find("<tr><td>route lookahead</td>") != std::string::npos) == colreg);
  }
}
