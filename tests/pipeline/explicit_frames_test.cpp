// `render --frames T1,T2`: the times asked for are the run's key frames for every figure, so a
// chart is framed on them exactly as for a scenario that lists them in `keyframes_s`.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/shipped_scenarios.hpp"
#include "support/temp_path.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/pipeline/runs.hpp"

using namespace vochart;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

pipeline::RenderSettings svg_only(const fs::path& out) {
  pipeline::RenderSettings s;
  s.output_dir = out;
  s.formats = {&pipeline::figure_format("svg")};
  s.threads = 1;
  return s;
}

}  // namespace

TEST_CASE("frames asked for frame the chart as the scenario's own key frames would",
          "[pipeline][render]") {
  // Late frames, long after the encounter the run's own key frames show.
  const Scenario base = io::load_scenario_file(test::shipped_scenario_files().front());
  const std::vector<double> times{0.6 * base.duration_s, base.duration_s};
  const fs::path root = test::temp_path("explicit-frames");
  fs::remove_all(root);

  pipeline::RenderSettings asked = svg_only(root / "asked");
  asked.frame_times_s = times;
  pipeline::render_scenario({"asked", base, "run"}, asked);

  Scenario listed = base;
  listed.keyframe_times_s = times;
  pipeline::render_scenario({"listed", listed, "run"}, svg_only(root / "listed"));

  for (const char* file : {"frame-a.svg", "frame-b.svg", "composite.svg"}) {
    INFO(file);
    const std::string a = slurp(root / "asked/run" / file), b = slurp(root / "listed/run" / file);
    REQUIRE_FALSE(a.empty());
    CHECK(a == b);
  }
  fs::remove_all(root);
}
