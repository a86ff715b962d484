#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_run.hpp"
#include "support/paths.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

using namespace vochart::test;

namespace {

std::string scenario(const std::string& name) { return scenario_path(name); }

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("with no arguments vochart reports every embedded scenario into output/",
          "[cli][report]") {
  const fs::path dir = fresh_dir("default");
  const Run r = run_vochart("", dir);
  REQUIRE(r.exit_code == 0);
  for (const char* name : {"tian2015-scenario1", "tian2015-scenario2", "imazu-01", "imazu-22"}) {
    for (const char* file : {"trajectory.csv", "events.json", "summary.json", "index.html",
                             "frame-a.png", "frame-d.svg", "composite.pdf", "plot-range.png"}) {
      CHECK(fs::is_regular_file(dir / "output" / name / file));
    }
  }
  CHECK(fs::is_regular_file(dir / "output/index.html"));
  const auto batch = nlohmann::json::parse(slurp(dir / "output/summary.json"));
  CHECK(batch["scenarios_total"] == 24);
  const auto summary = nlohmann::json::parse(slurp(dir / "output/tian2015-scenario1/summary.json"));
  CHECK(summary["scenario"] == "tian2015-scenario1");
  REQUIRE(summary["targets"].size() == 2);
  for (const auto& t : summary["targets"]) {
    CHECK(t["min_distance_m"].get<double>() >= 500.0);
    CHECK(t["violated"] == false);
  }
  CHECK(summary["keyframes"].size() == 4);
  fs::remove_all(dir);
}

TEST_CASE("the default job writes where -o says, -o before a subcommand is refused", "[cli]") {
  const fs::path dir = fresh_dir("default-output");
  {
    std::ofstream taken(dir / "taken");  // a file where the folder would go: the job says so
  }
  const Run file = run_vochart("-o taken", dir);
  CHECK(file.exit_code == 2);
  CHECK(file.err == "vochart: error: taken: cannot create folder: Not a directory\n");
  CHECK_FALSE(fs::exists(dir / "output"));
  const Run misplaced = run_vochart("-o x report " + scenario("tian2015-scenario1.yaml"), dir);
  CHECK(misplaced.exit_code == 2);
  CHECK(misplaced.err ==
        "vochart: error: -o before report names the folder of the default job; put it after the "
        "subcommand (see vochart --help)\n");
  CHECK_FALSE(fs::exists(dir / "x"));
  CHECK_FALSE(fs::exists(dir / "output"));
  fs::remove_all(dir);
}

TEST_CASE("simulate writes into -o and the seed option changes the run", "[cli]") {
  const fs::path dir = fresh_dir("seed");
  REQUIRE(run_vochart("simulate " + scenario("tian2015-scenario1.yaml") + " -o a", dir).exit_code ==
          0);
  REQUIRE(run_vochart("simulate " + scenario("tian2015-scenario1.yaml") + " -o b --seed 1", dir)
              .exit_code == 0);
  REQUIRE(run_vochart("simulate " + scenario("tian2015-scenario1.yaml") + " -o c --seed 2", dir)
              .exit_code == 0);
  const std::string a = slurp(dir / "a/tian2015-scenario1/trajectory.csv");
  CHECK(a == slurp(dir / "b/tian2015-scenario1/trajectory.csv"));
  CHECK(a != slurp(dir / "c/tian2015-scenario1/trajectory.csv"));
  CHECK(nlohmann::json::parse(slurp(dir / "c/tian2015-scenario1/summary.json"))["seed"] == 2);
  fs::remove_all(dir);
}

TEST_CASE("the seed option is read as the file's seed is: a whole number of 19 digits at most",
          "[cli][errors]") {
  const fs::path dir = fresh_dir("seed-bad");
  const std::string paper = scenario("tian2015-scenario1.yaml");
  // Negative numbers would wrap round as unsigned ones, hex is not a scenario's number, and 20
  // digits pass every seed.
  for (const char* seed : {"-5", "-18446744073709551615", "0x10", "10000000000000000000",
                           "18446744073709551616", "1.5"}) {
    INFO(seed);
    const Run r = run_vochart("simulate " + paper + " -o a --seed " + seed, dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains(std::string("--seed ") + seed +
                               ": key 'seed': expected a whole "
                               "number from 0 to "
                               "9999999999999999999") &&
                          Contains(std::string("found '") + seed + "'"));
    CHECK_FALSE(fs::exists(dir / "a"));
  }
  REQUIRE(run_vochart("simulate " + paper + " -o a --seed 9999999999999999999", dir).exit_code ==
          0);
  CHECK(slurp(dir / "a/tian2015-scenario1/summary.json").find("9999999999999999999") !=
        std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("render --frames refuses what is not a time in seconds, and writes nothing",
          "[cli][errors]") {
  const fs::path dir = fresh_dir("frames-bad");
  const std::string paper = scenario("tian2015-scenario1.yaml");
  for (const char* frames : {"nan", "10,inf", "-1", "10,x", "", "10,,20"}) {
    INFO("'" << frames << "'");
    const Run r = run_vochart("render " + paper + " -o a --frames '" + frames + "'", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("is not a time in seconds"));
    CHECK_FALSE(fs::exists(dir / "a"));
  }
  const Run down = run_vochart("render " + paper + " -o a --frames 20,10", dir);
  CHECK(down.exit_code == 2);
  CHECK_THAT(down.err, Contains("--frames: times must increase"));
  fs::remove_all(dir);
}

TEST_CASE("the set option changes a scenario key by its path and the outputs record it",
          "[cli][set]") {
  const fs::path dir = fresh_dir("set");
  const std::string paper = scenario("tian2015-scenario1.yaml");
  REQUIRE(run_vochart("simulate " + paper + " -o a", dir).exit_code == 0);
  REQUIRE(run_vochart("simulate " + paper + " -o b --set safety_radius_m=700 --seed 4", dir)
              .exit_code == 0);
  const auto a = nlohmann::json::parse(slurp(dir / "a/tian2015-scenario1/summary.json"));
  const auto b = nlohmann::json::parse(slurp(dir / "b/tian2015-scenario1/summary.json"));
  CHECK(a["targets"][0]["radius_m"] == 500.0);
  CHECK(b["targets"][0]["radius_m"] == 700.0);
  CHECK(b["seed"] == 4);
  CHECK(b["parameters"]["overrides"] == nlohmann::json::array({"seed=4", "safety_radius_m=700"}));
  CHECK(a["parameters"]["overrides"].empty());
  // A bad override is an input error naming the option; nothing is written.
  const Run bad = run_vochart("simulate " + paper + " -o c --set avoidance.margin_deg=0", dir);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Contains("--set avoidance.margin_deg=0: key 'avoidance.margin_deg'"));
  CHECK_FALSE(fs::exists(dir / "c"));
  const Run malformed = run_vochart("simulate " + paper + " -o c --set margin", dir);
  CHECK(malformed.exit_code == 2);
  CHECK_THAT(malformed.err, Contains("want KEY=VALUE"));
  fs::remove_all(dir);
}

TEST_CASE("the check option exits 1 when a distance falls below R, 0 when none does",
          "[cli][check]") {
  const fs::path dir = fresh_dir("check");
  std::ofstream(dir / "collide.yaml") << kCollidingScenario;
  const Run bad = run_vochart("simulate collide.yaml --check -o out", dir);
  CHECK(bad.exit_code == 1);
  CHECK_THAT(bad.err, Contains("check failed") && Contains("TS1"));
  CHECK(fs::is_regular_file(dir / "out/collide/summary.json"));  // the evidence is written
  CHECK(run_vochart("simulate collide.yaml -o out", dir).exit_code == 0);  // without --check
  CHECK(run_vochart("simulate " + scenario("tian2015-scenario1.yaml") + " --check -o out", dir)
            .exit_code == 0);
  fs::remove_all(dir);
}

TEST_CASE("a bad scenario exits 2 with one line per error and writes nothing", "[cli][errors]") {
  const fs::path dir = fresh_dir("bad");
  std::ofstream(dir / "bad.yaml")
      << "name: x\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: -3}\n";
  const Run r =
      run_vochart("simulate " + scenario("tian2015-scenario1.yaml") + " bad.yaml -o out", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("bad.yaml:2:") && Contains("own_ship.speed_mps"));
  CHECK(lines(r.err) == 2);  // the error, then "nothing was written"
  CHECK_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST_CASE("validate reports each file and exits 2 on errors", "[cli][errors]") {
  const fs::path dir = fresh_dir("validate");
  CHECK(run_vochart("validate " + std::string(vochart::test::source_dir()) + "/scenarios", dir)
            .exit_code == 0);
  std::ofstream(dir / "empty.yaml") << "";
  const Run r = run_vochart("validate empty.yaml", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("empty.yaml: the file is empty"));
  fs::remove_all(dir);
}

TEST_CASE("usage errors exit 2, help and version exit 0", "[cli]") {
  const fs::path dir = fresh_dir("usage");
  const Run unknown = run_vochart("--frobnicate", dir);
  CHECK(unknown.exit_code == 2);
  CHECK(lines(unknown.err) == 1);
  CHECK(run_vochart("simulate", dir).exit_code == 2);  // a scenario is required
  CHECK(run_vochart("simulate missing.yaml", dir).exit_code == 2);
  const Run help = run_vochart("--help", dir);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Contains("simulate") && Contains("validate"));
  const Run version = run_vochart("--version", dir);
  CHECK(version.exit_code == 0);
  CHECK_THAT(version.out, Contains("vochart 0."));
  fs::remove_all(dir);
}
