#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "support/paths.hpp"
#include "sweep/sweep_fixture.hpp"

using namespace vochart::test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

bool well_formed(const fs::path& xml) {
  return std::system(("xmllint --noout '" + xml.string() + "' 2>/dev/null").c_str()) == 0;
}

}  // namespace

TEST_CASE("sweep rows equal vochart simulate --seed --set of the same runs", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-simulate");
  write_study(dir, 5);
  const Run r = run_vochart("sweep study.sweep.yaml -o out -j 2", dir);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("20 runs in 4 cells"));
  const auto rows = read_runs(dir / "out/runs.csv");
  REQUIRE(rows.size() == 20);
  for (std::size_t k : {0u, 7u, 13u, 19u}) {
    const auto& row = rows[k];
    const std::string out = "sim" + std::to_string(k);
    REQUIRE(
        run_vochart("simulate scenario.yaml --seed " + row.at("seed") +
                        " --set avoidance.action_range_m=" + row.at("avoidance.action_range_m") +
                        " --set safety_radius_m=" + row.at("safety_radius_m") + " -o " + out,
                    dir)
            .exit_code == 0);
    const auto summary = nlohmann::json::parse(slurp(dir / out / "sweep-test/summary.json"));
    INFO("run " << k);
    CHECK(summary["tightest_target"] == row.at("tightest_target"));
    for (const auto& t : summary["targets"]) {
      if (t["name"] != row.at("tightest_target")) continue;
      CHECK(t["min_distance_m"].get<double>() == std::stod(row.at("min_distance_m")));
      CHECK(t["closest_ratio"].get<double>() == std::stod(row.at("closest_ratio")));
    }
    CHECK(summary["verdict"] == row.at("verdict"));
    CHECK(summary["colreg"]["failed"] == std::stoi(row.at("colreg_failed")));
  }
}

TEST_CASE("the worst run's command reproduces it as a report", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-reproduce");
  write_study(dir, 3);
  REQUIRE(run_vochart("sweep study.sweep.yaml -o out", dir).exit_code == 0);
  const auto summary = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  const auto& worst = summary["worst_runs"][0];
  const std::string command = worst["command"];
  REQUIRE_THAT(command, StartsWith("vochart report "));
  const Run report = run_vochart(command.substr(std::string("vochart ").size()) + " -o again", dir);
  REQUIRE(report.exit_code == 0);
  const auto again = nlohmann::json::parse(slurp(dir / "again/sweep-test/summary.json"));
  for (const auto& t : again["targets"]) {
    if (t["name"] == worst["tightest_target"])
      CHECK(t["min_distance_m"].get<double>() == worst["min_distance_m"].get<double>());
  }
  // The report page embeds the worst runs' key frames and the study figures.
  const std::string index = slurp(dir / "out/index.html");
  CHECK(count(index, "<figure id=") >= 2 + 5);
  CHECK_THAT(index, Contains(command));
  CHECK_THAT(index, Contains("script-src 'sha256-"));
}

TEST_CASE("sweep --check exits 1 when a cell's rate or its upper Wilson bound passes the threshold",
          "[cli][sweep][check]") {
  const fs::path dir = fresh_dir("sweep-cli-check");
  // The late action range (400 m) makes runs enter the circle; the early one (3000 m) does not.
  write_study(dir, 4, "check: {max_violation_rate: 1.0}\n");
  const Run pass = run_vochart("sweep study.sweep.yaml -o out --check", dir);
  CHECK(pass.exit_code == 0);
  CHECK_THAT(pass.out, Contains("check failed in 0 cells"));
  REQUIRE(well_formed(dir / "out/junit.xml"));
  const std::string junit = slurp(dir / "out/junit.xml");
  CHECK(count(junit, "<testcase ") == 4);
  CHECK(count(junit, "<failure ") == 0);
  // Without --check the same spec writes no junit.xml and always exits 0.
  CHECK(run_vochart("sweep study.sweep.yaml -o plain", dir).exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "plain/junit.xml"));

  write_study(dir, 4, "check: {max_violation_rate: 0.0}\n");
  const Run strict = run_vochart("sweep study.sweep.yaml -o out --check", dir);
  CHECK(strict.exit_code == 1);
  const auto summary = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  std::size_t failed = 0;
  for (const auto& c : summary["cells"]) {
    CHECK((c["check"]["verdict"] == "fail") == (c["violated"].get<int>() > 0));
    failed += c["check"]["verdict"] == "fail" ? 1 : 0;
  }
  CHECK(failed >= 1);
  CHECK(failed < 4);
  CHECK(summary["check"]["cells_failed"] == failed);
  REQUIRE(well_formed(dir / "out/junit.xml"));
  CHECK(count(slurp(dir / "out/junit.xml"), "<failure ") == failed);

  // With 4 runs a cell without violations still has an upper Wilson bound of 0.49: the bound
  // fails every cell where the rate alone would not.
  write_study(dir, 4, "check: {max_violation_rate: 0.45, statistic: wilson_upper}\n");
  CHECK(run_vochart("sweep study.sweep.yaml -o out --check", dir).exit_code == 1);
  CHECK(count(slurp(dir / "out/junit.xml"), "<failure ") == 4);
  write_study(dir, 4, "check: {max_violation_rate: 0.45}\n");
  const auto rate_only = run_vochart("sweep study.sweep.yaml -o out --check", dir);
  const auto cells = nlohmann::json::parse(slurp(dir / "out/summary.json"))["cells"];
  bool any_over = false;
  for (const auto& c : cells) any_over = any_over || c["violation_rate"].get<double>() > 0.45;
  CHECK(rate_only.exit_code == (any_over ? 1 : 0));
}

TEST_CASE("junit.xml stays well-formed and deterministic for hostile study names",
          "[cli][sweep][check]") {
  const fs::path dir = fresh_dir("sweep-cli-junit");
  write_study(dir, 2, "check: {max_violation_rate: 0.0}\n");
  std::string spec = slurp(dir / "study.sweep.yaml");
  spec.replace(0, spec.find('\n'), "title: \"<b>&'\\\" ]]> ünï\"\nname: \"a<&>b\"");
  std::ofstream(dir / "study.sweep.yaml") << spec;
  REQUIRE(run_vochart("sweep study.sweep.yaml -o out --check", dir).exit_code == 1);
  CHECK(well_formed(dir / "out/junit.xml"));
  const std::string first = slurp(dir / "out/junit.xml");
  REQUIRE(run_vochart("sweep study.sweep.yaml -o out --check -j 1", dir).exit_code == 1);
  CHECK(slurp(dir / "out/junit.xml") == first);
  const std::string index = slurp(dir / "out/index.html");
  CHECK_THAT(index, !Contains("<b>&"));
}

TEST_CASE("a bad spec is one located error, exit 2, and nothing written", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-bad");
  write_study(dir, 2);
  std::ofstream(dir / "bad.sweep.yaml")
      << "scenarios: [scenario.yaml]\nvary:\n  safety_radius_m: [300, 0]\n";
  const Run r = run_vochart("sweep bad.sweep.yaml -o out", dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, StartsWith("vochart: error: bad.sweep.yaml:3:26: key 'vary.safety_radius_m': "
                               "0 in scenario.yaml: radius must be greater than 0\n"));
  CHECK_FALSE(fs::exists(dir / "out"));
  CHECK(run_vochart("sweep study.sweep.yaml --shard 4/4", dir).exit_code == 2);
  CHECK(run_vochart("merge -o m", dir).exit_code == 2);
}

TEST_CASE("progress in a log is a line per tenth of the sweep, not one per run", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-progress");
  write_study(dir, 10);
  const Run r = run_vochart("sweep study.sweep.yaml -o out", dir);
  REQUIRE(r.exit_code == 0);
  const std::size_t lines = count(r.err, "vochart: sweep ");
  CHECK(lines >= 10);
  CHECK(lines <= 12);
  CHECK_THAT(r.err, Contains("vochart: sweep 40/40"));
}

TEST_CASE("folders of scenarios skip study specs, which sweep reads", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-folders");
  fs::create_directories(dir / "set/studies");
  std::ofstream(dir / "set/one.yaml") << kSweepScenario;
  std::ofstream(dir / "set/studies/s.sweep.yaml") << "scenarios: [..]\nseeds: [1, 2]\n";
  const Run validate = run_vochart("validate set", dir);
  CHECK(validate.exit_code == 0);
  CHECK(count(validate.out, ": ok") == 1);
  const Run sweep = run_vochart("sweep set/studies/s.sweep.yaml -o out", dir);
  CHECK(sweep.exit_code == 0);
  CHECK_THAT(sweep.out, Contains("2 runs in 1 cells"));
  // An embedded scenario by its file name, as the reproduction commands of embedded runs use it.
  const Run embedded = run_vochart("simulate embedded:imazu-01.yaml --seed 3 -o e", dir);
  CHECK(embedded.exit_code == 0);
  CHECK(fs::exists(dir / "e/imazu-01/summary.json"));
  CHECK(run_vochart("simulate embedded:nope.yaml -o e", dir).exit_code == 2);
}

TEST_CASE("a sweep takes a folder of generated encounters: one cell per scenario and set",
          "[cli][sweep][generate]") {
  const fs::path dir = fresh_dir("sweep-cli-generated");
  std::ofstream(dir / "gen.yaml") << "name: g\nseed: 11\ncount: 5\ntypes: [mixed]\ntargets: 1\n"
                                     "tcpa_s: [700, 900]\n";
  REQUIRE(run_vochart("generate gen.yaml -o set", dir).exit_code == 0);
  std::ofstream(dir / "study.sweep.yaml")
      << "scenarios: [set]\nseeds: [4, 9]\nvary:\n  safety_radius_m: [400, 600]\n";
  // Generated targets carry their own radius_m, which hides safety_radius_m: refused, not run.
  const Run hidden = run_vochart("sweep study.sweep.yaml -o out", dir);
  CHECK(hidden.exit_code == 2);
  CHECK_THAT(hidden.err, Contains("study.sweep.yaml:4:3: key 'vary.safety_radius_m': every value "
                                  "gives the same scenario in set/g-001.yaml"));
  CHECK_FALSE(fs::exists(dir / "out"));
  std::ofstream(dir / "study.sweep.yaml")
      << "scenarios: [set]\nseeds: [4, 9]\nvary:\n  targets[0].radius_m: [400, 600]\n";
  const Run r = run_vochart("sweep study.sweep.yaml -o out -j 2", dir);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Contains("20 runs in 10 cells"));
  const auto manifest = nlohmann::json::parse(slurp(dir / "set/generated.json"));
  const auto rows = read_runs(dir / "out/runs.csv");
  REQUIRE(rows.size() == 20);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    INFO("run " << k);
    // Scenario-major in file order, then parameter set, seeds fastest.
    const auto& generated = manifest["scenarios"][k / 4];
    CHECK(row.at("file") == "set/" + generated["file"].get<std::string>());
    CHECK(row.at("scenario") == generated["name"]);
    CHECK(row.at("seed") == (k % 2 == 0 ? "4" : "9"));
    CHECK(row.at("targets[0].radius_m") == (k % 4 < 2 ? "400" : "600"));
    CHECK(std::stod(row.at("radius_m")) == std::stod(row.at("targets[0].radius_m")));
    // The type the generator aimed at is the one the sweep's run fixed.
    const auto& target = generated["targets"][0];
    CHECK(row.at("encounters") ==
          target["name"].get<std::string>() + " " + target["encounter"].get<std::string>());
  }
}

TEST_CASE("every shipped study loads with every scenario and value it names", "[cli][sweep]") {
  const fs::path dir = fresh_dir("sweep-cli-studies");
  std::size_t studies = 0;
  for (const auto& e :
       fs::directory_iterator(fs::path(vochart::test::source_dir()) / "scenarios/studies")) {
    if (e.path().string().find(".sweep.yaml") == std::string::npos) continue;
    ++studies;
    INFO(e.path());
    // The largest shard count runs run 0 alone, but the whole plan is validated first.
    const std::string out = "out" + std::to_string(studies);
    const Run r = run_vochart("sweep " + e.path().string() + " --shard 0/100000 -o " + out, dir);
    REQUIRE(r.exit_code == 0);
    CHECK_THAT(r.out, StartsWith("1 runs of "));
    const auto summary = nlohmann::json::parse(slurp(dir / out / "summary.json"));
    if (e.path().filename() == "tian2015-radius.sweep.yaml") {
      CHECK(summary["runs_total"] == 6000);
      CHECK(summary["cells"].size() == 6);
    }
  }
  CHECK(studies >= 1);
}
