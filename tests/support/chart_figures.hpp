#pragma once
// The runs and chart figures the chart property tests share: every shipped scenario, the
// generated encounters, and those run with the colreg policy (so that a target is ignored while
// standing on); each run's key frames and its composites in every preset. Simulated and built
// once per test process.

#include <catch2/catch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::test {

inline const std::vector<SimResult>& chart_runs() {
  static const std::vector<SimResult> out = [] {
    std::vector<SimResult> r;
    for (const auto& f : shipped_scenario_files()) r.push_back(simulate(io::load_scenario_file(f)));
    for (const GeneratedScenario& g : generated_encounters()) {
      r.push_back(simulate(g.scenario));
      Scenario colreg = g.scenario;
      colreg.avoidance.policy = PolicyKind::Colreg;
      colreg.name += "-colreg";
      r.push_back(simulate(colreg));
    }
    return r;
  }();
  return out;
}

struct ChartFigure {
  std::string name;  ///< "<scenario> frame-a", "<scenario> composite-single", …
  chart::DisplayList list;
  std::vector<std::pair<std::string, const KeyFrame*>> panels;  ///< role prefix, frame
};

/// Every chart figure of a run: its key frames and the composites of the three presets.
inline std::vector<ChartFigure> chart_figures(const SimResult& r) {
  std::vector<ChartFigure> out;
  for (const KeyFrame& f : r.keyframes)
    out.push_back({std::string("frame-") + f.label, chart::build_keyframe(r, f), {{"", &f}}});
  for (const char* size : {"single", "double", "slide"}) {
    ChartFigure fig{std::string("composite-") + size,
                    chart::build_composite(r, r.keyframes, chart::figure_preset(size)),
                    {}};
    for (const KeyFrame& f : r.keyframes)
      fig.panels.emplace_back(std::string(1, f.label) + "/", &f);
    out.push_back(std::move(fig));
  }
  return out;
}

/// The figures of every chart run, named "<scenario> <figure>".
inline const std::vector<ChartFigure>& all_chart_figures() {
  static const std::vector<ChartFigure> out = [] {
    std::vector<ChartFigure> figs;
    for (const SimResult& r : chart_runs()) {
      for (ChartFigure& f : chart_figures(r)) {
        f.name = r.scenario.name + " " + f.name;
        figs.push_back(std::move(f));
      }
    }
    return figs;
  }();
  return out;
}

inline const SimResult& run_of(const ChartFigure& fig) {
  for (const SimResult& r : chart_runs()) {
    if (fig.name.starts_with(r.scenario.name + " ")) return r;
  }
  FAIL("no run for " << fig.name);
  return chart_runs().front();
}

}  // namespace vochart::test
