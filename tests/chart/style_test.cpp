#include <catch2/catch.hpp>

#include "support/display_list.hpp"
#include "support/runs.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/errors.hpp"

using namespace vochart;
using namespace vochart::chart;

TEST_CASE("figure presets are data: journal widths, a 16:9 slide and WxHmm", "[chart][style]") {
  CHECK(figure_preset("single").composite_width_mm == 85.0);
  CHECK(figure_preset("double").composite_width_mm == 175.0);
  const FigurePreset slide = figure_preset("slide");
  CHECK_THAT(slide.composite_width_mm / slide.composite_height_mm,
             Catch::Matchers::WithinAbs(16.0 / 9.0, 0.01));
  const FigurePreset custom = figure_preset("240x120mm");
  CHECK(custom.composite_width_mm == 240.0);
  CHECK(custom.composite_height_mm == 120.0);
  CHECK_THAT(custom.scale, Catch::Matchers::WithinAbs(0.75, 1e-12));
  CHECK(custom.png_dpi == kPrintDpi);  // scaled down from display size: a print figure
  CHECK(figure_preset("400x300mm").png_dpi == kDefaultDpi);
  // However narrow, a figure's text stays at 7 pt.
  CHECK(figure_preset("60x40mm").scale == scale_for_text_pt(kMinPrintTextPt));
  CHECK_THROWS_AS(figure_preset("10x10mm"), InputError);
  CHECK_THROWS_AS(figure_preset("axbmm"), InputError);
  CHECK_THROWS_AS(figure_preset("huge"), InputError);
}

TEST_CASE(
    "text on display presets has capitals of at least 3.5 mm, print presets scale by their factor",
    "[chart][style]") {
  const SimResult& run = test::paper_run(1);
  auto min_cap = [](const DisplayList& list) {
    double cap = 1e9;
    for (const Item& item : list.items) {
      if (const auto* t = std::get_if<Text>(&item.shape))
        cap = std::min(cap, t->size_mm * kCapHeightEm);
    }
    return cap;
  };
  CHECK(min_cap(build_keyframe(run, run.keyframes.at(0))) >= 3.5 - 1e-9);
  CHECK(min_cap(build_composite(run, run.keyframes, figure_preset("slide"))) >= 3.5 - 1e-9);
  CHECK(min_cap(build_plot(run, PlotKind::Range, figure_preset("slide"), run.keyframes)) >=
        3.5 - 1e-9);
  const FigurePreset single = figure_preset("single");
  CHECK_THAT(min_cap(build_composite(run, run.keyframes, single)),
             Catch::Matchers::WithinAbs(ChartStyle{}.text_mm * kCapHeightEm * single.scale, 1e-9));
  CHECK(single.scale * ChartStyle{}.text_mm * kPointsPerMm >= kMinPrintTextPt - 1e-9);
}

TEST_CASE("symbols keep their size in millimetres and only the figure preset scales them",
          "[chart][style]") {
  const SimResult& run = test::paper_run(1);
  const ChartStyle style;
  const DisplayList frame = build_keyframe(run, run.keyframes.at(1));
  const auto own = test::shapes_of<Symbol>(frame, "own-ship");
  REQUIRE(own.size() == 1);
  CHECK(own[0]->size_mm == style.own_ship_mm);
  for (const char* name : {"single", "double", "slide"}) {
    const FigurePreset preset = figure_preset(name);
    const DisplayList composite = build_composite(run, run.keyframes, preset);
    const auto panel_target = test::shapes_of<Symbol>(composite, "b/target:TS2");
    REQUIRE(panel_target.size() == 1);
    const double size =
        run.keyframes.at(1).instant < run.instants.size() &&
                run.instants[run.keyframes.at(1).instant].decision.targets[1].conflict
            ? style.dangerous_target_mm
            : style.target_mm;
    CHECK_THAT(panel_target[0]->size_mm, Catch::Matchers::WithinAbs(size * preset.scale, 1e-12));
    // The own-ship symbol is scaled too, and then capped by the chart scale (framing_test.cpp).
    const auto panel_own = test::shapes_of<Symbol>(composite, "b/own-ship");
    REQUIRE(panel_own.size() == 1);
    CHECK(panel_own[0]->size_mm <= style.own_ship_mm * preset.scale + 1e-12);
    CHECK(panel_own[0]->size_mm >= 0.5 * style.own_ship_mm * preset.scale - 1e-12);
  }
}

TEST_CASE("a scenario's view block sets centre and width of the chart", "[chart][viewport]") {
  SimResult run = test::paper_run(1);
  run.scenario.view = ViewSettings{2000.0, 1000.0, 3000.0};
  const RectMm area{10, 10, 150, 120};
  const Viewport v = chart_viewport(run, area, ChartStyle{});
  const PointMm c = v.to_page({2000.0, 1000.0});
  CHECK_THAT(c.x_mm, Catch::Matchers::WithinAbs(85.0, 1e-9));
  CHECK_THAT(c.y_mm, Catch::Matchers::WithinAbs(70.0, 1e-9));
  CHECK_THAT(v.mm_per_m(), Catch::Matchers::WithinAbs(150.0 / 3000.0, 1e-12));
  // North up: a point north of the centre is higher on the page, east is to the right.
  CHECK(v.to_page({2100.0, 1000.0}).y_mm < c.y_mm);
  CHECK(v.to_page({2000.0, 1100.0}).x_mm > c.x_mm);
  // Even with a narrow view nothing leaves the page.
  const DisplayList frame = build_keyframe(run, run.keyframes.at(2));
  for (const Item& item : frame.items) {
    INFO(item.role);
    CHECK(frame.page().contains(shape_bounds(item.shape, default_text_metrics()), 1e-6));
  }
}

TEST_CASE("the fitted viewport holds every track and safety circle of the encounter",
          "[chart][viewport]") {
  for (int scenario : {1, 2}) {
    const SimResult& run = test::paper_run(scenario);
    const RectMm area{3, 3, 220, 230};
    const Viewport v = chart_viewport(run, area, ChartStyle{});
    std::size_t last = 0;
    for (const KeyFrame& f : run.keyframes) last = std::max(last, f.instant);
    for (std::size_t k = 0; k <= last; k += 10) {
      const Instant& in = run.instants[k];
      CHECK(area.contains(v.to_page({in.own.x_m, in.own.y_m})));
      for (std::size_t i = 0; i < in.targets.size(); ++i) {
        const double r = run.scenario.targets[i].radius_m;
        CHECK(area.contains(v.to_page(in.targets[i].position_m + Eigen::Vector2d(r, r))));
        CHECK(area.contains(v.to_page(in.targets[i].position_m - Eigen::Vector2d(r, r))));
      }
    }
  }
}
