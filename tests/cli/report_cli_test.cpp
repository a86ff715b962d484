#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"

using namespace vochart::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

TEST_CASE("report writes one self-contained page with every figure and data file",
          "[cli][report]") {
  const fs::path dir = fresh_dir("report");
  const Run r = run_vochart("report " + scenario_path("tian2015-scenario1.yaml") + " -o out", dir);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("tian2015-scenario1: pass"));
  const fs::path page = dir / "out/tian2015-scenario1/index.html";
  const std::string html = slurp(page);
  CHECK(std::count(html.begin(), html.end(), '\n') > 50);
  CHECK_THAT(html, Contains("data:image/svg+xml;base64,"));
  // Times as docs/reports.md writes them, each number bound to its unit by no-break spaces.
  CHECK_THAT(html,
             Contains("(b) t\u00A0=\u00A01\u00A0min\u00A058\u00A0s\u00A0(118\u00A0s): the own ship "
                      "starts to alter course to starboard for TS1"));
  for (const char* f : {"frame-a.png", "frame-b.svg", "frame-c.pdf", "composite.svg",
                        "plot-course.pdf", "trajectory.csv", "events.json", "summary.json"}) {
    CHECK(fs::is_regular_file(dir / "out/tian2015-scenario1" / f));
    CHECK_THAT(html, Contains(std::string("href=\"") + f + "\""));
  }
  // Nothing but the page's folder is left: no staging or old folders.
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

TEST_CASE("batch writes index.html, summary.json and junit.xml and checks outcomes",
          "[cli][batch]") {
  const fs::path dir = fresh_dir("batch");
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in/collide.yaml") << kCollidingScenario;
  fs::copy_file(scenario_path("tian2015-scenario2.yaml"), dir / "in/paper2.yaml");
  const Run r = run_vochart("batch in -o out --jobs 2 --check", dir);
  CHECK(r.exit_code == 1);               // the colliding scenario fails the check
  CHECK_THAT(r.err, Contains("[2/2]"));  // progress, as plain lines when not on a terminal
  CHECK_THAT(r.out, Contains("2 scenarios, 1 failed"));
  const auto summary = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  CHECK(summary["scenarios_failed"] == 1);
  const std::string junit = slurp(dir / "out/junit.xml");
  CHECK_THAT(junit, Contains("tests=\"2\" failures=\"1\"") && Contains("name=\"collide\""));
  CHECK(std::system(("xmllint --noout '" + (dir / "out/junit.xml").string() + "'").c_str()) == 0);
  const std::string index = slurp(dir / "out/index.html");
  CHECK_THAT(index, Contains("href=\"collide/index.html\"") &&
                        Contains("href=\"tian2015-scenario2/index.html\""));
  CHECK_THAT(index, Contains("data:image/png;base64,"));  // thumbnails
  const Run one = run_vochart("batch in/paper2.yaml -o out2", dir);
  INFO(one.err);
  CHECK(one.exit_code == 0);
  fs::remove_all(dir);
}

TEST_CASE("a scenario name that climbs out of the folder stays inside the output folder",
          "[cli][report][safety]") {
  const fs::path dir = fresh_dir("climb");
  std::string text = kCollidingScenario;
  text.replace(text.find("name: collide"), 13, "name: \"../../x\"");
  fs::create_directories(dir / "a/b");
  std::ofstream(dir / "a/b/climb.yaml") << text;
  const Run r = run_vochart("report climb.yaml -o out", dir / "a/b");
  REQUIRE(r.exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "x"));
  CHECK_FALSE(fs::exists(dir / "a/x"));
  std::size_t pages = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "a/b/out"))
    pages += e.path().filename() == "index.html";
  CHECK(pages == 1);
  CHECK(fs::is_regular_file(dir / "a/b/out/_._.._x/index.html"));  // '/' to '_', no leading dot
  fs::remove_all(dir);
}

TEST_CASE("an existing report is replaced only when the new one is complete",
          "[cli][report][safety]") {
  const fs::path dir = fresh_dir("replace");
  fs::create_directories(dir / "out/tian2015-scenario1");
  std::ofstream(dir / "out/tian2015-scenario1/old.txt") << "old";
  // A broken template fails the run after the figures are drawn: the old report must survive.
  fs::create_directories(dir / "tpl");
  std::ofstream(dir / "tpl/scenario.html.mustache") << "{{#unclosed}}";
  std::ofstream(dir / "tpl/index.html.mustache") << "";
  std::ofstream(dir / "tpl/style.css") << "";
  const Run bad = run_vochart(
      "report " + scenario_path("tian2015-scenario1.yaml") + " -o out --templates tpl", dir);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("scenario.html.mustache"));
  CHECK(slurp(dir / "out/tian2015-scenario1/old.txt") == "old");
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
  // A good run replaces it whole.
  REQUIRE(run_vochart("report " + scenario_path("tian2015-scenario1.yaml") + " -o out", dir)
              .exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "out/tian2015-scenario1/old.txt"));
  CHECK(fs::is_regular_file(dir / "out/tian2015-scenario1/index.html"));
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

TEST_CASE("report refuses an unknown palette before writing anything", "[cli][report][errors]") {
  const fs::path dir = fresh_dir("palette");
  const Run r = run_vochart(
      "report " + scenario_path("tian2015-scenario1.yaml") + " -o out --palette neon", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("neon"));
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}
