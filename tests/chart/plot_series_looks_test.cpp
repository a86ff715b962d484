// The targets' lines in the time-series plots: no two targets of a run share a hue and a dash,
// and where a hue comes round again the CPA labels name their target.

#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "support/runs.hpp"
#include "vochart/chart/plots.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

// The head-on run with `n` targets on reciprocal courses, one behind the other and side by side,
// so that each passes its CPA within the run.
SimResult run_with_targets(std::size_t n) {
  Scenario s = test::collision_scenario();
  s.duration_s = 1500.0;
  const TargetSpec first = s.targets.front();
  s.targets.clear();
  for (std::size_t i = 0; i < n; ++i) {
    TargetSpec t = first;
    t.name = "TS" + std::to_string(i + 1);
    const double k = static_cast<double>(i);
    t.position_m =
        first.position_m + Eigen::Vector2d(400.0 * k, 100.0 * (k - static_cast<double>(n) / 2.0));
    s.targets.push_back(t);
  }
  return simulate(s);
}

}  // namespace

TEST_CASE("plot lines of up to sixteen targets differ in hue or dash, and shared hues are named") {
  for (const std::size_t n : {1, 3, 4, 5, 8, 16}) {
    const SimResult r = run_with_targets(n);
    for (const PlotKind kind : {PlotKind::Range, PlotKind::Dcpa, PlotKind::Tcpa}) {
      INFO(n << " targets, plot " << plot_kind_name(kind));
      const DisplayList plot = build_plot(r, kind, figure_preset("double"), r.keyframes);
      std::set<std::pair<std::string, std::vector<double>>> looks;
      for (const TargetSpec& t : r.scenario.targets) {
        const Item* legend = plot.find("plot:legend-sample:" + t.name);
        REQUIRE(legend);
        const StrokeStyle& s = *std::get<Path>(legend->shape).stroke;
        looks.insert({s.token, s.dash_mm});
      }
      CHECK(looks.size() == n);
      if (kind != PlotKind::Range) continue;
      const std::vector<const Item*> markers = plot.find_all("plot:marker-label");
      CHECK(markers.size() == n);
      for (const Item* marker : markers) {
        const std::string& text = std::get<Text>(marker->shape).text;
        INFO(text);
        CHECK((n > 4) == (text.rfind("TS", 0) == 0));
      }
    }
  }
}
