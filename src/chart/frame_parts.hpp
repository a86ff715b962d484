#pragma once
// The parts of a key-frame chart, one function per layer group, sharing one context.

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "label_placer.hpp"
#include "vochart/chart/keyframe_chart.hpp"

namespace vochart::chart::detail {

struct FrameContext {
  const SimResult& result;
  const KeyFrame& frame;
  const Instant& now;
  const ChartStyle& style;
  const Viewport& view;
  const TextMetrics& metrics;
  DisplayList& out;
  LabelPlacer& labels;
  std::string prefix;  ///< prepended to every role

  void add(Layer layer, const std::string& role, Shape shape) const {
    out.add(layer, prefix + role, std::move(shape));
  }
  PointMm page(const Eigen::Vector2d& ne_m) const { return view.to_page(ne_m); }
  Eigen::Vector2d own_position() const { return {now.own.x_m, now.own.y_m}; }
  const std::string& target_name(std::size_t i) const { return result.scenario.targets[i].name; }
  /// The decision acts on target i and the current course lies in its cone: drawn red.
  bool threat(std::size_t i) const {
    const TargetAssessment& a = now.decision.targets[i];
    return a.conflict && a.considered;
  }
  /// The decision left target i out of the forbidden set: drawn as ignored.
  bool ignored(std::size_t i) const { return !now.decision.targets[i].considered; }
  /// Whether a point is on the chart (ships off it get no symbol and no label).
  bool on_chart(PointMm p) const { return view.area().contains(p); }
  /// Clips a polyline to the chart area and adds every piece.
  void add_clipped(Layer layer, const std::string& role, const std::vector<PointMm>& points,
                   const StrokeStyle& stroke) const;
  Text text(std::string s, double scale = 1.0, bool bold = false) const;
};

StrokeStyle stroke(const std::string& token, double width_mm, std::vector<double> dash = {},
                   double opacity = 1.0);
/// S-52 transparency level n (0..3): opacity 1 − 0.25·n.
FillStyle fill(const std::string& token, int transparency = 0);
/// Short English formats with units (ECDIS abbreviations). Times are core's compact_time_text
/// (docs/chart-conventions.md "Times").
std::string format_course(double deg);  ///< "012.3°"
std::string format_nm(double m);        ///< "2.31 NM"
std::string format_speed(double mps);   ///< "11.8 kn"
/// A data-box TCPA cell (docs/chart-conventions.md "Times"): "4 min 12 s", "opening" once the
/// CPA is past, "≥ 1 h" from kTcpaShownS (rounded to whole seconds), "—" without relative motion.
std::string tcpa_text(const ClosestApproach& cpa);
inline constexpr double kTcpaShownS = 3600.0;

// Layers, in drawing order (each adds to its own Layer, so call order matters only for labels).
void draw_sea(const FrameContext& c);
void draw_graticule(const FrameContext& c, bool labels);
void draw_hazards_and_circles(const FrameContext& c);
/// The decision's action range as a dashed ring around the own ship (its label: draw_labels).
void draw_action_range(const FrameContext& c);
/// "ignored: beyond action range" and the like, for a target the decision left out; empty if not.
std::string ignored_note(const TargetAssessment& a);
void draw_collision_cones(const FrameContext& c);
void draw_course_rose(const FrameContext& c);
void draw_tracks(const FrameContext& c);
void draw_targets(const FrameContext& c);
void draw_own_ship(const FrameContext& c);
/// Labels for ships, hazards and the rose marks, placed clear of every symbol and line drawn so
/// far.
void draw_labels(const FrameContext& c);
/// A scale bar: a round length near kScaleBarMm × size_scale on the page, at most max_mm.
inline constexpr double kScaleBarMm = 25.0;
struct ScaleBar {
  double length_m = 0.0;
  double length_mm = 0.0;
  int segments = 1;
  std::string label;  ///< "1 NM"
};
ScaleBar scale_bar_for(double mm_per_m, double size_scale, double max_mm);
/// North arrow, scale bar and panel label, each in a corner that no ship, rose or safety circle of
/// the run's key frames (or, failing that, of this frame) reaches; blocks their boxes.
void draw_furniture(const FrameContext& c);

/// The corners of a chart, in the order of the enumerators' values.
enum class Corner { TopLeft = 0, TopRight = 1, BottomLeft = 2, BottomRight = 3 };
struct FurnitureCorners {
  Corner north = Corner::TopLeft;
  Corner scale = Corner::BottomLeft;
  Corner label = Corner::TopRight;
};
struct FurniturePiece {
  Layer layer;
  std::string role;
  Shape shape;
};
/// One furniture item placed in its corner: its shapes, their bounds, and the boxes it keeps
/// labels out of (its texts are fixed labels besides).
struct FurnitureItem {
  std::vector<FurniturePiece> pieces;
  RectMm box;
  std::vector<RectMm> blocks;
};
/// How far furniture sits in from the chart's border.
double furniture_edge_mm(const ChartStyle& st);
FurnitureItem north_arrow_at(const RectMm& area, const ChartStyle& st, const TextMetrics& metrics,
                             Corner corner);
FurnitureItem scale_bar_at(const RectMm& area, const ChartStyle& st, const Viewport& view,
                           const TextMetrics& metrics, Corner corner);
FurnitureItem panel_label_at(const RectMm& area, const ChartStyle& st, const TextMetrics& metrics,
                             const std::string& label, Corner corner);
/// "(b) 1 min 58 s"; replay frames between key frames (label '\0') show "t = 1 min 58 s".
std::string panel_label_text(const KeyFrame& frame, double t_s);
/// The boxes of the own ship's rose, the target and hazard symbols and the safety circles at
/// one instant (those that reach the chart), as drawn with `st` in `view`.
std::vector<RectMm> symbol_boxes(const SimResult& result, std::size_t instant, const Viewport& view,
                                 const ChartStyle& st);
struct CornerChoice {
  FurnitureCorners corners;
  int symbols_hidden = 0;  ///< symbol boxes the furniture meets (0: every item is over free sea)
};
/// The furniture corners for the charts of `frames` in `view`: those hiding the fewest symbols,
/// and of those the nearest to the usual ones.
CornerChoice furniture_corners(const SimResult& result, std::span<const KeyFrame> frames,
                               const Viewport& view, const ChartStyle& st,
                               const TextMetrics& metrics);
/// A place for a velocity inset of `side_mm` inside the chart that hides no ship, safety
/// circle, course rose or furniture (call it after the ships are drawn, before the labels);
/// nothing when every place along the border hides something.
std::optional<RectMm> free_inset_box(const FrameContext& c, double side_mm);
void draw_velocity_inset(const FrameContext& c, const RectMm& box);
/// "VELOCITY SPACE" where it fits `width_mm` in bold at `size_mm`, else "VELOCITY".
std::string velocity_inset_title(const TextMetrics& metrics, double size_mm, double width_mm);
void draw_data_box(const FrameContext& c, const RectMm& box);
/// The rows the data box of an instant needs.
int data_box_rows(const Decision& decision);
/// A furniture panel: page-filled, bordered.
void panel(DisplayList& out, const std::string& role, const RectMm& box, const ChartStyle& st);
/// A furniture text at the style's size.
Text make_text(const ChartStyle& st, std::string s, PointMm at, Anchor align, bool bold = false);
/// The same in the colour of `token`.
Text token_text(const ChartStyle& st, std::string s, PointMm at, Anchor align,
                const std::string& token, bool bold = false);
/// What a legend explains besides what every frame shows: the kinds of things in its frames.
struct LegendContent {
  bool any_static = false;
  std::optional<double> action_range_m;  ///< the range ring
  bool beyond_range = false;             ///< a target ignored beyond the action range
  bool standing_on = false;              ///< a target ignored while standing on
};
/// The legend of a figure showing `frames` of `result`.
LegendContent legend_content(const SimResult& result, std::span<const KeyFrame> frames);
/// The legend of a figure that may show any instant of `result` (a replay).
LegendContent legend_content_of_run(const SimResult& result);
/// The legend: entries in rows and columns filling `box`.
void draw_legend(DisplayList& out, const RectMm& box, const ChartStyle& style,
                 const TextMetrics& metrics, const LegendContent& content,
                 const std::string& prefix);
/// The height a legend of `box_width_mm` needs.
double legend_height_mm(double box_width_mm, const ChartStyle& style, const TextMetrics& metrics,
                        const LegendContent& content);

}  // namespace vochart::chart::detail
