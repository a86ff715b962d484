// Generic line-plot layout: nice 1-2-5 ticks, axes with units, key-frame marks, a legend row.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame_parts.hpp"
#include "label_placer.hpp"
#include "page_geometry.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/angles.hpp"

namespace vochart::chart {

namespace {

using detail::token_text;

double nice_step(double span, int target_ticks) {
  const double raw = span / std::max(1, target_ticks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 5.0, 10.0}) {
    if (f * mag >= raw) return f * mag;
  }
  return 10.0 * mag;
}

std::string tick_text(double v, double step, bool courses) {
  if (courses) return fmt::format("{:03.0f}", wrap_360(std::round(v)));
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  const std::string s = fmt::format("{:.{}f}", std::abs(v), decimals);
  return (v < 0 && s.find_first_not_of("0.") != std::string::npos ? "−" : "") + s;
}

// The value axis: the data's range (clamped to the spec's limits), widened to whole ticks.
struct ValueAxis {
  double lo = 0.0, hi = 1.0, step = 1.0;
  std::vector<double> ticks;
  bool clipped_low = false, clipped_high = false;  ///< some value lies beyond a limit
};

constexpr int kMaxTicks = 100;  // nice_step aims at 5 to 8; the bound holds whatever the data

ValueAxis value_axis(const PlotSpec& spec) {
  ValueAxis a;
  double y0 = std::numeric_limits<double>::infinity(), y1 = -y0;
  for (const PlotSeries& s : spec.series) {
    for (double v : s.value) {
      if (!std::isfinite(v)) continue;
      a.clipped_low = a.clipped_low || v < spec.y_min_limit;
      a.clipped_high = a.clipped_high || v > spec.y_max_limit;
      y0 = std::min(y0, std::max(v, spec.y_min_limit));
      y1 = std::max(y1, std::min(v, spec.y_max_limit));
    }
  }
  for (const PlotLevel& l : spec.levels) {
    y0 = std::min(y0, l.value);
    y1 = std::max(y1, l.value);
  }
  if (!(y1 > y0)) {
    y0 = std::isfinite(y0) ? y0 - 1.0 : 0.0;
    y1 = y0 + 2.0;
  }
  a.step = nice_step(y1 - y0, 5);
  a.lo = std::floor(y0 / a.step) * a.step;
  a.hi = std::ceil(y1 / a.step) * a.step;
  a.ticks = detail::multiples_within(a.lo - a.step * 1e-6, a.hi + a.step * 1e-6, a.step, kMaxTicks);
  return a;
}

}  // namespace

double y_tick_width_mm(const PlotSpec& spec, const ChartStyle& st, const TextMetrics& metrics) {
  const ValueAxis y = value_axis(spec);
  double width = 0.0;
  for (double v : y.ticks)
    width =
        std::max(width, metrics.width_mm(tick_text(v, y.step, spec.courses), st.text_mm, false));
  return width;
}

DisplayList draw_plot(const PlotSpec& spec, double width_mm, double height_mm, const ChartStyle& st,
                      const TextMetrics& metrics, double tick_column_mm) {
  using detail::fill;
  using detail::stroke;
  DisplayList out;
  out.width_mm = width_mm;
  out.height_mm = height_mm;
  out.background_token = st.paper;

  double t0 = std::numeric_limits<double>::infinity(), t1 = -t0;
  for (const PlotSeries& s : spec.series) {
    for (double t : s.t_s) {
      t0 = std::min(t0, t);
      t1 = std::max(t1, t);
    }
  }
  if (!(t1 > t0)) t1 = t0 + 1.0;
  const ValueAxis axis_y = value_axis(spec);
  const double y0 = axis_y.lo, y1 = axis_y.hi, y_step = axis_y.step;
  const std::vector<double>& y_ticks = axis_y.ticks;
  const double t_step = nice_step(t1 - t0, 8);

  // Layout: y label above the axis, legend on the same row to the right, tick labels left/below.
  const double pad = 2 * st.gap_mm;
  const double line = 1.3 * st.text_mm;
  // The tick column is the widest of this plot's and the caller's, so that plots of one figure
  // set share their axes box (t = 0 at the same x in each).
  const double tick_w = std::max(tick_column_mm, y_tick_width_mm(spec, st, metrics));
  RectMm area{pad + tick_w + st.gap_mm * 1.5, pad + line * 1.6, 0.0, 0.0};
  area.width_mm = width_mm - area.x_mm - pad - st.gap_mm;
  area.height_mm = height_mm - area.y_mm - pad - 2.0 * line;
  auto px = [&](double t) { return area.x_mm + (t - t0) / (t1 - t0) * area.width_mm; };
  auto py = [&](double v) { return area.bottom_mm() - (v - y0) / (y1 - y0) * area.height_mm; };

  const StrokeStyle grid = stroke(st.neutral, st.thin_mm * 0.6, {}, 0.6);
  const StrokeStyle axis = stroke(st.text, st.thin_mm);
  for (double v : y_ticks) {
    const double y = py(v);
    out.add(Layer::Graticule, "plot:grid",
            Path{{{area.x_mm, y}, {area.right_mm(), y}}, false, grid, std::nullopt});
    out.add(Layer::Furniture, "plot:tick",
            Path{{{area.x_mm - st.time_mark_mm, y}, {area.x_mm, y}}, false, axis, std::nullopt});
    out.add(Layer::Text, "plot:y-tick",
            token_text(st, tick_text(v, y_step, spec.courses),
                       {area.x_mm - st.time_mark_mm - st.gap_mm * 0.5, y}, Anchor::Right, st.text));
  }
  for (double t : detail::multiples_within(t0, t1 + t_step * 1e-6, t_step, kMaxTicks)) {
    const double x = px(t);
    out.add(Layer::Graticule, "plot:grid",
            Path{{{x, area.y_mm}, {x, area.bottom_mm()}}, false, grid, std::nullopt});
    out.add(Layer::Furniture, "plot:tick",
            Path{{{x, area.bottom_mm()}, {x, area.bottom_mm() + st.time_mark_mm}},
                 false,
                 axis,
                 std::nullopt});
    out.add(Layer::Text, "plot:x-tick",
            token_text(st, tick_text(t, t_step, false),
                       {x, area.bottom_mm() + st.time_mark_mm + st.gap_mm * 0.7}, Anchor::Top,
                       st.text));
  }
  detail::add_plot_axes(out, area, axis);
  out.add(Layer::Text, "plot:x-label",
          token_text(st, spec.x_label, {area.right_mm(), height_mm - pad}, Anchor::BottomRight,
                     st.text));
  out.add(Layer::Text, "plot:y-label",
          token_text(st, spec.y_label, {pad, pad}, Anchor::TopLeft, st.text));
  // Values beyond the spec's limits are cut at the axis; say so there, with a wedge pointing
  // the way the line leaves the plot.
  auto clip_note = [&](bool low, double limit) {
    const double cap = kCapHeightEm * st.text_mm;
    const double inset = st.gap_mm * 0.7;
    // The note's capitals span [top, top + cap]; the wedge spans them too, pointing outward.
    const double top = low ? area.bottom_mm() - inset - 1.4 * cap : area.y_mm + inset + 0.4 * cap;
    const double x = low ? area.x_mm + st.gap_mm : area.right_mm() - st.gap_mm - cap;
    const std::vector<PointMm> wedge =
        low ? std::vector<PointMm>{{x, top}, {x + cap, top}, {x + cap / 2, top + cap}}
            : std::vector<PointMm>{{x, top + cap}, {x + cap, top + cap}, {x + cap / 2, top}};
    out.add(Layer::Furniture, low ? "plot:clip-mark:low" : "plot:clip-mark:high",
            Path{wedge, true, std::nullopt, fill(st.text_secondary)});
    const std::string what = fmt::format("{} {}{}: clipped", low ? "below" : "above",
                                         tick_text(limit, y_step, spec.courses),
                                         spec.y_unit.empty() ? "" : " " + spec.y_unit);
    Text t =
        token_text(st, what, {low ? x + cap + st.gap_mm * 0.5 : x - st.gap_mm * 0.5, top + cap / 2},
                   low ? Anchor::Left : Anchor::Right, st.text_secondary);
    t.backing = FillStyle{st.paper, 0.8};
    out.add(Layer::Text, low ? "plot:clip-note:low" : "plot:clip-note:high", t);
  };
  if (axis_y.clipped_low) clip_note(true, spec.y_min_limit);
  if (axis_y.clipped_high) clip_note(false, spec.y_max_limit);

  // The levels' lines and labels: made first, so that the key-frame labels keep clear of the
  // level labels, and added after the key frames, as they are drawn.
  DisplayList levels;
  for (const PlotLevel& l : spec.levels) {
    const double y = py(l.value);
    levels.add(Layer::Hazards, "plot:level",
               Path{{{area.x_mm, y}, {area.right_mm(), y}},
                    false,
                    stroke(l.token, st.medium_mm, st.dash_mm),
                    std::nullopt});
    Text t = token_text(st, l.label, {area.right_mm() - st.gap_mm, y - st.gap_mm * 0.5},
                        Anchor::BottomRight, l.token);
    t.backing = FillStyle{st.paper, 0.8};
    levels.add(Layer::Text, "plot:level-label", t);
  }
  // Key-frame labels at the top, each beside its line: right of it, or left where the right
  // would leave the plot. One that would meet an earlier label or a note there (frames close
  // in time on a long axis) goes down a row, so that no two overprint.
  std::vector<RectMm> taken;
  for (const DisplayList* list : {&out, &levels}) {
    for (const Item& item : list->items) {
      if (const auto* t = std::get_if<Text>(&item.shape);
          t && area.intersects(text_box(*t, metrics)))
        taken.push_back(text_box(*t, metrics).inflated(0.3 * st.gap_mm));
    }
  }
  for (const auto& [t, label] : spec.keyframes) {
    const double x = px(t);
    out.add(Layer::Hazards, "plot:keyframe",
            Path{{{x, area.y_mm}, {x, area.bottom_mm()}},
                 false,
                 stroke(st.text_secondary, st.thin_mm, st.dash_mm),
                 std::nullopt});
    Text k = token_text(st, fmt::format("({})", label), {}, Anchor::TopLeft, st.text_secondary);
    k.backing = FillStyle{st.paper, 0.8};
    k.anchor = {x + st.gap_mm * 0.5, area.y_mm + st.gap_mm * 0.5};
    // Rows a box and a gap apart: clear of the neighbours' clearance of 0.3 gap each.
    const double pitch = text_box(k, metrics).height_mm + 0.7 * st.gap_mm;
    // Right of the line, or left where the right would leave the plot; `flip` takes the
    // other side.
    const auto placed = [&](int row, bool flip) {
      Text at = k;
      at.anchor.y_mm += row * pitch;
      if ((text_box(at, metrics).right_mm() > area.right_mm()) != flip) {
        at.anchor.x_mm = x - st.gap_mm * 0.5;
        at.align = Anchor::TopRight;
      }
      return at;
    };
    const auto fits = [&](const Text& at) {
      const RectMm box = text_box(at, metrics);
      return box.x_mm >= area.x_mm && box.right_mm() <= area.right_mm() &&
             box.bottom_mm() <= area.bottom_mm() &&
             std::none_of(taken.begin(), taken.end(),
                          [&](const RectMm& r) { return r.intersects(box); });
    };
    // Down the rows on the preferred side first, then on the other.
    Text chosen = placed(0, false);
    const int rows = std::max(1, static_cast<int>(area.height_mm / pitch));
    bool found = false;
    for (const bool flip : {false, true}) {
      for (int row = 0; row < rows && !found; ++row) {
        if (const Text at = placed(row, flip); fits(at)) {
          chosen = at;
          found = true;
        }
      }
    }
    taken.push_back(text_box(chosen, metrics).inflated(0.3 * st.gap_mm));
    out.add(Layer::Text, std::string("plot:keyframe-label:") + label, chosen);
  }
  for (Item& item : levels.items) out.items.push_back(std::move(item));
  // Series, clipped to the plot area and thinned to the output resolution.
  double legend_x = width_mm - pad;
  for (auto it = spec.series.rbegin(); it != spec.series.rend(); ++it) {
    const PlotSeries& s = *it;
    std::vector<double> dash = s.dash_mm;
    for (double& d : dash) d *= st.text_mm / ChartStyle{}.text_mm;
    const StrokeStyle line_style = stroke(s.token, st.medium_mm, dash);
    std::vector<PointMm> run;
    auto flush = [&] {
      for (auto& piece : detail::clip_polyline(detail::thin_polyline(run, st.track_tolerance_mm),
                                               area.inflated(0.01))) {
        out.add(Layer::Tracks, "plot:series:" + s.label,
                Path{std::move(piece), false, line_style, std::nullopt});
      }
      run.clear();
    };
    for (std::size_t k = 0; k < s.t_s.size(); ++k) {
      if (!std::isfinite(s.value[k])) {
        flush();
        continue;
      }
      run.push_back({px(s.t_s[k]), py(std::clamp(s.value[k], y0 - (y1 - y0), y1 + (y1 - y0)))});
    }
    flush();
    // Legend entry on the top row, right to left.
    const double text_w = metrics.width_mm(s.label, st.text_mm, false);
    const double sample_w = 2.2 * st.text_mm;
    const double y = pad + 0.5 * kCapHeightEm * st.text_mm;
    out.add(Layer::Text, "plot:legend:" + s.label,
            token_text(st, s.label, {legend_x, y}, Anchor::Right, st.text));
    legend_x -= text_w + st.gap_mm;
    out.add(Layer::FurnitureContent, "plot:legend-sample:" + s.label,
            Path{{{legend_x - sample_w, y}, {legend_x, y}}, false, line_style, std::nullopt});
    legend_x -= sample_w + 3 * st.gap_mm;
  }
  // Marker labels last, placed clear of the markers and every label already in the plot area.
  detail::LabelPlacer placer(area, metrics);
  for (const Item& item : out.items) {
    if (const auto* t = std::get_if<Text>(&item.shape); t && area.intersects(text_box(*t, metrics)))
      placer.fixed(*t);
  }
  const double marker_mm = st.past_dot_mm * 2.2;
  for (const PlotMarker& m : spec.markers) {
    const PointMm at{px(m.t_s), py(m.value)};
    if (!area.contains(at)) continue;
    const Symbol dot{SymbolKind::PastPosition,    at,           0.0, marker_mm,
                     stroke(m.token, st.thin_mm), fill(m.token)};
    out.add(Layer::Targets, "plot:marker", dot);
    placer.block(shape_bounds(dot, metrics));
  }
  for (const PlotMarker& m : spec.markers) {
    const PointMm at{px(m.t_s), py(m.value)};
    if (!area.contains(at)) continue;
    Text t = token_text(st, m.label, at, Anchor::TopLeft, m.token);
    t.backing = FillStyle{st.paper, 0.8};
    out.add(Layer::Text, "plot:marker-label", placer.place(t, at, marker_mm / 2 + st.gap_mm));
  }
  out.sort_by_layer();
  return out;
}

}  // namespace vochart::chart
