// Composites of runs with fewer than four key frames (docs/chart-conventions.md "Composite"):
// no empty panel. Asserted on every shipped scenario, on generated encounters of every type, on
// a generated set of short encounters (actions at t = 0, targets passed close together) whose
// runs have two or three key frames, and on every run's composite of its first 1…4 frames.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

// Short encounters, closing from 150–600 s at the start: several act at t = 0 and pass their
// targets within one key-frame spacing of each other, so they have fewer than four frames.
std::vector<GeneratedScenario> short_encounters() {
  GeneratorSpec spec;
  spec.name = "short";
  spec.seed = 11;
  spec.count = 24;
  spec.max_targets = 3;
  spec.own_speed_mps = {4.116, 8.231};
  spec.own_course_deg = {0.0, 360.0};
  spec.dcpa_m = {0.0, 400.0};
  spec.tcpa_s = {150.0, 600.0};
  spec.start_range_m = {500.0, 30000.0};
  spec.after_cpa_s = 120.0;
  return generate_encounters(spec);
}

const std::vector<SimResult>& runs() {
  static const std::vector<SimResult> out = [] {
    std::vector<SimResult> r;
    for (const auto& f : test::shipped_scenario_files())
      r.push_back(simulate(io::load_scenario_file(f)));
    for (const GeneratedScenario& g : test::generated_encounters())
      r.push_back(simulate(g.scenario));
    for (const GeneratedScenario& g : short_encounters()) r.push_back(simulate(g.scenario));
    return r;
  }();
  return out;
}

RectMm bounds_of(const DisplayList& list, const std::string& role) {
  for (const Item* item : list.find_all(role))
    if (item->role == role) return shape_bounds(item->shape, default_text_metrics());
  FAIL("no item '" << role << "'");
  return {};
}

RectMm united(const RectMm& a, const RectMm& b) {
  const double x = std::min(a.x_mm, b.x_mm), y = std::min(a.y_mm, b.y_mm);
  return {x, y, std::max(a.right_mm(), b.right_mm()) - x,
          std::max(a.bottom_mm(), b.bottom_mm()) - y};
}

// A panel's box: its chart and, when the inset has a column of its own, the inset.
RectMm panel_box(const DisplayList& list, char label) {
  const std::string prefix = std::string(1, label) + "/";
  RectMm box = bounds_of(list, prefix + "chart-border");
  for (const Item* item : list.find_all(prefix + "inset"))
    if (item->role == prefix + "inset")
      box = united(box, shape_bounds(item->shape, default_text_metrics()));
  return box;
}

struct Arrangement {
  bool legend_in_cell = false;
  bool centred_panel = false;
};

// The property: one box per frame in reading order, none overlapping another or the legend,
// two columns (one for a single frame), and every row filled from margin to margin or centred
// on the page, so that no cell of the grid is left empty.
Arrangement check_layout(const DisplayList& list, std::span<const KeyFrame> frames) {
  Arrangement seen;
  std::vector<RectMm> panels;
  for (const KeyFrame& f : frames) panels.push_back(panel_box(list, f.label));
  const RectMm legend = bounds_of(list, "legend");
  const RectMm page{0.0, 0.0, list.width_mm, list.height_mm};
  constexpr double kTol = 0.05;  // mm
  const auto inside = [&](const RectMm& r) {
    return r.x_mm >= -kTol && r.y_mm >= -kTol && r.right_mm() <= page.right_mm() + kTol &&
           r.bottom_mm() <= page.bottom_mm() + kTol;
  };
  CHECK(inside(legend));
  for (std::size_t k = 0; k < panels.size(); ++k) {
    INFO("panel " << frames[k].label);
    CHECK(inside(panels[k]));
    CHECK_FALSE(panels[k].intersects(legend));
    for (std::size_t j = 0; j < k; ++j) CHECK_FALSE(panels[k].intersects(panels[j]));
    if (k > 0) {
      // Reading order: to the right in the same row, or in a lower row.
      const bool same_row = std::abs(panels[k].y_mm - panels[k - 1].y_mm) < kTol;
      CHECK((same_row ? panels[k].x_mm > panels[k - 1].x_mm
                      : panels[k].y_mm > panels[k - 1].bottom_mm() - kTol));
    }
  }
  // Rows: panels sharing a top edge, and the legend in the row whose top it shares.
  std::vector<double> row_tops;
  for (const RectMm& p : panels)
    if (row_tops.empty() || std::abs(p.y_mm - row_tops.back()) > kTol) row_tops.push_back(p.y_mm);
  const std::size_t columns = frames.size() == 1 ? 1 : 2;
  CHECK(row_tops.size() == (frames.size() + columns - 1) / columns);
  for (double top : row_tops) {
    std::vector<RectMm> row;
    for (const RectMm& p : panels)
      if (std::abs(p.y_mm - top) < kTol) row.push_back(p);
    CHECK(row.size() <= columns);
    if (std::abs(legend.y_mm - top) < kTol) {
      row.push_back(legend);
      seen.legend_in_cell = true;
      // The legend of a cell no taller than the panel beside it.
      CHECK(legend.bottom_mm() <= row.front().bottom_mm() + kTol);
    }
    double left = page.right_mm(), right = 0.0;
    for (const RectMm& r : row) {
      left = std::min(left, r.x_mm);
      right = std::max(right, r.right_mm());
    }
    INFO("row at y = " << top << " mm: " << row.size() << " boxes from " << left << " to " << right
                       << " mm of " << page.width_mm);
    CHECK(std::abs(left - (page.right_mm() - right)) < 0.5);  // filled or centred
    if (row.size() == 1 && columns == 2) seen.centred_panel = true;
  }
  if (!seen.legend_in_cell) {
    // A strip under every panel, as wide as the panels' rows.
    for (const RectMm& p : panels) CHECK(legend.y_mm >= p.bottom_mm() - kTol);
  }
  return seen;
}

}  // namespace

TEST_CASE("runs with fewer than four key frames are among the shipped and generated ones",
          "[chart][composite][generated]") {
  int two = 0, three = 0;
  for (const SimResult& r : runs()) {
    two += r.keyframes.size() == 2;
    three += r.keyframes.size() == 3;
  }
  // imazu-10 (acting for TS2 at t = 0, clear of it within a spacing) and short encounters.
  INFO(two << " runs with two key frames, " << three << " with three");
  CHECK(three >= 2);
  CHECK(two + three >= 3);
}

TEST_CASE("a composite has no empty panel, whatever the number of key frames",
          "[chart][composite][generated]") {
  int legend_cells = 0, centred = 0, natural_short = 0;
  for (const SimResult& r : runs()) {
    INFO(r.scenario.name << " (" << r.keyframes.size() << " key frames)");
    REQUIRE_FALSE(r.keyframes.empty());
    natural_short += r.keyframes.size() < 4;
    for (const char* size : {"single", "double", "slide"}) {
      INFO(size);
      // The run's own frames, and its first one, two and three frames as a run with fewer would
      // have them.
      for (std::size_t n = 1; n <= r.keyframes.size(); ++n) {
        INFO(n << " frames");
        const std::span<const KeyFrame> frames(r.keyframes.data(), n);
        const Arrangement a = check_layout(build_composite(r, frames, figure_preset(size)), frames);
        legend_cells += a.legend_in_cell;
        centred += a.centred_panel;
      }
    }
  }
  CHECK(natural_short >= 3);
  // Both ways of laying out three panels occurred.
  CHECK(legend_cells > 0);
  CHECK(centred > 0);
}
