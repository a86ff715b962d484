// The key-frame labels of the time-series plots: each beside its own line, inside the plot, and
// clear of every other text of the plot, however close the key frames lie on the time axis.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "support/generated_encounters.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/sim/simulator.hpp"

using namespace vochart::chart;

namespace {

// A range plot over [0, duration] with a safety level, frames at `times` labelled a, b, ...;
// `clipped` puts values above the limit, so that the note about them stands at the top right.
PlotSpec spec_with(const std::vector<double>& times, double duration_s, bool clipped) {
  PlotSpec spec;
  spec.y_label = "RNG (NM)";
  spec.y_unit = "NM";
  spec.y_max_limit = 8.0;
  PlotSeries s{"TS1", "CHGRN", {}, {}, {}};
  for (int k = 0; k <= 100; ++k) {
    const double t = duration_s * k / 100.0;
    s.t_s.push_back(t);
    s.value.push_back((clipped ? 10.0 : 6.0) * std::abs(std::cos(t / duration_s * 3.0)));
  }
  spec.series.push_back(s);
  spec.levels.push_back({0.27, "R = 0.27 NM", "CHRED"});
  for (std::size_t i = 0; i < times.size(); ++i)
    spec.keyframes.emplace_back(times[i], static_cast<char>('a' + i));
  return spec;
}

RectMm plot_area(const DisplayList& plot) {
  const auto& axes = std::get<Path>(plot.find("plot:axes")->shape).points;
  return {axes[0].x_mm, axes[0].y_mm, axes[2].x_mm - axes[0].x_mm, axes[1].y_mm - axes[0].y_mm};
}

// Checks every key-frame label of `plot` against its line and every other text.
void check_labels(const DisplayList& plot, std::size_t frames) {
  const TextMetrics& metrics = default_text_metrics();
  const RectMm area = plot_area(plot);
  const std::vector<const Item*> lines = plot.find_all("plot:keyframe");
  std::vector<RectMm> boxes;
  std::vector<double> line_x;
  for (const Item* item : lines) {
    if (item->role != "plot:keyframe") continue;
    line_x.push_back(std::get<Path>(item->shape).points.front().x_mm);
  }
  const std::vector<const Item*> labels = plot.find_all("plot:keyframe-label:");
  REQUIRE(labels.size() == frames);
  REQUIRE(line_x.size() == frames);
  for (std::size_t i = 0; i < frames; ++i) {
    const Text& label = std::get<Text>(labels[i]->shape);
    const RectMm box = text_box(label, metrics);  // with its backing
    INFO("label " << i << " at x " << box.x_mm << " y " << box.y_mm << ", line at " << line_x[i]);
    // The text inside the plot (its backing may reach over the frame), its line at one side of
    // it, within a gap.
    const RectMm text = box.inflated(-0.15 * label.size_mm);
    CHECK(text.x_mm >= area.x_mm - 1e-9);
    CHECK(text.right_mm() <= area.right_mm() + 1e-9);
    CHECK(text.y_mm >= area.y_mm - 1e-9);
    CHECK(text.bottom_mm() <= area.bottom_mm() + 1e-9);
    const double left_gap = box.x_mm - line_x[i], right_gap = line_x[i] - box.right_mm();
    CHECK(((left_gap > 0 && left_gap < 2.0) || (right_gap > 0 && right_gap < 2.0)));
    boxes.push_back(box);
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      INFO("labels " << i << " and " << j);
      CHECK_FALSE(boxes[i].intersects(boxes[j]));
    }
  }
  for (const Item& item : plot.items) {
    const auto* t = std::get_if<Text>(&item.shape);
    if (!t || item.role.rfind("plot:keyframe-label:", 0) == 0) continue;
    const RectMm other = text_box(*t, metrics);
    for (const RectMm& box : boxes) {
      INFO(item.role << " '" << t->text << "'");
      CHECK_FALSE(box.intersects(other));
    }
  }
}

}  // namespace

TEST_CASE("key-frame labels in a plot never overprint one another or the plot's other texts") {
  const ChartStyle style;
  const TextMetrics& metrics = default_text_metrics();
  SECTION("frames the minimum spacing apart on axes of every length, at the start and the end") {
    for (const double duration : {600.0, 4500.0, 36000.0}) {
      for (const bool clipped : {false, true}) {
        INFO("duration " << duration << (clipped ? ", clipped" : ""));
        const std::vector<double> times{0.0, duration - 270.0, duration - 180.0, duration - 90.0,
                                        duration};
        check_labels(draw_plot(spec_with(times, duration, clipped), 180.0, 80.0, style, metrics),
                     times.size());
      }
    }
  }
  // A label takes one row of its side, so a plot with at least as many rows as labels and
  // other texts' rows (the level's label, the note on clipped values: two) has room for each.
  SECTION("random key frames: clustered, spread or all at one instant") {
    const auto rows = [&](double width_mm, double height_mm) {
      const DisplayList plot =
          draw_plot(spec_with({0.0}, 100.0, false), width_mm, height_mm, style, metrics);
      const RectMm label =
          text_box(std::get<Text>(plot.find("plot:keyframe-label:a")->shape), metrics);
      return static_cast<std::size_t>(plot_area(plot).height_mm /
                                      (label.height_mm + 0.7 * style.gap_mm));
    };
    const std::size_t small_rows = rows(120.0, 70.0), large_rows = rows(180.0, 100.0);
    INFO("rows " << small_rows << ", " << large_rows);
    REQUIRE(small_rows >= 4);
    std::mt19937_64 rng(2026);
    for (int trial = 0; trial < 400; ++trial) {
      const bool small = trial % 4 < 2;
      const double duration = std::uniform_real_distribution<double>(100.0, 20000.0)(rng);
      const auto count =
          std::uniform_int_distribution<std::size_t>(1, (small ? small_rows : large_rows) - 3)(rng);
      const double centre = std::uniform_real_distribution<double>(0.0, duration)(rng);
      const double spread = duration * std::uniform_real_distribution<double>(0.0, 0.3)(rng);
      std::vector<double> times;
      for (std::size_t i = 0; i < count; ++i) {
        times.push_back(std::clamp(
            centre + std::uniform_real_distribution<double>(-spread, spread)(rng), 0.0, duration));
      }
      std::sort(times.begin(), times.end());
      INFO("trial " << trial << ": " << count << " frames over " << duration << " s");
      const bool clipped = trial % 2 == 0;
      const DisplayList plot =
          small ? draw_plot(spec_with(times, duration, clipped), 120.0, 70.0, style, metrics)
                : draw_plot(spec_with(times, duration, clipped), 180.0, 100.0, style, metrics);
      check_labels(plot, times.size());
    }
  }
  SECTION("frames far apart keep the top row, right of their lines") {
    const std::vector<double> times{0.0, 1500.0, 3000.0, 4000.0};
    const DisplayList plot =
        draw_plot(spec_with(times, 4500.0, false), 180.0, 80.0, style, metrics);
    check_labels(plot, times.size());
    const std::vector<const Item*> labels = plot.find_all("plot:keyframe-label:");
    for (const Item* label : labels) {
      CHECK(std::get<Text>(label->shape).anchor.y_mm ==
            std::get<Text>(labels.front()->shape).anchor.y_mm);
      CHECK(std::get<Text>(label->shape).align == Anchor::TopLeft);
    }
  }
  SECTION("the shipped and generated runs, every plot on every preset") {
    std::vector<vochart::SimResult> runs;
    for (const auto& f : vochart::test::shipped_scenario_files())
      runs.push_back(vochart::simulate(vochart::io::load_scenario_file(f)));
    for (const auto& g : vochart::test::generated_encounters())
      runs.push_back(vochart::simulate(g.scenario));
    for (const char* preset : {"single", "double", "slide"}) {
      for (const vochart::SimResult& r : runs) {
        for (const PlotKind kind : all_plot_kinds()) {
          INFO(preset << " " << r.scenario.name << " " << plot_kind_name(kind));
          check_labels(build_plot(r, kind, figure_preset(preset), r.keyframes), r.keyframes.size());
        }
      }
    }
  }
}
