// A batch of reports: scenarios are taken longest first but reported in input order, every
// folder and the index are written, and each run's history is released with its memory once its
// page is written (a batch holds the facts of many runs, not their histories).
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "support/temp_path.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/pipeline/runs.hpp"
#include "vochart/report/templates.hpp"

using namespace vochart;
namespace fs = std::filesystem;

namespace {

pipeline::ScenarioInput head_on(const std::string& name, int duration_s, int targets) {
  std::string yaml = "name: " + name + "\nduration_s: " + std::to_string(duration_s) +
                     "\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}\ntargets:\n";
  for (int i = 0; i < targets; ++i) {
    yaml += "  - {name: TS" + std::to_string(i + 1) + ", x_m: " + std::to_string(3000 + 800 * i) +
            ", y_m: " + std::to_string(300 * i) + ", course_deg: 180, speed_mps: 5}\n";
  }
  return {"test:" + name, io::load_scenario_text(yaml, name + ".yaml"), name};
}

}  // namespace

TEST_CASE("a batch reports in input order, whatever order it runs in, and keeps no history",
          "[pipeline][batch]") {
  const fs::path out = test::temp_path("batch-order");
  fs::remove_all(out);
  // The shortest first and the longest in the middle: the batch takes them in another order.
  const std::vector<pipeline::ScenarioInput> inputs{
      head_on("short", 120, 1), head_on("long", 600, 3), head_on("middle", 300, 2)};
  pipeline::ReportSettings settings;
  settings.output_dir = out;
  settings.spacetime = false;
  settings.threads = 2;
  const pipeline::BatchOutcome outcome =
      pipeline::run_batch(inputs, settings, report::load_templates(std::nullopt));
  REQUIRE(outcome.reports.size() == inputs.size());
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    INFO(inputs[i].folder);
    const pipeline::ScenarioReport& r = outcome.reports[i];
    CHECK(r.folder == inputs[i].folder);
    CHECK(r.result.scenario.name == inputs[i].scenario.name);
    CHECK(r.result.end_s() == Approx(inputs[i].scenario.duration_s));
    CHECK(r.result.instants.empty());
    CHECK(r.result.instants.capacity() == 0);  // released, not only emptied
    CHECK(fs::is_regular_file(out / r.folder / "index.html"));
    CHECK(fs::is_regular_file(out / r.folder / "trajectory.csv"));
  }
  CHECK(fs::is_regular_file(outcome.index));
  fs::remove_all(out);
}
