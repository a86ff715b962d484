// `--set KEY=VALUE` overrides: parsed, applied to the YAML before validation, checked like the
// file, and equivalent to editing the file (the oracle: the edited text loaded plainly).
#include "vochart/io/overrides.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "vochart/core/errors.hpp"
#include "vochart/io/scenario_loader.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const char* kBase = R"(name: base
seed: 3
duration_s: 600
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 4000, y_m: 10, course_deg: 180, speed_mps: 6}
  - {name: TS2, x_m: 3000, y_m: 2500, course_deg: 225, speed_mps: 5}
)";

Scenario with(std::initializer_list<const char*> sets) {
  std::vector<io::SetOverride> overrides;
  for (const char* s : sets) overrides.push_back(io::parse_set_override(s));
  return io::load_scenario_text(kBase, "base.yaml", overrides);
}

std::string error_of(std::initializer_list<const char*> sets) {
  try {
    with(sets);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no error");
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("an override is KEY=VALUE with a dotted key path", "[io][overrides]") {
  const io::SetOverride o = io::parse_set_override("targets[1].speed_kn=12.5");
  CHECK(o.path == "targets[1].speed_kn");
  CHECK(o.value == "12.5");
  CHECK(o.text() == "targets[1].speed_kn=12.5");
  CHECK(o.origin == "--set targets[1].speed_kn=12.5");
  CHECK(io::parse_set_override("avoidance.action_range_m=").value.empty());
  CHECK(io::parse_set_override("description=a=b").value == "a=b");
  for (const char* bad :
       {"seed", "=3", "a..b=1", ".a=1", "a.=1", "a[x]=1", "a[]=1", "a[1=1", "a b=1", "a[1]b=1"}) {
    INFO(bad);
    CHECK_THROWS_AS(io::parse_set_override(bad), InputError);
  }
  CHECK_THAT(
      []() -> std::string {
        try {
          io::parse_set_override("seed");
        } catch (const InputError& e) {
          return e.what();  // copied before the exception is destroyed
        }
        return "";
      }(),
      StartsWith("--set seed: want KEY=VALUE"));
}

TEST_CASE("overrides change top-level, nested and list keys and are recorded", "[io][overrides]") {
  const Scenario s = with({"seed=9", "safety_radius_m=926", "avoidance.margin_deg=2",
                           "targets[1].speed_mps=7.5", "own_ship.course_deg=10"});
  CHECK(s.seed == 9);
  CHECK(s.targets[0].radius_m == 926.0);
  CHECK(s.avoidance.margin_deg == 2.0);
  CHECK(s.targets[1].speed_mps == 7.5);
  CHECK(s.own_ship.course_deg == 10.0);
  CHECK(s.overrides ==
        std::vector<std::string>{"seed=9", "safety_radius_m=926", "avoidance.margin_deg=2",
                                 "targets[1].speed_mps=7.5", "own_ship.course_deg=10"});
  // The later of two overrides of one key wins, as when applied by hand.
  CHECK(with({"seed=4", "seed=5"}).seed == 5);
  // An empty value unsets an optional key; a block the file lacks is created.
  CHECK_FALSE(with({"avoidance.action_range_m=3000", "avoidance.action_range_m="})
                  .avoidance.action_range_m.has_value());
  CHECK(with({"avoidance.action_range_m=3000"}).avoidance.action_range_m == 3000.0);
  // Units may be switched by unsetting one key and setting the other.
  CHECK_THAT(with({"targets[0].speed_mps=", "targets[0].speed_kn=10"}).targets[0].speed_mps,
             Catch::Matchers::WithinAbs(10 * 1852.0 / 3600.0, 1e-12));
}

TEST_CASE("an override gives the scenario that editing the file gives", "[io][overrides]") {
  // The oracle: the same value written into the text, loaded without overrides.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> u(0.5, 9.5);
  for (int trial = 0; trial < 30; ++trial) {
    const double v = std::round(u(rng) * 100.0) / 100.0;
    const std::string value = std::to_string(v);
    const Scenario edited = io::load_scenario_text(
        replaced(kBase, "course_deg: 225, speed_mps: 5", "course_deg: 225, speed_mps: " + value),
        "edited.yaml");
    const Scenario set = io::load_scenario_text(
        kBase, "base.yaml", {io::parse_set_override("targets[1].speed_mps=" + value)});
    CHECK(set.targets[1].speed_mps == edited.targets[1].speed_mps);
    CHECK(set.targets[0].speed_mps == edited.targets[0].speed_mps);
    CHECK(set.duration_s == edited.duration_s);
  }
}

TEST_CASE("a bad override is refused with the option named, not a line of the file",
          "[io][overrides][errors]") {
  CHECK_THAT(error_of({"avoidance.margin_deg=-1"}),
             StartsWith("base.yaml: --set avoidance.margin_deg=-1: key 'avoidance.margin_deg': "));
  CHECK_THAT(error_of({"avoidance.polcy=3"}),
             Contains("--set avoidance.polcy=3: key 'avoidance.polcy': unknown key"));
  CHECK_THAT(error_of({"avoidance.policy=nonsense"}), Contains("unknown policy 'nonsense'"));
  // A block the override adds is its fault too, at the key of the block.
  CHECK_THAT(error_of({"newblock.sub.key=1"}),
             StartsWith("base.yaml: --set newblock.sub.key=1: key 'newblock': unknown key"));
  CHECK_THAT(error_of({"targets[2].speed_mps=3"}),
             Contains("--set targets[2].speed_mps=3: there is no targets[2] (the scenario has 2)"));
  CHECK_THAT(error_of({"duration_s=[1, 2"}), Contains("the value is not YAML"));
  CHECK_THAT(error_of({"seed.x=1"}), Contains("'seed' is not a mapping"));
  CHECK_THAT(error_of({"targets[0].speed_mps=fast"}),
             Contains("key 'targets[0].speed_mps': expected a number, found 'fast'"));
  // A mistake in the file itself is still located by line and column.
  try {
    io::load_scenario_text(replaced(kBase, "seed: 3", "seed: 3\nbogus: 1"), "base.yaml",
                           {io::parse_set_override("seed=4")});
    FAIL("no error");
  } catch (const ScenarioError& e) {
    CHECK(e.line() == 3);
    CHECK(e.key() == "bogus");
  }
}

TEST_CASE("a list-valued key is set by a YAML flow value, as if written in the file",
          "[io][overrides][lists]") {
  // The oracle: the same list written into the file in block style, loaded plainly.
  const Scenario edited = io::load_scenario_text(
      replaced(kBase, "own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}",
               "own_ship:\n  x_m: 0\n  y_m: 0\n  course_deg: 0\n  speed_mps: 6\n  route:\n"
               "    - {x_m: 0, y_m: 0}\n    - {x_m: 0, y_m: 5000}"),
      "edited.yaml");
  REQUIRE(edited.own_route_m.size() == 2);
  SECTION("waypoints as pairs [x_m, y_m]") {
    const Scenario s = with({"own_ship.route=[[0,0],[0,5000]]"});
    CHECK(s.own_route_m == edited.own_route_m);
    CHECK(s.overrides == std::vector<std::string>{"own_ship.route=[[0,0],[0,5000]]"});
  }
  SECTION("waypoints as mappings, in metres or nautical miles, mixed with pairs") {
    CHECK(with({"own_ship.route=[{x_m: 0, y_m: 0}, {x_nm: 0, y_m: 5000}]"}).own_route_m ==
          edited.own_route_m);
    CHECK(with({"own_ship.route=[[0, 0], {x_m: 0, y_nm: 2}]"}).own_route_m ==
          std::vector<Eigen::Vector2d>{{0.0, 0.0}, {0.0, 2.0 * 1852.0}});
  }
  SECTION("an empty list or an empty value restores the line of the initial course") {
    CHECK(with({"own_ship.route=[[0,0],[0,5000]]", "own_ship.route=[]"}).own_route_m.empty());
    CHECK(with({"own_ship.route=[[0,0],[0,5000]]", "own_ship.route="}).own_route_m.empty());
  }
  SECTION("one waypoint of a route the file has") {
    CHECK(with({"own_ship.route=[[0,0],[0,5000]]", "own_ship.route[1]=[100, 200]"}).own_route_m ==
          std::vector<Eigen::Vector2d>{{0.0, 0.0}, {100.0, 200.0}});
  }
  SECTION("other lists: key frames, the targets, one target") {
    CHECK(with({"keyframes_s=[0, 120, 300]"}).keyframe_times_s ==
          std::vector<double>{0.0, 120.0, 300.0});
    const Scenario one =
        with({"targets=[{name: A, x_m: 3000, y_m: 0, course_deg: 180, speed_mps: 5}]"});
    REQUIRE(one.targets.size() == 1);
    CHECK(one.targets[0].name == "A");
    CHECK(one.targets[0].speed_mps == 5.0);
    const Scenario second =
        with({"targets[1]={name: B, kind: static, x_m: 2000, y_m: 500, radius_m: 200}"});
    REQUIRE(second.targets.size() == 2);
    CHECK(second.targets[1].name == "B");
    CHECK(second.targets[1].is_static);
    CHECK(second.targets[1].radius_m == 200.0);
  }
}

TEST_CASE("a bad list value is refused with the option and the element's key named",
          "[io][overrides][lists][errors]") {
  const std::string route = "base.yaml: --set own_ship.route=";
  CHECK(error_of({"own_ship.route=[[0,0],[0]]"}) ==
        route + "[[0,0],[0]]: key 'own_ship.route[1]': a waypoint is {x_m|x_nm, y_m|y_nm} or a " +
            "pair [x_m, y_m], found a list of 1 element");
  CHECK(error_of({"own_ship.route=[[0,0,0]]"}) ==
        route + "[[0,0,0]]: key 'own_ship.route[0]': a waypoint is {x_m|x_nm, y_m|y_nm} or a " +
            "pair [x_m, y_m], found a list of 3 elements");
  CHECK(error_of({"own_ship.route=[[0,east]]"}) ==
        route + "[[0,east]]: key 'own_ship.route[0][1]': expected a number, found 'east'");
  CHECK(error_of({"own_ship.route=[[0,[1]]]"}) ==
        route + "[[0,[1]]]: key 'own_ship.route[0][1]': expected a number, found a list");
  CHECK(error_of({"own_ship.route=[[1e9,0]]"}) ==
        route + "[[1e9,0]]: key 'own_ship.route[0][0]': 1e+09 m is over the limit " +
            "kMaxCoordinateM = 1e+06 m (README \"Limits\")");
  CHECK(error_of({"own_ship.route=[[0,0],{x_m: 1}]"}) ==
        route + "[[0,0],{x_m: 1}]: key 'own_ship.route[1].y_m': missing required number (or " +
            "y_nm)");
  CHECK(error_of({"own_ship.route=5000"}) ==
        route + "5000: key 'own_ship.route': expected a list, found a scalar");
  CHECK(error_of({"own_ship.route=[[0,0],[0,5000]"}) ==
        route + "[[0,0],[0,5000]: key 'own_ship.route': the value is not YAML (at character " +
            "1): end of sequence flow not found");
  CHECK(error_of({"keyframes_s=[0, soon]"}) ==
        "base.yaml: --set keyframes_s=[0, soon]: key 'keyframes_s[1]': expected a number, found "
        "'soon'");
  CHECK(error_of({"targets=[{name: A, x_m: 3000, y_m: 0, speed_mps: 5}]"}) ==
        "base.yaml: --set targets=[{name: A, x_m: 3000, y_m: 0, speed_mps: 5}]: key "
        "'targets[0].course_deg': missing required number");
}
