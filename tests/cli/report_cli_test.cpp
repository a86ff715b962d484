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
  // An older report: a figure the new one no longer draws.
  std::ofstream(dir / "out/tian2015-scenario1/frame-z.png") << "old";
  // A broken template fails the run after the figures are drawn: the old report must survive.
  fs::create_directories(dir / "tpl");
  std::ofstream(dir / "tpl/scenario.html.mustache") << "{{#unclosed}}";
  std::ofstream(dir / "tpl/index.html.mustache") << "";
  std::ofstream(dir / "tpl/style.css") << "";
  const Run bad = run_vochart(
      "report " + scenario_path("tian2015-scenario1.yaml") + " -o out --templates tpl", dir);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("scenario.html.mustache"));
  CHECK(slurp(dir / "out/tian2015-scenario1/frame-z.png") == "old");
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
  // A good run replaces it whole.
  REQUIRE(run_vochart("report " + scenario_path("tian2015-scenario1.yaml") + " -o out", dir)
              .exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "out/tian2015-scenario1/frame-z.png"));
  CHECK(fs::is_regular_file(dir / "out/tian2015-scenario1/index.html"));
  CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

TEST_CASE("report and batch refuse to replace a folder that holds what vochart did not write",
          "[cli][report][safety]") {
  const fs::path dir = fresh_dir("foreign");
  const std::string scenario = scenario_path("tian2015-scenario1.yaml");
  const fs::path target = dir / "out/tian2015-scenario1";
  // The user's file beside what vochart writes, at the top and in a subfolder.
  for (const std::string foreign : {"notes.txt", "mine/x.yaml"}) {
    INFO(foreign);
    fs::remove_all(dir / "out");
    fs::create_directories((target / foreign).parent_path());
    std::ofstream(target / "index.html") << "old page";
    std::ofstream(target / foreign) << "precious";
    for (const std::string& command :
         {"report " + scenario + " -o out", "batch " + scenario + " -o out"}) {
      INFO(command);
      const Run r = run_vochart(command, dir);
      CHECK(r.exit_code == 2);
      CHECK_THAT(r.err, Contains(fs::path(foreign).begin()->string()) &&
                            Contains("which vochart did not write") && Contains("-o"));
      CHECK(slurp(target / foreign) == "precious");
      CHECK(slurp(target / "index.html") == "old page");
      CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
    }
  }
  // A file of the report's name.
  fs::remove_all(dir / "out");
  fs::create_directories(dir / "out");
  std::ofstream(target) << "precious";
  const Run file = run_vochart("report " + scenario + " -o out", dir);
  CHECK(file.exit_code == 2);
  CHECK_THAT(file.err, Contains("exists and is not a folder"));
  CHECK(slurp(target) == "precious");
  // A scenario named like the folder it is read from, reported into the folder above.
  fs::create_directories(dir / "work/scenarios");
  std::string text = slurp(scenario);
  text.replace(text.find("name: tian2015-scenario1"), 24, "name: scenarios");
  std::ofstream(dir / "work/scenarios/my.yaml") << text;
  const Run own = run_vochart("report scenarios/my.yaml -o .", dir / "work");
  CHECK(own.exit_code == 2);
  CHECK_THAT(own.err, Contains("'my.yaml'"));
  CHECK(slurp(dir / "work/scenarios/my.yaml") == text);
  // What vochart wrote there, the player's frames too, is replaced.
  fs::remove_all(dir / "out");
  fs::create_directories(target / "frames");
  std::ofstream(target / "frames/0001.png") << "old";
  std::ofstream(target / "summary.json") << "{}";
  REQUIRE(run_vochart("report " + scenario + " -o out", dir).exit_code == 0);
  CHECK_FALSE(fs::exists(target / "frames"));
  CHECK(fs::is_regular_file(target / "index.html"));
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

TEST_CASE("report refuses a player spacing that would embed more frames than a page holds",
          "[cli][report][errors]") {
  const fs::path dir = fresh_dir("player-cap");
  const std::string paper = scenario_path("tian2015-scenario1.yaml");
  const Run r = run_vochart("report " + paper + " -o out --player-every 0.1", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("--player-every 0.1: tian2015-scenario1: 9001 frames over its 900 s, "
                             "more than the 720 a page embeds; take --player-every 1.3 or more, "
                             "or --frames-beside"));
  CHECK_FALSE(fs::exists(dir / "out/tian2015-scenario1"));
  fs::remove_all(dir);
}
