// The study report's figures read back through their own axes: every vertex of an ECDF curve is
// a share of runs the sample gives (a brute-force count), every rate dot and whisker sits at
// its number, and the heat map shades cells in the order of their rates.
#include "vochart/chart/study_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "support/display_list.hpp"

using namespace vochart;
using namespace vochart::chart;
using test::shapes_of;

namespace {

// The linear map from page millimetres to values that the tick labels of an axis state.
struct AxisMap {
  double mm0 = 0.0, v0 = 0.0, per_mm = 1.0;
  double value(double mm) const { return v0 + (mm - mm0) * per_mm; }
};

AxisMap axis_of(const DisplayList& list, const std::string& role, bool horizontal) {
  const auto ticks = shapes_of<Text>(list, role);
  REQUIRE(ticks.size() >= 2);
  const auto mm = [&](const Text* t) { return horizontal ? t->anchor.x_mm : t->anchor.y_mm; };
  const Text* a = ticks.front();
  const Text* b = ticks.back();
  REQUIRE(mm(a) != mm(b));
  const double va = std::stod(a->text), vb = std::stod(b->text);
  return {mm(a), va, (vb - va) / (mm(b) - mm(a))};
}

// Samples of every kind a sweep gives: one run, ties (ratios as written, 2 decimals), all inside
// R, all outside, a wide spread.
std::vector<std::vector<double>> samples(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> out;
  for (std::size_t n : {1u, 2u, 7u, 100u, 1000u}) {
    std::vector<double> v;
    const double lo = 0.5 + u(rng), spread = 0.01 + u(rng) * 0.6;
    for (std::size_t k = 0; k < n; ++k) v.push_back(lo + spread * u(rng));
    if (n == 100) {
      for (double& x : v) x = std::round(x * 100.0) / 100.0;
    }
    std::sort(v.begin(), v.end());
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

TEST_CASE("every vertex of an ECDF curve is the share of runs at or below its value",
          "[chart][study]") {
  const FigurePreset preset = figure_preset("double");
  for (std::uint64_t seed : {1u, 2u, 3u, 4u}) {
    const auto sets = samples(seed);
    std::vector<EcdfCurve> curves;
    for (std::size_t i = 0; i < sets.size(); ++i)
      curves.push_back({fmt::format("c{}", i), sets[i]});
    const DisplayList list = build_ecdf_plot(curves, "closest distance / R", preset);
    const AxisMap x = axis_of(list, "plot:x-tick", true);
    const AxisMap y = axis_of(list, "plot:y-tick", false);
    // The R line stands at 1 whether or not a curve reaches it.
    const auto radius = shapes_of<Path>(list, "plot:radius");
    REQUIRE(radius.size() == 1);
    CHECK_THAT(x.value(radius[0]->points.front().x_mm), Catch::Matchers::WithinAbs(1.0, 1e-9));
    for (const EcdfCurve& c : curves) {
      INFO("seed " << seed << ", " << c.sorted_values.size() << " runs");
      const auto paths = shapes_of<Path>(list, "plot:series:" + c.label);
      REQUIRE(paths.size() == 1);
      const std::vector<PointMm>& p = paths[0]->points;
      const double n = static_cast<double>(c.sorted_values.size());
      const double tol = 1e-9 * (1.0 + std::abs(x.per_mm));
      for (std::size_t k = 0; k + 1 < p.size(); ++k) {
        const double v = x.value(p[k].x_mm), f = y.value(p[k].y_mm);
        const auto below = std::count_if(c.sorted_values.begin(), c.sorted_values.end(),
                                         [&](double s) { return s < v - tol; });
        const auto at_or_below = std::count_if(c.sorted_values.begin(), c.sorted_values.end(),
                                               [&](double s) { return s <= v + tol; });
        CHECK(f >= static_cast<double>(below) / n - 1e-9);
        CHECK(f <= static_cast<double>(at_or_below) / n + 1e-9);
        CHECK(p[k + 1].x_mm >= p[k].x_mm - 1e-9);  // a distribution never turns back
        CHECK(p[k + 1].y_mm <= p[k].y_mm + 1e-9);
      }
      CHECK_THAT(y.value(p.front().y_mm), Catch::Matchers::WithinAbs(0.0, 1e-9));
      CHECK_THAT(x.value(p.front().x_mm),
                 Catch::Matchers::WithinAbs(c.sorted_values.front(), 1e-9));
      CHECK_THAT(y.value(p.back().y_mm), Catch::Matchers::WithinAbs(1.0, 1e-9));
      const auto legend = shapes_of<Text>(list, "plot:legend:" + c.label);
      REQUIRE(legend.size() == 1);
      CHECK(legend[0]->text == fmt::format("{} ({} runs)", c.label, c.sorted_values.size()));
    }
    for (const auto* t : shapes_of<Text>(list, "")) CHECK(list.page().contains(t->anchor));
  }
}

TEST_CASE("a cell without runs has a legend line and no curve", "[chart][study]") {
  const DisplayList list =
      build_ecdf_plot({{"empty", {}}, {"one", {1.2}}}, "x", figure_preset("double"));
  CHECK(shapes_of<Path>(list, "plot:series:empty").empty());
  CHECK(shapes_of<Text>(list, "plot:legend:empty")[0]->text == "empty (0 runs)");
  CHECK(shapes_of<Path>(list, "plot:series:one").size() == 1);
}

TEST_CASE("rate dots and interval whiskers sit at their numbers, rows over the check stand out",
          "[chart][study]") {
  const ChartStyle style;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double scale : {0.004, 0.03, 0.4, 1.0}) {
    std::vector<RateBar> bars;
    for (std::size_t i = 0; i < 9; ++i) {
      const double rate = i == 0 ? 0.0 : scale * u(rng);
      bars.push_back({fmt::format("b{}", i), rate, rate * u(rng),
                      std::min(1.0, rate + scale * 0.2 * u(rng) + 0.0005), 100 + i});
    }
    const double threshold = scale / 2;
    const DisplayList list = build_rate_plot(bars, threshold, figure_preset("double"));
    const AxisMap x = axis_of(list, "plot:x-tick", true);
    const auto line = shapes_of<Path>(list, "plot:threshold");
    REQUIRE(line.size() == 1);
    CHECK_THAT(x.value(line[0]->points[0].x_mm), Catch::Matchers::WithinAbs(threshold, 1e-9));
    double axis_top = -1.0;
    for (const auto* t : shapes_of<Text>(list, "plot:x-tick")) axis_top = std::stod(t->text);
    for (const RateBar& b : bars) {
      INFO("scale " << scale << ", " << b.label);
      const auto dot = shapes_of<Symbol>(list, "plot:rate:" + b.label);
      REQUIRE(dot.size() == 1);
      CHECK_THAT(x.value(dot[0]->centre.x_mm), Catch::Matchers::WithinAbs(b.rate, 1e-9));
      CHECK(dot[0]->stroke.token == (b.rate > threshold ? style.danger : style.text));
      const auto whisker = shapes_of<Path>(list, "plot:interval:" + b.label);
      REQUIRE(whisker.size() == 1);
      CHECK_THAT(x.value(whisker[0]->points[0].x_mm), Catch::Matchers::WithinAbs(b.low, 1e-9));
      CHECK_THAT(x.value(whisker[0]->points[1].x_mm), Catch::Matchers::WithinAbs(b.high, 1e-9));
      CHECK(b.high <= axis_top + 1e-9);  // the axis holds every interval
      CHECK(shapes_of<Text>(list, "plot:count:" + b.label)[0]->text ==
            fmt::format("{} runs", b.runs));
    }
  }
}

TEST_CASE("the heat map shades its cells in the order of their rates and prints each",
          "[chart][study]") {
  HeatMap map{"rate",
              "safety_radius_m",
              "avoidance.margin_deg",
              {"400", "500", "600"},
              {"0.5", "1", "2"},
              {},
              {}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  for (std::size_t k = 0; k < 9; ++k) map.values.push_back(k == 4 ? 0.0 : u(rng));
  map.values[7] = std::nan("");
  map.notes.assign(9, "min 1.02");
  const DisplayList list = build_heat_map(map, figure_preset("double"));
  const auto cells = shapes_of<Path>(list, "heatmap:cell");
  const auto labels = shapes_of<Text>(list, "heatmap:value");
  REQUIRE(cells.size() == 9);
  REQUIRE(labels.size() == 9);
  CHECK(shapes_of<Text>(list, "heatmap:note").size() == 9);
  const double top = *std::max_element(map.values.begin(), map.values.begin() + 7);
  for (std::size_t k = 0; k < 9; ++k) {
    INFO("cell " << k);
    const double v = map.values[k];
    CHECK(labels[k]->text == (std::isfinite(v) ? fmt::format("{:.4f}", v) : "no runs"));
    const double opacity = cells[k]->fill ? cells[k]->fill->opacity : 0.0;
    if (!std::isfinite(v) || v == 0.0) {
      CHECK_FALSE(cells[k]->fill);  // no runs or no violation: unshaded
      continue;
    }
    CHECK(opacity > 0.0);
    CHECK(opacity <= 1.0);
    if (v == top) CHECK(opacity >= 0.85);  // the largest rate is dark whatever its size
    for (std::size_t j = 0; j < 9; ++j) {
      if (!std::isfinite(map.values[j]) || map.values[j] == 0.0) continue;
      const double other = cells[j]->fill->opacity;
      if (map.values[j] < v) CHECK(other < opacity);
    }
  }
  // Rows top to bottom, columns left to right, as the labels say.
  CHECK(cells[0]->points[0].y_mm < cells[3]->points[0].y_mm);
  CHECK(cells[0]->points[0].x_mm < cells[1]->points[0].x_mm);
  CHECK(shapes_of<Text>(list, "heatmap:row:500")[0]->anchor.y_mm ==
        Approx((cells[3]->points[0].y_mm + cells[3]->points[2].y_mm) / 2));
}
