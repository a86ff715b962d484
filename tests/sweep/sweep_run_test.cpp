#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "support/cli_run.hpp"
#include "sweep_fixture.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/statistics.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/pipeline/sweep.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using test::fresh_dir;
using test::slurp;
namespace fs = std::filesystem;

namespace {

const report::Templates& templates() {
  static const report::Templates t = report::load_templates(std::nullopt);
  return t;
}

pipeline::SweepOutcome sweep(const fs::path& spec, const fs::path& out, std::size_t jobs = 2,
                             pipeline::Shard shard = {}, bool check = false) {
  pipeline::SweepSettings s;
  s.output_dir = out;
  s.jobs = jobs;
  s.shard = shard;
  s.check = check;
  return pipeline::run_sweep(spec.string(), s, templates());
}

std::string fixed(double x, int decimals) { return fmt::format("{:.{}f}", x, decimals); }

}  // namespace

TEST_CASE("a 2x2 grid x 50 seeds gives the rows of the same runs made one by one", "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-rows");
  const fs::path spec = test::write_study(dir, 50);
  const pipeline::SweepOutcome outcome = sweep(spec, dir / "out");
  CHECK(outcome.runs == 200);
  CHECK(outcome.cells == 4);
  const auto rows = test::read_runs(dir / "out/runs.csv");
  REQUIRE(rows.size() == 200);
  std::size_t violated = 0;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& row = rows[k];
    // Cell-major, seeds fastest, the last varied parameter fastest among the cells.
    const std::size_t cell = k / 50;
    CHECK(row.at("run") == std::to_string(k));
    CHECK(row.at("cell") == std::to_string(cell));
    CHECK(row.at("seed") == std::to_string(k % 50 + 1));
    CHECK(row.at("avoidance.action_range_m") == (cell < 2 ? "400" : "3000"));
    CHECK(row.at("safety_radius_m") == (cell % 2 == 0 ? "300" : "500"));
    // The run as `vochart simulate FILE --seed N --set ...` makes it (the same loader calls).
    const Scenario s = io::load_scenario_file(
        dir / "scenario.yaml",
        {{"seed", row.at("seed"), "--seed"},
         {"avoidance.action_range_m", row.at("avoidance.action_range_m"), "--set"},
         {"safety_radius_m", row.at("safety_radius_m"), "--set"}});
    const SimResult r = simulate(s);
    REQUIRE(r.verdict.tightest);
    const std::size_t t = *r.verdict.tightest;
    INFO("run " << k);
    CHECK(row.at("tightest_target") == s.targets[t].name);
    CHECK(row.at("min_distance_m") == fixed(r.outcomes[t].min_distance_m, 3));
    CHECK(row.at("closest_ratio") == fixed(r.outcomes[t].closest_ratio, 4));
    CHECK(row.at("verdict") == verdict_status_name(r.verdict.status));
    const bool any_violated = !r.verdict.violated.empty();
    CHECK(row.at("violated") == (any_violated ? "true" : "false"));
    violated += any_violated ? 1 : 0;
    CHECK(row.at("colreg_failed") == std::to_string(r.colreg.failures()));
    CHECK(row.at("max_cross_track_m") == fixed(r.route.max_cross_track_m, 3));
    std::optional<double> first;
    for (const TargetOutcome& o : r.outcomes)
      if (o.first_action_s) first = std::min(first.value_or(*o.first_action_s), *o.first_action_s);
    CHECK(row.at("first_action_s") == (first ? fixed(*first, 2) : ""));
  }
  // The late action range makes some runs enter the circle, the early one none.
  CHECK(violated > 0);
  CHECK(outcome.violated_runs == violated);
}

TEST_CASE("summary.json: per cell the counts, the Wilson interval and the quantiles of the rows",
          "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-summary");
  sweep(test::write_study(dir, 30), dir / "out");
  const auto rows = test::read_runs(dir / "out/runs.csv");
  const auto summary = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  CHECK(summary["runs"] == 120);
  CHECK(summary["parameters"] ==
        nlohmann::json::array({"avoidance.action_range_m", "safety_radius_m"}));
  REQUIRE(summary["cells"].size() == 4);
  for (std::size_t cell = 0; cell < 4; ++cell) {
    const auto& c = summary["cells"][cell];
    std::vector<double> distances;
    std::size_t violated = 0;
    for (const auto& row : rows) {
      if (row.at("cell") != std::to_string(cell)) continue;
      distances.push_back(std::stod(row.at("min_distance_m")));
      violated += row.at("violated") == "true" ? 1 : 0;
    }
    std::sort(distances.begin(), distances.end());
    INFO("cell " << cell);
    CHECK(c["runs"] == 30);
    CHECK(c["violated"] == violated);
    CHECK(c["violation_rate"].get<double>() ==
          Approx(static_cast<double>(violated) / 30.0).margin(1e-6));
    const ProportionInterval w = wilson_interval(violated, 30);
    CHECK(c["wilson_95"]["low"].get<double>() == Approx(w.low).margin(1e-6));
    CHECK(c["wilson_95"]["high"].get<double>() == Approx(w.high).margin(1e-6));
    CHECK(c["min_distance_m"]["min"].get<double>() == Approx(distances.front()).margin(1e-3));
    CHECK(c["min_distance_m"]["max"].get<double>() == Approx(distances.back()).margin(1e-3));
    // p5 of 30: h = 29 · 0.05 = 1.45, between the 2nd and 3rd smallest.
    CHECK(c["min_distance_m"]["p5"].get<double>() ==
          Approx(distances[1] + 0.45 * (distances[2] - distances[1])).margin(1e-3));
    CHECK(c["min_distance_m"]["median"].get<double>() ==
          Approx((distances[14] + distances[15]) / 2).margin(1e-3));
  }
  // The worst runs: smallest closest ratio first, each with the command that reproduces it.
  const auto& worst = summary["worst_runs"];
  REQUIRE(worst.size() == 20);
  for (std::size_t i = 1; i < worst.size(); ++i)
    CHECK(worst[i - 1]["closest_ratio"].get<double>() <= worst[i]["closest_ratio"].get<double>());
  const std::string command = worst[0]["command"];
  CHECK_THAT(command, Catch::StartsWith("vochart report " + (dir / "scenario.yaml").string()));
  CHECK_THAT(command, Catch::Contains("--seed " + std::to_string(worst[0]["seed"].get<int>())));
  CHECK_THAT(command, Catch::Contains("--set avoidance.action_range_m=400"));
}

TEST_CASE("sharded and merged equals the unsharded sweep byte for byte", "[sweep][shard]") {
  const fs::path dir = fresh_dir("sweep-shards");
  const fs::path spec = test::write_study(dir, 10);
  sweep(spec, dir / "whole", 1);
  for (std::size_t n : {1u, 2u, 3u, 7u}) {
    std::vector<fs::path> shards;
    std::size_t rows = 0;
    for (std::size_t k = 0; k < n; ++k) {
      shards.push_back(dir / fmt::format("n{}-{}", n, k));
      rows += sweep(spec, shards.back(), 2, {k, n}).runs;
    }
    CHECK(rows == 40);
    pipeline::SweepSettings s;
    s.output_dir = dir / fmt::format("merged-{}", n);
    std::reverse(shards.begin(), shards.end());  // any order
    pipeline::merge_sweeps(shards, s, templates());
    for (const std::string& f : test::sweep_files()) {
      INFO(n << " shards, " << f);
      CHECK(slurp(dir / fmt::format("merged-{}", n) / f) == slurp(dir / "whole" / f));
    }
  }
}

TEST_CASE("more shards than runs: empty shards merge into the unsharded sweep", "[sweep][shard]") {
  const fs::path dir = fresh_dir("sweep-many-shards");
  const fs::path spec = test::write_study(dir, 1);  // 4 runs
  sweep(spec, dir / "whole");
  std::vector<fs::path> shards;
  for (std::size_t k = 0; k < 6; ++k) {
    shards.push_back(dir / fmt::format("s{}", k));
    CHECK(sweep(spec, shards.back(), 1, {k, 6}).runs == (k < 4 ? 1u : 0u));
  }
  pipeline::SweepSettings s;
  s.output_dir = dir / "merged";
  pipeline::merge_sweeps(shards, s, templates());
  for (const std::string& f : test::sweep_files()) {
    INFO(f);
    CHECK(slurp(dir / "merged" / f) == slurp(dir / "whole" / f));
  }
}

TEST_CASE("a merge refuses missing, repeated and foreign shards", "[sweep][shard]") {
  const fs::path dir = fresh_dir("sweep-merge-errors");
  const fs::path spec = test::write_study(dir, 2);
  for (std::size_t k = 0; k < 3; ++k) sweep(spec, dir / fmt::format("s{}", k), 1, {k, 3});
  fs::create_directories(dir / "other");
  const fs::path other = test::write_study(dir / "other", 3);
  sweep(other, dir / "o1", 1, {1, 3});
  pipeline::SweepSettings s;
  s.output_dir = dir / "merged";
  auto error = [&](const std::vector<fs::path>& dirs) -> std::string {
    try {
      pipeline::merge_sweeps(dirs, s, templates());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK_THAT(error({dir / "s0", dir / "s2"}), Catch::Contains("missing shard 1"));
  CHECK_THAT(error({dir / "s0", dir / "s1", dir / "s1"}), Catch::Contains("given twice"));
  CHECK_THAT(error({dir / "s0", dir / "o1", dir / "s2"}), Catch::Contains("another spec"));
  CHECK_THAT(error({dir / "s0", dir / "nowhere", dir / "s2"}),
             Catch::Contains("not a folder vochart sweep wrote"));
  CHECK_FALSE(fs::exists(dir / "merged"));
}

TEST_CASE("a sweep gives the same bytes on one thread and on several", "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-threads");
  const fs::path spec = test::write_study(dir, 6);
  sweep(spec, dir / "one", 1);
  sweep(spec, dir / "two", 2);
  sweep(spec, dir / "two", 2);  // writing over an earlier sweep's folder
  for (const std::string& f : test::sweep_files()) {
    INFO(f);
    CHECK(slurp(dir / "one" / f) == slurp(dir / "two" / f));
  }
}

TEST_CASE("a bad value is refused before any run, located in the spec, nothing is written",
          "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-bad-value");
  test::write_study(dir, 3);
  std::ofstream(dir / "bad.sweep.yaml")
      << "scenarios: [scenario.yaml, missing.yaml]\nvary:\n  safety_radius_m: [300, -5]\n"
         "  targets[4].speed_kn: [5]\n";
  std::vector<std::string> lines;
  try {
    sweep(dir / "bad.sweep.yaml", dir / "out");
  } catch (const InputErrors& e) {
    lines = e.lines();
  }
  const std::string spec = (dir / "bad.sweep.yaml").string();
  REQUIRE(lines.size() == 1);  // the missing file stops the plan before the cells are loaded
  CHECK_THAT(lines[0], Catch::StartsWith(spec + ":1:28: key 'scenarios':"));
  CHECK_THAT(lines[0], Catch::Contains("missing.yaml"));
  // Every refused value once, at the value; the cells that load are not reported.
  std::ofstream(dir / "bad.sweep.yaml")
      << "scenarios: [scenario.yaml]\nvary:\n  safety_radius_m: [300, -5]\n"
         "  avoidance.policy: [nearest-current, bogus]\n";
  lines.clear();
  try {
    sweep(dir / "bad.sweep.yaml", dir / "out");
  } catch (const InputErrors& e) {
    lines = e.lines();
  }
  REQUIRE(lines.size() == 2);
  CHECK_THAT(lines[0], Catch::StartsWith(spec + ":4:39: key 'vary.avoidance.policy': bogus in "));
  CHECK_THAT(lines[0], Catch::Contains("unknown policy 'bogus'"));
  CHECK_THAT(lines[1], Catch::StartsWith(spec + ":3:26: key 'vary.safety_radius_m': -5 in "));
  CHECK_THAT(lines[1], Catch::Contains("greater than 0"));
  // A list index the scenario does not have, at the key.
  std::ofstream(dir / "bad.sweep.yaml")
      << "scenarios: [scenario.yaml]\nvary:\n  targets[4].speed_kn: [5]\n";
  lines.clear();
  try {
    sweep(dir / "bad.sweep.yaml", dir / "out");
  } catch (const InputErrors& e) {
    lines = e.lines();
  }
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::StartsWith(spec + ":3:25: key 'vary.targets[4].speed_kn': 5 in "));
  CHECK_THAT(lines[0], Catch::Contains("there is no targets[4] (the scenario has 2)"));
  CHECK_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("a varied key the scenario overrides is refused at the key, naming the scenario",
          "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-no-effect");
  test::write_study(dir, 2);
  // own.yaml: every target has its own radius_m, so safety_radius_m changes nothing there.
  std::string own = test::kSweepScenario;
  for (const std::string target : {"180, speed_mps: 6}", "270, speed_mps: 5}"}) {
    own.replace(own.find(target), target.size(),
                target.substr(0, target.size() - 1) + ", radius_m: 450}");
  }
  std::ofstream(dir / "own.yaml") << own;
  const auto refused = [&](const std::string& text) {
    std::ofstream(dir / "s.sweep.yaml") << text;
    std::vector<std::string> lines;
    try {
      sweep(dir / "s.sweep.yaml", dir / "out");
    } catch (const InputErrors& e) {
      lines = e.lines();
    }
    return lines;
  };
  const std::string spec = (dir / "s.sweep.yaml").string();
  auto lines = refused(
      "scenarios: [scenario.yaml, own.yaml]\nvary:\n  safety_radius_m: [300, 500]\n"
      "  avoidance.margin_deg: [1, 2]\n");
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::StartsWith(spec + ":3:3: key 'vary.safety_radius_m': every value "
                                                "gives the same scenario in "));
  CHECK_THAT(lines[0], Catch::EndsWith("own.yaml (the scenario sets a more specific key that "
                                       "overrides it)"));
  CHECK_FALSE(fs::exists(dir / "out"));
  // The specific key works; a key with effect in every scenario passes.
  CHECK(refused("scenarios: [own.yaml]\nvary:\n  targets[0].radius_m: [300, 500]\n").empty());
  CHECK(refused("scenarios: [scenario.yaml]\nvary:\n  safety_radius_m: [300, 500]\n").empty());
  // Drawn sets are judged where two share the other values: a list of one choice always does.
  lines = refused(
      "scenarios: [own.yaml]\nsample: {count: 6, seed: 3}\nvary:\n"
      "  safety_radius_m: [300, 500]\n  avoidance.margin_deg: [1]\n");
  REQUIRE(lines.size() == 1);
  CHECK_THAT(lines[0], Catch::Contains("key 'vary.safety_radius_m'"));
}

TEST_CASE("a sweep refuses an output folder another tool wrote", "[sweep][run]") {
  const fs::path dir = fresh_dir("sweep-foreign-folder");
  const fs::path spec = test::write_study(dir, 1);
  fs::create_directories(dir / "out");
  std::ofstream(dir / "out/notes.txt") << "keep me";
  CHECK_THROWS_WITH(sweep(spec, dir / "out"), Catch::Contains("not written by vochart sweep"));
  CHECK(slurp(dir / "out/notes.txt") == "keep me");
}

TEST_CASE("shards are K/N with K from 0", "[sweep][shard]") {
  CHECK(pipeline::parse_shard("0/4").index == 0);
  CHECK(pipeline::parse_shard("3/4").count == 4);
  for (const char* bad : {"4/4", "1/0", "-1/3", "1", "a/b", "1/2/3", "", "0/100001"}) {
    INFO(bad);
    CHECK_THROWS_WITH(pipeline::parse_shard(bad), Catch::Contains("want K/N"));
  }
}
