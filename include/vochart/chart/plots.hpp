#pragma once
// Time-series plots through the same display list: course ψ and ψd, rudder δ, range to each
// target (with R and the CPAs), DCPA and TCPA, each with the key-frame instants marked.

#include <span>
#include <string>
#include <vector>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::chart {

enum class PlotKind { Course, Rudder, Range, Dcpa, Tcpa };

/// Every kind, in file order.
std::span<const PlotKind> all_plot_kinds();
/// "course", "rudder", "range", "dcpa", "tcpa" (files plot-<name>.*).
const char* plot_kind_name(PlotKind kind);

/// One plot on a preset.plot_width_mm × preset.plot_height_mm page, sizes scaled by preset.scale.
/// Every plot of a run on one preset has the same axes box: the tick column is the widest over
/// all kinds. Units are the charts': ranges and CPAs in NM, TCPA in min, time in s.
DisplayList build_plot(const SimResult& result, PlotKind kind, const FigurePreset& preset,
                       std::span<const KeyFrame> frames, const ChartStyle& base_style = {},
                       const TextMetrics* metrics = nullptr);

/// What a plot shows, in data units; the generic layout draws it (axes, ticks, legend).
struct PlotSeries {
  std::string label;
  std::string token;
  std::vector<double> dash_mm;  ///< at scale 1
  std::vector<double> t_s;
  std::vector<double> value;
};
struct PlotMarker {
  double t_s = 0.0;
  double value = 0.0;
  std::string label;
  std::string token;
};
struct PlotLevel {
  double value = 0.0;
  std::string label;
  std::string token;
};
struct PlotSpec {
  std::string y_label;  ///< with unit, e.g. "ψ (°)"; printed above the axis, unrotated
  std::string y_unit;   ///< the unit of y_label alone ("min"), for the notes on clipped values
  std::string x_label = "t (s)";
  std::vector<PlotSeries> series;
  std::vector<PlotMarker> markers;
  std::vector<PlotLevel> levels;
  std::vector<std::pair<double, char>> keyframes;  ///< instant and label
  double y_min_limit = -1e300;  ///< the y range never goes below / above these; values beyond
  double y_max_limit = 1e300;   ///< are clipped at the axis, and a note there says so
  bool courses = false;         ///< tick labels as courses 000…359
};

/// Lays out a plot on a page of the given size. The y tick labels take a column at least
/// `tick_column_mm` wide, so that plots drawn with the same column share their axes box.
DisplayList draw_plot(const PlotSpec& spec, double width_mm, double height_mm,
                      const ChartStyle& style, const TextMetrics& metrics,
                      double tick_column_mm = 0.0);
/// The width of the widest y tick label `draw_plot` would write for `spec`.
double y_tick_width_mm(const PlotSpec& spec, const ChartStyle& style, const TextMetrics& metrics);

}  // namespace vochart::chart
