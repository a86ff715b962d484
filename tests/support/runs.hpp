#pragma once
// Runs shared by the test suites: the paper's scenarios from their YAML files, simulated once
// per test process, and a head-on encounter made to collide (avoidance ignores the target until
// it is 1 m away).

#include <string>

#include "support/paths.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::test {

inline std::string scenario_file(const std::string& name) {
  return std::string(vochart::test::source_dir()) + "/scenarios/" + name;
}

/// The paper's scenario 1 or 2 (Tables II and III), as shipped.
inline const SimResult& paper_run(int scenario) {
  static const SimResult runs[2] = {
      simulate(io::load_scenario_file(scenario_file("tian2015-scenario1.yaml"))),
      simulate(io::load_scenario_file(scenario_file("tian2015-scenario2.yaml")))};
  return runs[scenario - 1];
}

inline Scenario collision_scenario() {
  Scenario s;
  s.name = "head-on-collision";
  s.title = "Head-on encounter with avoidance blinded";
  s.duration_s = 600.0;
  s.own_model = find_ship_model("tian2015").value();
  s.own_ship.name = "OS";
  s.own_ship.position_m = {0.0, 0.0};
  s.own_ship.course_deg = 0.0;
  s.own_ship.speed_mps = 5.0;
  TargetSpec target;
  target.name = "TS";
  target.position_m = {4000.0, 0.0};
  target.course_deg = 180.0;
  target.speed_mps = 5.0;
  target.radius_m = 500.0;
  s.targets.push_back(target);
  s.avoidance.action_range_m = 1.0;
  return s;
}

inline SimResult collision_run() { return simulate(collision_scenario()); }

}  // namespace vochart::test
