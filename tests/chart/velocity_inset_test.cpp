// The velocity inset names what it draws: on every shipped and generated run, in every key frame
// and composite panel with an inset, each target whose velocity is drawn there is labelled (one
// label may name several targets of the same velocity); hazards, at the origin, are named on the
// chart only.

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "support/chart_figures.hpp"
#include "vochart/chart/text_metrics.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

// The names a label "TS2, TS3" lists.
bool names(const std::string& label, const std::string& name) {
  std::size_t from = 0;
  while (from <= label.size()) {
    const std::size_t to = std::min(label.find(", ", from), label.size());
    if (label.substr(from, to - from) == name) return true;
    from = to + 2;
  }
  return false;
}

}  // namespace

TEST_CASE("every target velocity drawn in a velocity inset is labelled with its name",
          "[chart][inset]") {
  int insets = 0, dots = 0;
  for (const test::ChartFigure& fig : test::all_chart_figures()) {
    const SimResult& r = test::run_of(fig);
    for (const auto& [prefix, frame] : fig.panels) {
      if (!fig.list.find(prefix + "inset:title")) continue;
      ++insets;
      const auto labels = fig.list.find_all(prefix + "inset:label:");
      for (const TargetSpec& t : r.scenario.targets) {
        // A hazard's velocity is nil, its dot the origin's (docs/chart-conventions.md).
        if (t.is_static) continue;
        if (!fig.list.find(prefix + "inset:target-velocity:" + t.name)) continue;
        ++dots;
        bool labelled = false;
        for (const Item* label : labels)
          labelled = labelled || names(std::get<Text>(label->shape).text, t.name);
        INFO(fig.name << " " << prefix << t.name);
        CHECK(labelled);
      }
    }
  }
  CHECK(insets > 300);
  CHECK(dots > 500);
}

TEST_CASE("the velocity inset's title fits inside the inset in every panel", "[chart][inset]") {
  const DejaVuSansMetrics metrics;
  int insets = 0, short_titles = 0;
  for (const test::ChartFigure& fig : test::all_chart_figures()) {
    for (const auto& [prefix, frame] : fig.panels) {
      const Item* title = fig.list.find(prefix + "inset:title");
      const Item* box = fig.list.find(prefix + "inset");
      if (!title || !box) continue;
      ++insets;
      const Text& t = std::get<Text>(title->shape);
      double right_mm = -1e9;
      for (const PointMm& p : std::get<Path>(box->shape).points)
        right_mm = std::max(right_mm, p.x_mm);
      INFO(fig.name << " " << prefix << " \"" << t.text << "\"");
      CHECK(t.anchor.x_mm + metrics.width_mm(t.text, t.size_mm, t.bold) <= right_mm);
      if (t.text != "VELOCITY SPACE") ++short_titles;
    }
  }
  CHECK(insets > 300);
  // The short title is for small insets only (the slide and double presets keep the full one).
  CHECK(short_titles < insets);
}
