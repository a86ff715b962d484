#include "vochart/chart/keyframe_chart.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart {

namespace detail {

StrokeStyle stroke(const std::string& token, double width_mm, std::vector<double> dash,
                   double opacity) {
  return StrokeStyle{token, width_mm, std::move(dash), opacity};
}

FillStyle fill(const std::string& token, int transparency) {
  return FillStyle{token, 1.0 - 0.25 * std::clamp(transparency, 0, 3)};
}

std::string format_course(double deg) {
  const double d = std::round(wrap_360(deg) * 10.0) / 10.0;
  return fmt::format("{:05.1f}°", d >= 360.0 ? 0.0 : d);
}
std::string format_nm(double m) { return fmt::format("{:.2f} NM", m_to_nm(m)); }
std::string format_speed(double mps) { return fmt::format("{:.1f} kn", mps_to_knots(mps)); }

void FrameContext::add_clipped(Layer layer, const std::string& role,
                               const std::vector<PointMm>& points, const StrokeStyle& s) const {
  for (auto& piece : clip_polyline(points, view.area())) {
    add(layer, role, Path{std::move(piece), false, s, std::nullopt});
  }
}

Text FrameContext::text(std::string s, double scale, bool bold) const {
  Text t;
  t.text = std::move(s);
  t.size_mm = style.text_mm * scale;
  t.bold = bold;
  t.token = style.text;
  return t;
}

}  // namespace detail

using namespace detail;

namespace {

// The zoom-out steps chart_viewport may take to free the furniture's corners, each 5 % smaller a
// scale, so at most 1.25×: beyond that the encounter shrinks into the middle of the chart, which
// is what fitting the view to it is for.
constexpr int kFurnitureZoomSteps = 5;
constexpr double kFurnitureZoomStep = 0.05;

// The smallest and largest safety radius of the targets (0 without targets).
std::pair<double, double> radius_range_m(const SimResult& result) {
  if (result.scenario.targets.empty()) return {0.0, 0.0};
  double lo = result.scenario.targets.front().radius_m, hi = lo;
  for (const TargetSpec& t : result.scenario.targets) {
    lo = std::min(lo, t.radius_m);
    hi = std::max(hi, t.radius_m);
  }
  return {lo, hi};
}

}  // namespace

WorldBounds encounter_bounds(const SimResult& result) {
  VOCHART_CHECK(!result.instants.empty(), "a run without instants has no encounter");
  std::size_t first = 0, last = result.instants.size() - 1;
  if (!result.keyframes.empty()) {
    first = last;
    last = 0;
    for (const KeyFrame& f : result.keyframes) {
      first = std::min(first, f.instant);
      last = std::max(last, f.instant);
    }
  }
  const double own_margin_m = kViewMarginRadii * radius_range_m(result).second;
  WorldBounds box;
  auto positions_at = [&](std::size_t k) {
    const Instant& in = result.instants[k];
    box.include({in.own.x_m, in.own.y_m}, own_margin_m);
    for (std::size_t i = 0; i < in.targets.size(); ++i) {
      box.include(in.targets[i].position_m, kViewMarginRadii * result.scenario.targets[i].radius_m);
    }
  };
  // Every 400th of the span is enough for a box; the key frames are added exactly.
  const std::size_t stride = std::max<std::size_t>(1, (last - first) / 400);
  for (std::size_t k = first; k <= last; k += stride) positions_at(k);
  positions_at(last);
  for (const KeyFrame& f : result.keyframes) positions_at(f.instant);
  return box;
}

Viewport chart_viewport(const SimResult& result, const RectMm& area, const ChartStyle& style,
                        const std::optional<WorldBounds>& fit_bounds, const TextMetrics& metrics) {
  const auto& v = result.scenario.view;
  if (v && !fit_bounds) return Viewport::centred(area, v->center_x_m, v->center_y_m, v->width_m);
  // Room for the course rose (and its ψ labels) around a ship at the edge of the box; the rose
  // is capped by the scale the first fit gives, and a second fit leaves room for it.
  const WorldBounds box = fit_bounds ? *fit_bounds : encounter_bounds(result);
  auto rose_room_mm = [&](const ChartStyle& st) {
    return std::max(style.margin_mm, st.rose_radius_mm + st.rose_band_mm + style.text_mm);
  };
  const Viewport first = Viewport::fit(box, area, rose_room_mm(style));
  Viewport view = Viewport::fit(box, area, rose_room_mm(capped_to_scale(style, result, first)));
  if (fit_bounds || result.keyframes.empty()) return view;
  // The key frames' furniture needs a corner free of ships and roses each: when three corners
  // are not free, zoom out a step at a time (the ships draw in, the corners clear).
  const Viewport fit = view;
  const Eigen::Vector2d centre = fit.to_world(fit.area().centre());
  for (int k = 1; k <= kFurnitureZoomSteps; ++k) {
    if (furniture_corners(result, result.keyframes, view, capped_to_scale(style, result, view),
                          metrics)
            .symbols_hidden == 0)
      break;
    view = Viewport(area, centre.x(), centre.y(), fit.mm_per_m() / (1.0 + k * kFurnitureZoomStep));
  }
  return view;
}

ChartStyle capped_to_scale(const ChartStyle& style, const SimResult& result, const Viewport& view) {
  const double r_mm = radius_range_m(result).first * view.mm_per_m();
  if (r_mm <= 0.0) return style;
  ChartStyle out = style;
  out.rose_radius_mm =
      std::clamp(kRoseRadiusPerR * r_mm, kRoseFloor * style.rose_radius_mm, style.rose_radius_mm);
  out.own_ship_mm =
      std::clamp(kOwnShipPerR * r_mm, kOwnShipFloor * style.own_ship_mm, style.own_ship_mm);
  return out;
}

namespace {

// The inset's side inside a chart: about a third of the panel, smaller when that hides something.
constexpr double kInsetSides[] = {0.36, 0.31};

// Draws one chart in `view` (chart_viewport of its area: the caller keeps it for what it draws
// beside the chart); with `free_inset` the inset goes where it hides nothing, and when there is
// no such place nothing is drawn and the result is false.
bool draw_panel(DisplayList& out, const Viewport& view, std::optional<RectMm> inset_box,
                bool free_inset, const SimResult& result, const KeyFrame& frame,
                const ChartStyle& style, bool grid_labels, const TextMetrics& metrics,
                const std::string& prefix) {
  VOCHART_CHECK(frame.instant < result.instants.size(),
                "key frame instant " + std::to_string(frame.instant) + " outside the run");
  const RectMm& area = view.area();
  const std::size_t mark = out.items.size();
  const ChartStyle chart_style = capped_to_scale(style, result, view);
  LabelPlacer labels(area.inflated(-0.5 * style.gap_mm), metrics);
  const FrameContext c{result,      frame,  result.instants[frame.instant],
                       chart_style, view,   metrics,
                       out,         labels, prefix};
  draw_sea(c);
  draw_furniture(c);
  draw_action_range(c);
  draw_hazards_and_circles(c);
  draw_collision_cones(c);
  draw_tracks(c);
  draw_targets(c);
  draw_own_ship(c);
  draw_course_rose(c);
  if (free_inset) {
    for (double share : kInsetSides) {
      inset_box = free_inset_box(c, std::min(area.width_mm, area.height_mm) * share);
      if (inset_box) break;
    }
    if (!inset_box) {
      out.items.resize(mark);
      return false;
    }
  }
  if (inset_box && area.intersects(*inset_box)) labels.block(inset_box->inflated(style.gap_mm));
  draw_labels(c);
  draw_graticule(c, grid_labels);
  if (inset_box) draw_velocity_inset(c, *inset_box);
  return true;
}

// The page of build_keyframe: the chart on the left, the sidebar (inset, data box, legend) right.
constexpr double kPageEdgeMm = 3.0;
constexpr double kSidebarMm = 90.0;

RectMm keyframe_chart_area() {
  const double edge = kPageEdgeMm;
  return {edge, edge, kKeyFrameWidthMm - kSidebarMm - 3 * edge, kKeyFrameHeightMm - 2 * edge};
}

// The boxes of build_keyframe's page: the chart on the left; on the right the velocity inset,
// the data box and the legend. When the three do not fit (many targets), the inset gives up
// height down to kMinInsetMm and then the legend becomes a strip under the chart.
struct PageLayout {
  RectMm chart, inset, legend;
  double data_h = 0.0;
  bool legend_in_sidebar = true;
  LegendContent legend_shows;
};

// For one key frame, or with `frame` null for every frame of a replay alike: then the data box
// has room for the most rows and the legend for every entry the run ever shows, so that the
// chart does not move from frame to frame.
PageLayout page_layout(const SimResult& result, const KeyFrame* frame, const ChartStyle& style,
                       const TextMetrics& metrics) {
  constexpr double kMinInsetMm = 40.0;
  const double edge = kPageEdgeMm;
  const double sidebar_mm = kSidebarMm;
  const double side_x = kKeyFrameWidthMm - sidebar_mm - edge;
  PageLayout out;
  int rows = 0;
  if (frame) {
    rows = data_box_rows(result.instants.at(frame->instant).decision);
    const KeyFrame frames[] = {*frame};
    out.legend_shows = legend_content(result, frames);
  } else {
    for (const Instant& in : result.instants) rows = std::max(rows, data_box_rows(in.decision));
    out.legend_shows = legend_content_of_run(result);
  }
  const double line = 1.3 * style.text_mm;
  out.data_h = rows * line + line * 0.6;
  const double legend_h = legend_height_mm(sidebar_mm, style, metrics, out.legend_shows);
  const double room = kKeyFrameHeightMm - 4 * edge - out.data_h;
  out.legend_in_sidebar = room - legend_h >= kMinInsetMm;
  const double inset_side =
      std::clamp(out.legend_in_sidebar ? room - legend_h : room, kMinInsetMm, sidebar_mm);
  out.chart = keyframe_chart_area();
  out.legend = {side_x, 0.0, sidebar_mm, legend_h};
  if (!out.legend_in_sidebar) {
    out.legend.x_mm = edge;
    out.legend.width_mm = out.chart.width_mm;
    out.legend.height_mm = legend_height_mm(out.chart.width_mm, style, metrics, out.legend_shows);
    out.chart.height_mm -= out.legend.height_mm + edge;
    out.legend.y_mm = out.chart.bottom_mm() + edge;
  }
  out.inset = {side_x, edge, sidebar_mm, inset_side};
  return out;
}

}  // namespace

Viewport keyframe_viewport(const SimResult& result, const KeyFrameOptions& options) {
  const TextMetrics& metrics = options.metrics ? *options.metrics : default_text_metrics();
  return chart_viewport(result, page_layout(result, nullptr, options.style, metrics).chart,
                        options.style, options.fit_bounds, metrics);
}

bool draw_keyframe_panel(DisplayList& out, const RectMm& area, const SimResult& result,
                         const KeyFrame& frame, const ChartStyle& style,
                         const PanelContent& content, const TextMetrics& metrics,
                         const std::string& role_prefix) {
  RectMm chart = area;
  std::optional<RectMm> inset;
  const bool column = content.inset && (content.place == InsetPlace::Column ||
                                        area.width_mm > 1.25 * area.height_mm);
  if (column) {
    // Wide panels (slides), or no free place: the inset gets its own column, the chart keeps
    // every ship in view.
    const double side = std::min(area.height_mm * 0.62, area.width_mm * 0.3);
    chart.width_mm -= side + style.gap_mm;
    inset = RectMm{chart.right_mm() + style.gap_mm, area.y_mm, side, side};
  }
  return draw_panel(out, chart_viewport(result, chart, style, std::nullopt, metrics), inset,
                    content.inset && !column, result, frame, style, content.grid_labels, metrics,
                    role_prefix);
}

DisplayList build_keyframe(const SimResult& result, const KeyFrame& frame,
                           const KeyFrameOptions& options) {
  const TextMetrics& metrics = options.metrics ? *options.metrics : default_text_metrics();
  const ChartStyle& style = options.style;
  DisplayList out;
  out.width_mm = kKeyFrameWidthMm;
  out.height_mm = kKeyFrameHeightMm;
  out.background_token = style.page;

  // A replay (fit_bounds) lays every frame out alike: its chart does not move.
  const PageLayout page =
      page_layout(result, options.fit_bounds ? nullptr : &frame, style, metrics);
  const double edge = kPageEdgeMm;
  const RectMm& chart = page.chart;
  const RectMm& inset = page.inset;
  RectMm legend = page.legend;
  // One view for the chart and the data box beside it (the fit searches the furniture's corners).
  const Viewport view = chart_viewport(result, chart, style, options.fit_bounds, metrics);
  draw_panel(out, view, inset, false, result, frame, style, true, metrics, "");
  const RectMm data{inset.x_mm, inset.bottom_mm() + edge, inset.width_mm, page.data_h};
  {
    LabelPlacer unused(data, metrics);
    const FrameContext c{result, frame, result.instants[frame.instant], style, view, metrics, out,
                         unused, ""};
    draw_data_box(c, data);
  }
  if (page.legend_in_sidebar) legend.y_mm = data.bottom_mm() + edge;
  draw_legend(out, legend, style, metrics, page.legend_shows, "");
  out.sort_by_layer();
  return out;
}

}  // namespace vochart::chart
