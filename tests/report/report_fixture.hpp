#pragma once
// Scenarios, pages and counting helpers shared by the report tests.

#include <string>

#include "support/paths.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/scenario_page.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::test {

inline Scenario paper(int n) {
  return io::load_scenario_file(std::string(vochart::test::source_dir()) +
                                "/scenarios/tian2015-scenario" + std::to_string(n) + ".yaml");
}

inline Scenario colliding() {
  return io::load_scenario_text(R"(name: collide
duration_s: 400
avoidance: {action_range_m: 400}
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 4000, y_m: 0, course_deg: 180, speed_mps: 6}
)",
                                "collide.yaml");
}

inline report::ScenarioPage page_for(const SimResult& r) {
  report::ScenarioPage page;
  page.result = &r;
  page.origin = "test.yaml";
  page.tool_version = "test";
  for (const KeyFrame& k : r.keyframes) {
    page.keyframes.push_back(
        {report::data_uri("image/svg+xml", "<svg/>"), report::keyframe_caption(r, k)});
  }
  page.composite = report::Figure{report::data_uri("image/svg+xml", "<svg/>"), "composite"};
  page.plots.push_back({report::data_uri("image/svg+xml", "<svg/>"), "course"});
  page.files.push_back({"trajectory.csv", "trajectory.csv"});
  return page;
}

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace vochart::test
