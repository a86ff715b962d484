#pragma once
// Runs shared by the scene3d and render3d tests: the paper's scenario 2 from its YAML file, and
// a head-on encounter made to collide (avoidance ignores the target until it is 1 m away).

#include <string>

#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::test {

inline SimResult scenario2_run() {
  return simulate(io::load_scenario_file(std::string(VOCHART_SOURCE_DIR) +
                                         "/scenarios/tian2015-scenario2.yaml"));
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
