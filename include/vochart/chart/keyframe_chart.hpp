#pragma once
// Key-frame charts (the paper's Fig. 1, 2, 4, 5 drawn the way an ECDIS shows them): from a run and
// one of its instants, a display list in page millimetres. No backend needed.

#include <optional>
#include <span>
#include <vector>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/chart/viewport.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::chart {

struct KeyFrameOptions {
  ChartStyle style;                      ///< display sizes; panels scale them
  const TextMetrics* metrics = nullptr;  ///< null: DejaVu Sans estimate
  /// The world box the chart fits instead of the encounter and the scenario's `view` block
  /// (replays frame each instant so, docs/chart-conventions.md "Replays").
  std::optional<WorldBounds> fit_bounds;
};

/// Where a panel's velocity-space inset goes.
enum class InsetPlace {
  Free,    ///< inside the chart, at a place along its border that hides nothing
  Column,  ///< in a column of its own right of a narrower chart (wide panels always)
};

/// What a panel shows besides the chart.
struct PanelContent {
  bool inset = true;  ///< velocity-space inset (see InsetPlace)
  bool grid_labels = true;
  InsetPlace place = InsetPlace::Free;
};

/// Around every ship the view keeps this many of its safety radii (the own ship: the largest R).
inline constexpr double kViewMarginRadii = 1.5;
/// The course rose's radius and the own-ship symbol's diameter follow the chart scale: at most
/// these multiples of the smallest R on the page, at least these fractions of the style's size.
inline constexpr double kRoseRadiusPerR = 1.2;
inline constexpr double kRoseFloor = 0.3;
inline constexpr double kOwnShipPerR = 1.0;
inline constexpr double kOwnShipFloor = 0.5;

/// The story's part of the run: every ship at every instant from the first to the last key frame
/// (the whole run without key frames), kViewMarginRadii · R around it, so that all frames of a run
/// share one viewport fitted to the encounter and tracks outside it are clipped.
WorldBounds encounter_bounds(const SimResult& result);

/// The viewport of a chart area: `fit_bounds` fitted when given, else the scenario's `view` block
/// when it has one, else the fitted encounter; fits leave room for the course rose, and the
/// encounter's fit zooms out until the key frames leave a corner free for each furniture item
/// (`metrics` measures the panel label).
Viewport chart_viewport(const SimResult& result, const RectMm& area, const ChartStyle& style,
                        const std::optional<WorldBounds>& fit_bounds = std::nullopt,
                        const TextMetrics& metrics = default_text_metrics());

/// The style a chart of `view` draws with: the rose and the own-ship symbol capped relative to the
/// chart scale (kRoseRadiusPerR, kOwnShipPerR) so that they hide no target.
ChartStyle capped_to_scale(const ChartStyle& style, const SimResult& result, const Viewport& view);

/// A stand-alone key frame: a kKeyFrameWidthMm × kKeyFrameHeightMm page with the chart on the
/// left and, on the right, the velocity-space inset, the data box and the legend.
DisplayList build_keyframe(const SimResult& result, const KeyFrame& frame,
                           const KeyFrameOptions& options = {});

/// The viewport of the chart of build_keyframe's page (the area left of the sidebar).
Viewport keyframe_viewport(const SimResult& result, const KeyFrameOptions& options = {});

/// One key frame's chart drawn into `area` of `out` with an already scaled style (the composite's
/// panels). Role names get the prefix `role_prefix` (e.g. "a/"). Returns false, and adds
/// nothing, when the inset was to be placed free and no place hides nothing (draw it again with
/// InsetPlace::Column).
bool draw_keyframe_panel(DisplayList& out, const RectMm& area, const SimResult& result,
                         const KeyFrame& frame, const ChartStyle& style,
                         const PanelContent& content, const TextMetrics& metrics,
                         const std::string& role_prefix = "");

}  // namespace vochart::chart
