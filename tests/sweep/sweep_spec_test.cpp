#include "vochart/io/sweep_spec.hpp"

#include <catch2/catch.hpp>
#include <set>

#include "vochart/core/errors.hpp"

using namespace vochart;

namespace {

io::SweepSpec load(const std::string& text) {
  return io::load_sweep_spec_text(text, "study.sweep.yaml", "studies");
}

// The message of the error loading `text` gives, or "" when it loads.
std::string error_of(const std::string& text) {
  try {
    load(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a spec names scenarios, seeds and a grid, paths resolve against its folder",
          "[sweep][spec]") {
  const io::SweepSpec s = load(R"(title: R and margin
scenarios: [../scenarios/tian2015-scenario1.yaml, embedded, "embedded:imazu-01.yaml", /abs/x.yaml]
seeds: {from: 5, count: 3}
vary:
  safety_radius_m: [400, 500, 600]
  avoidance.margin_deg: [0.5, 1.0]
check: {max_violation_rate: 0.02, statistic: wilson_upper, colreg: true}
)");
  CHECK(s.name == "study");
  CHECK(s.title == "R and margin");
  REQUIRE(s.scenarios.size() == 4);
  CHECK(s.scenarios[0].path == "scenarios/tian2015-scenario1.yaml");
  CHECK(s.scenarios[1].path == "embedded");
  CHECK(s.scenarios[2].path == "embedded:imazu-01.yaml");
  CHECK(s.scenarios[3].path == "/abs/x.yaml");
  CHECK(s.scenarios[0].mark.line == 2);
  CHECK(s.seeds == std::vector<std::uint64_t>{5, 6, 7});
  REQUIRE(s.parameters.size() == 2);
  CHECK(s.parameters[1].path == "avoidance.margin_deg");
  CHECK(s.parameters[1].values[1].text == "1.0");
  CHECK(s.parameters[0].values[2].mark.line == 5);
  CHECK(s.check_given);
  CHECK(s.check.max_violation_rate == 0.02);
  CHECK(s.check.wilson_upper);
  CHECK(s.check.colreg);
  const auto sets = io::parameter_sets(s);
  REQUIRE(sets.size() == 6);  // the last parameter varies fastest
  CHECK(sets[0] == std::vector<std::string>{"400", "0.5"});
  CHECK(sets[1] == std::vector<std::string>{"400", "1.0"});
  CHECK(sets[5] == std::vector<std::string>{"600", "1.0"});
}

TEST_CASE("a spec without vary runs one parameter set, seeds as a list or one number",
          "[sweep][spec]") {
  const io::SweepSpec s = load("scenarios: a.yaml\nseeds: [9, 3, 12]\n");
  CHECK(s.seeds == std::vector<std::uint64_t>{9, 3, 12});
  CHECK(io::parameter_sets(s) == std::vector<std::vector<std::string>>{{}});
  CHECK(load("scenarios: [a.yaml]\nseeds: 42\n").seeds == std::vector<std::uint64_t>{42});
  CHECK(load("scenarios: [a.yaml]\n").seeds == std::vector<std::uint64_t>{1});
}

TEST_CASE("sample draws the same parameter sets every time, within the ranges and choices",
          "[sweep][spec]") {
  const std::string text = R"(scenarios: [a.yaml]
sample: {count: 200, seed: 7}
vary:
  safety_radius_m: {min: 300, max: 700}
  targets[0].speed_kn: {min: 8, max: 12, integer: true}
  avoidance.policy: [nearest-current, colreg]
)";
  const auto sets = io::parameter_sets(load(text));
  REQUIRE(sets.size() == 200);
  CHECK(sets == io::parameter_sets(load(text)));
  std::set<std::string> policies, speeds;
  for (const auto& set : sets) {
    const double r = std::stod(set[0]);
    CHECK(r >= 300.0);
    CHECK(r <= 700.0);
    speeds.insert(set[1]);
    policies.insert(set[2]);
  }
  CHECK(speeds == std::set<std::string>{"8", "9", "10", "11", "12"});
  CHECK(policies == std::set<std::string>{"nearest-current", "colreg"});
  const std::string other_seed =
      text.substr(0, text.find("seed: 7")) + "seed: 8" + text.substr(text.find("seed: 7") + 7);
  CHECK(io::parameter_sets(load(other_seed)) != sets);
}

TEST_CASE("every spec mistake is one located error naming the key", "[sweep][spec]") {
  struct Case {
    const char* text;
    const char* expected;
  };
  const Case cases[] = {
      {"seeds: 1\n", "study.sweep.yaml:1:1: key 'scenarios': missing"},
      {"scenarios: []\n", "study.sweep.yaml:1:12: key 'scenarios': name at least one"},
      {"scenarios: [a.yaml]\nseed: 3\n", "study.sweep.yaml:2:1: key 'seed': unknown key"},
      {"scenarios: [a.yaml]\nseeds: {from: 1, count: 0}\n",
       "study.sweep.yaml:2:25: key 'seeds.count': must be from 1 to 10000000"},
      {"scenarios: [a.yaml]\nseeds: {from: 1}\n", "key 'seeds.count': missing"},
      // The last seed must be one a scenario can hold: no run starts that a later row refuses.
      {"scenarios: [a.yaml]\nseeds: {from: 9999999999999999998, count: 5}\n",
       "study.sweep.yaml:2:15: key 'seeds.from': the last seed, from + count - 1, must not pass "
       "9999999999999999999"},
      {"scenarios: [a.yaml]\nseeds: [1, 2, 1]\n",
       "study.sweep.yaml:2:15: key 'seeds[2]': seed 1 is listed twice"},
      {"scenarios: [a.yaml]\nseeds: [-3]\n", "key 'seeds[0]': expected a whole number"},
      {"scenarios: [a.yaml]\nvary: {safety_radius_m: {min: 1, max: 2}}\n",
       "study.sweep.yaml:2:25: key 'vary.safety_radius_m': a range {min, max} needs `sample:`"},
      {"scenarios: [a.yaml]\nvary: {\"targets[x].speed_kn\": [1]}\n",
       "study.sweep.yaml:2:8: key 'vary.targets[x].speed_kn': bad key path"},
      {"scenarios: [a.yaml]\nvary: {seed: [1, 2]}\n", "key 'vary.seed': vary seeds with `seeds:`"},
      {"scenarios: [a.yaml]\nvary:\n  safety_radius_m: [400, 400]\n",
       "study.sweep.yaml:3:26: key 'vary.safety_radius_m[1]': the value '400' is listed twice"},
      {"scenarios: [a.yaml]\nvary:\n  safety_radius_m: []\n",
       "key 'vary.safety_radius_m': give at least one value"},
      {"scenarios: [a.yaml]\nvary:\n  avoidance: {policy: colreg}\n",
       "key 'vary.avoidance': a range {min, max} needs `sample:`"},
      {"scenarios: [a.yaml]\nsample: {count: 3}\n", "key 'sample': sample: draws the keys"},
      {"scenarios: [a.yaml]\nsample: {count: 0}\nvary: {safety_radius_m: [1]}\n",
       "key 'sample.count': must be from 1 to 100000"},
      {"scenarios: [a.yaml]\nsample: {count: 2}\nvary: {safety_radius_m: {min: 5, max: 1}}\n",
       "key 'vary.safety_radius_m.max': must not be below min"},
      {"scenarios: [a.yaml]\nsample: {count: 2}\nvary: {safety_radius_m: {min: 5.2, max: 5.8, "
       "integer: true}}\n",
       "key 'vary.safety_radius_m.integer': no whole number lies in [min, max]"},
      {"scenarios: [a.yaml]\ncheck: {max_violation_rate: 1.5}\n",
       "study.sweep.yaml:2:29: key 'check.max_violation_rate': must lie from 0 to 1"},
      {"scenarios: [a.yaml]\ncheck: {statistic: mean}\n",
       "key 'check.statistic': expected `rate` or `wilson_upper`"},
      {"scenarios: [a.yaml]\nrecord_interval_s: 1\n", "key 'record_interval_s': is no longer read"},
      {"scenarios: [a.yaml\n", "study.sweep.yaml:2:1: YAML syntax"},
      {"", "study.sweep.yaml: the file is empty"},
      {"scenarios: [a.yaml]\nvary:\n  safety_radius_m: [400, [1]]\n",
       "key 'vary.safety_radius_m[1]': expected a value"},
  };
  for (const Case& c : cases) {
    INFO(c.text);
    CHECK_THAT(error_of(c.text), Catch::Contains(c.expected));
  }
}

TEST_CASE("study specs are told from scenarios by their name", "[sweep][spec]") {
  CHECK(io::is_sweep_spec_name("scenarios/studies/paper-r.sweep.yaml"));
  CHECK_FALSE(io::is_sweep_spec_name("scenarios/tian2015-scenario1.yaml"));
  CHECK_FALSE(io::is_sweep_spec_name(".sweep.yaml"));
}
