// The print presets as a journal asks them, asserted over every shipped scenario and a set of
// generated encounters: text of at least 7 pt in every figure, plots that share one axes box,
// units that match the charts', clipping said where it happens, and paper-white plots by day.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <limits>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/chart/study_plots.hpp"
#include "vochart/core/time_text.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

// Shipped scenarios and a few generated ones (one of each type, one multi-target with a hazard).
const std::vector<SimResult>& runs() {
  static const std::vector<SimResult> out = [] {
    std::vector<SimResult> r;
    for (const auto& f : test::shipped_scenario_files())
      r.push_back(simulate(io::load_scenario_file(f)));
    test::GeneratedSetOptions o;
    o.per_type = 1;
    o.mixed = 1;
    for (const GeneratedScenario& g : test::generated_encounters(o))
      r.push_back(simulate(g.scenario));
    return r;
  }();
  return out;
}

const char* const kPrintPresets[] = {"single", "double", "100x90mm", "150x110mm"};

double min_text_pt(const DisplayList& list) {
  double pt = std::numeric_limits<double>::infinity();
  for (const Item& item : list.items) {
    if (const auto* t = std::get_if<Text>(&item.shape))
      pt = std::min(pt, t->size_mm * kPointsPerMm);
  }
  return pt;
}

const Text* text_of(const DisplayList& list, const std::string& role, const std::string& text) {
  for (const Item* item : list.find_all(role)) {
    const auto* t = std::get_if<Text>(&item->shape);
    if (t && t->text == text) return t;
  }
  return nullptr;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

TEST_CASE("print presets make journal figures of every shipped and generated encounter",
          "[chart][print]") {
  REQUIRE(runs().size() >= 24 + 6);
  SECTION("every text of every figure of a print preset is at least 7 pt") {
    for (const char* name : kPrintPresets) {
      const FigurePreset preset = figure_preset(name);
      INFO(name);
      CHECK(preset.png_dpi == kPrintDpi);
      for (const SimResult& r : runs()) {
        INFO(r.scenario.name);
        CHECK(min_text_pt(build_composite(r, r.keyframes, preset)) >= kMinPrintTextPt - 1e-9);
        for (PlotKind kind : all_plot_kinds()) {
          INFO(plot_kind_name(kind));
          CHECK(min_text_pt(build_plot(r, kind, preset, r.keyframes)) >= kMinPrintTextPt - 1e-9);
        }
      }
      // The study report's figures too.
      const std::vector<EcdfCurve> curves{{"R = 400 m", {0.8, 1.1, 1.3}}, {"R = 500 m", {1.2}}};
      CHECK(min_text_pt(build_ecdf_plot(curves, "closest distance / R", preset)) >=
            kMinPrintTextPt - 1e-9);
      CHECK(min_text_pt(build_rate_plot({{"cell 1", 0.1, 0.05, 0.2, 40}}, 0.05, preset)) >=
            kMinPrintTextPt - 1e-9);
      const HeatMap map{
          "rate", "R (m)", "speed (kn)", {"400", "500"}, {"10", "12"}, {0.1, 0.2, 0.0, 0.4}, {}};
      CHECK(min_text_pt(build_heat_map(map, preset)) >= kMinPrintTextPt - 1e-9);
    }
  }
  SECTION(
      "t = 0 lies at the same x in every plot of a preset, and no tick label crosses the axis") {
    for (const char* name : {"single", "double", "slide"}) {
      const FigurePreset preset = figure_preset(name);
      for (const SimResult& r : runs()) {
        INFO(name << " " << r.scenario.name);
        std::vector<double> zero_x;
        for (PlotKind kind : all_plot_kinds()) {
          const DisplayList plot = build_plot(r, kind, preset, r.keyframes);
          const Text* zero = text_of(plot, "plot:x-tick", "0");
          REQUIRE(zero);
          zero_x.push_back(zero->anchor.x_mm);
          const auto& axes = std::get<Path>(plot.find("plot:axes")->shape);
          CHECK(axes.points.front().x_mm == zero->anchor.x_mm);
          for (const Item* tick : plot.find_all("plot:y-tick")) {
            CHECK(shape_bounds(tick->shape, default_text_metrics()).right_mm() <
                  axes.points.front().x_mm);
          }
        }
        CHECK(*std::max_element(zero_x.begin(), zero_x.end()) ==
              *std::min_element(zero_x.begin(), zero_x.end()));
      }
    }
  }
  SECTION("plots write range, CPA and TCPA in the units of the charts' data box") {
    const FigurePreset preset = figure_preset("double");
    for (const SimResult& r : runs()) {
      INFO(r.scenario.name);
      const DisplayList frame = build_keyframe(r, r.keyframes.front());
      const std::string target = r.scenario.targets.front().name;
      const auto value = [&](const std::string& role) {
        const Item* item = frame.find("data:" + target + role);
        REQUIRE(item);
        return std::get<Text>(item->shape).text;
      };
      const auto unit_of = [&](PlotKind kind) {
        const DisplayList plot = build_plot(r, kind, preset, r.keyframes);
        const std::string label = std::get<Text>(plot.find("plot:y-label")->shape).text;
        const std::size_t open = label.rfind('(');
        REQUIRE(open != std::string::npos);
        return label.substr(open + 1, label.find(')', open) - open - 1);
      };
      CHECK(ends_with(value(":b-value"), " " + unit_of(PlotKind::Range)));     // RNG
      CHECK(ends_with(value(":cpa:a-value"), " " + unit_of(PlotKind::Dcpa)));  // CPA
      // TCPA: the plot in minutes, the cell in the figures' time format (minutes and seconds)
      // while the target closes within the hour.
      CHECK(unit_of(PlotKind::Tcpa) == "min");
      const ClosestApproach& cpa =
          r.instants[r.keyframes.front().instant].decision.targets.front().cpa;
      if (cpa.defined && cpa.tcpa_s > 0.0 && std::round(cpa.tcpa_s) < 3600.0)
        CHECK(value(":cpa:b-value") == compact_time_text(cpa.tcpa_s));
    }
  }
  SECTION("TCPA beyond the plot's range is said at the axis, and only then") {
    const FigurePreset preset = figure_preset("single");
    int clipped = 0;
    for (const SimResult& r : runs()) {
      INFO(r.scenario.name);
      // The oracle: the recorded TCPAs at the plot's samples (one a second), against its limits
      // (−5, 15 min).
      bool below = false, above = false;
      const auto stride =
          static_cast<std::size_t>(std::max(1L, std::lround(1.0 / r.scenario.control_period_s)));
      for (std::size_t k = 0; k < r.instants.size(); k += stride) {
        for (const TargetAssessment& a : r.instants[k].decision.targets) {
          if (!a.cpa.defined) continue;
          below = below || a.cpa.tcpa_s < -300.0 - 1e-6;
          above = above || a.cpa.tcpa_s > 900.0 + 1e-6;
        }
      }
      const DisplayList plot = build_plot(r, PlotKind::Tcpa, preset, r.keyframes);
      const Item* low = plot.find("plot:clip-note:low");
      const Item* high = plot.find("plot:clip-note:high");
      if (below) CHECK(low);
      if (!below) CHECK_FALSE(low);
      if (above) CHECK(high);
      if (!above) CHECK_FALSE(high);
      if (low) {
        CHECK(std::get<Text>(low->shape).text == "below −5 min: clipped");
        ++clipped;
      }
    }
    CHECK(clipped >= 1);
  }
  SECTION("plots are on paper white by day and in print, on the black of the palette by night") {
    const SimResult& r = runs().front();
    for (PlotKind kind : all_plot_kinds()) {
      const DisplayList plot = build_plot(r, kind, figure_preset("double"), r.keyframes);
      CHECK(palette("day").colour(plot.background_token) == Rgb{255, 255, 255});
      CHECK(palette("print").colour(plot.background_token) == Rgb{255, 255, 255});
      CHECK(palette("night").colour(plot.background_token) == palette("night").colour("DEPDW"));
    }
  }
}
