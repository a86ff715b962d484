// The study report's figures: ECDF, violation rates with intervals, heat map. Laid out in page
// millimetres from the preset's style, like the time-series plots.
#include "vochart/chart/study_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/chart/text_metrics.hpp"

namespace vochart::chart {

namespace {

using detail::fill;
using detail::stroke;
using detail::token_text;

constexpr int kMaxTicks = 12;
constexpr std::size_t kMaxRateRows = 200;  // a taller figure would not be read; the table has all

struct Look {
  const char* token;
  std::vector<double> dash_mm;
};
// Six hues, then the same hues dashed: twelve curves told apart in colour and in greyscale.
Look look(std::size_t i) {
  static const std::array<const char*, 6> tokens{"RESBL", "DNGHL", "ARPAT",
                                                 "UINFM", "CHBRN", "SHIPS"};
  return {tokens[i % tokens.size()],
          i / tokens.size() % 2 == 0 ? std::vector<double>{} : std::vector<double>{2.4, 1.2}};
}

// The step of about `ticks` ticks over `span`: 1, 2 or 5 times a power of ten.
double tick_step(double span, int ticks) {
  const double raw = span / ticks;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  const double mantissa = raw / decade;
  return decade * (mantissa <= 1.0 ? 1.0 : mantissa <= 2.0 ? 2.0 : mantissa <= 5.0 ? 5.0 : 10.0);
}

std::string tick_label(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", std::abs(v) < step * 1e-6 ? 0.0 : v, decimals);
}

// Labels longer than `max_mm` are cut with an ellipsis.
std::string fitted(const std::string& s, double size_mm, double max_mm) {
  return fitted_text(default_text_metrics(), s, size_mm, false, max_mm);
}

// Axes box with a horizontal value axis (ticks, grid, label under it).
struct XAxis {
  double lo = 0.0, hi = 1.0, step = 0.1;
  double px(const RectMm& area, double v) const {
    return area.x_mm + (v - lo) / (hi - lo) * area.width_mm;
  }
};

void draw_x_axis(DisplayList& out, const ChartStyle& st, const RectMm& area, const XAxis& x,
                 const std::string& label) {
  const StrokeStyle grid = stroke(st.neutral, st.thin_mm * 0.6, {}, 0.6);
  const StrokeStyle axis = stroke(st.text, st.thin_mm);
  for (double v : detail::multiples_within(x.lo, x.hi + x.step * 1e-6, x.step, kMaxTicks * 2)) {
    const double px = x.px(area, v);
    out.add(Layer::Graticule, "plot:grid",
            Path{{{px, area.y_mm}, {px, area.bottom_mm()}}, false, grid, std::nullopt});
    out.add(Layer::Text, "plot:x-tick",
            token_text(st, tick_label(v, x.step), {px, area.bottom_mm() + st.gap_mm * 1.2},
                       Anchor::Top, st.text));
  }
  detail::add_plot_axes(out, area, axis);
  out.add(Layer::Text, "plot:x-label",
          token_text(st, label, {area.right_mm(), area.bottom_mm() + 2.8 * st.text_mm},
                     Anchor::BottomRight, st.text));
}

}  // namespace

DisplayList build_ecdf_plot(const std::vector<EcdfCurve>& curves, const std::string& x_label,
                            const FigurePreset& preset) {
  const ChartStyle st = ChartStyle{}.scaled(preset.scale);
  const double line = 1.4 * st.text_mm, pad = 2 * st.gap_mm;
  const double legend_h = static_cast<double>(curves.size()) * line;
  DisplayList out;
  out.width_mm = preset.plot_width_mm;
  out.png_dpi = preset.png_dpi;
  out.background_token = st.paper;
  out.height_mm = preset.plot_height_mm * 1.4 + legend_h;
  const double tick_w = default_text_metrics().width_mm("0.00", st.text_mm, false);
  const RectMm area{pad + tick_w + st.gap_mm * 2, pad + line * 1.5,
                    out.width_mm - 2 * pad - tick_w - st.gap_mm * 3,
                    preset.plot_height_mm * 1.4 - 2 * pad - line * 4};
  XAxis x{1.0, 1.0, 0.1};
  for (const EcdfCurve& c : curves) {
    if (c.sorted_values.empty()) continue;
    x.lo = std::min(x.lo, c.sorted_values.front());
    x.hi = std::max(x.hi, c.sorted_values.back());
  }
  x.step = tick_step(std::max(x.hi - x.lo, 0.1), 8);
  x.lo = std::floor(x.lo / x.step) * x.step;
  x.hi = std::max(std::ceil(x.hi / x.step) * x.step, x.lo + x.step);
  draw_x_axis(out, st, area, x, x_label);
  auto py = [&](double f) { return area.bottom_mm() - f * area.height_mm; };
  const StrokeStyle grid = stroke(st.neutral, st.thin_mm * 0.6, {}, 0.6);
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    out.add(Layer::Graticule, "plot:grid",
            Path{{{area.x_mm, py(f)}, {area.right_mm(), py(f)}}, false, grid, std::nullopt});
    out.add(Layer::Text, "plot:y-tick",
            token_text(st, fmt::format("{:.2f}", f), {area.x_mm - st.gap_mm, py(f)}, Anchor::Right,
                       st.text));
  }
  out.add(Layer::Text, "plot:y-label",
          token_text(st, "share of runs ≤ x", {pad, pad}, Anchor::TopLeft, st.text));
  const double r_x = x.px(area, 1.0);
  out.add(Layer::Hazards, "plot:radius",
          Path{{{r_x, area.y_mm}, {r_x, area.bottom_mm()}},
               false,
               stroke(st.danger, st.medium_mm, st.dash_mm),
               std::nullopt});
  out.add(
      Layer::Text, "plot:radius-label",
      token_text(st, "R", {r_x + st.gap_mm, area.y_mm + st.gap_mm}, Anchor::TopLeft, st.danger));

  for (std::size_t i = 0; i < curves.size(); ++i) {
    const EcdfCurve& c = curves[i];
    const Look l = look(i);
    std::vector<double> dash = l.dash_mm;
    for (double& d : dash) d *= preset.scale;
    const StrokeStyle style = stroke(l.token, st.medium_mm, dash);
    const double n = static_cast<double>(c.sorted_values.size());
    std::vector<PointMm> steps;
    for (std::size_t k = 0; k < c.sorted_values.size(); ++k) {
      const double px = x.px(area, c.sorted_values[k]);
      steps.push_back({px, py(static_cast<double>(k) / n)});
      steps.push_back({px, py(static_cast<double>(k + 1) / n)});
    }
    if (!steps.empty()) steps.push_back({area.right_mm(), py(1.0)});
    const std::string role = "plot:series:" + c.label;
    if (steps.size() > 1)
      out.add(
          Layer::Tracks, role,
          Path{detail::thin_polyline(steps, st.track_tolerance_mm), false, style, std::nullopt});
    const double y = area.bottom_mm() + 3.6 * st.text_mm + static_cast<double>(i) * line;
    out.add(Layer::FurnitureContent, "plot:legend-sample:" + c.label,
            Path{{{area.x_mm, y}, {area.x_mm + 2.2 * st.text_mm, y}}, false, style, std::nullopt});
    out.add(Layer::Text, "plot:legend:" + c.label,
            token_text(st,
                       fitted(fmt::format("{} ({} runs)", c.label, c.sorted_values.size()),
                              st.text_mm, area.width_mm - 3 * st.text_mm),
                       {area.x_mm + 2.6 * st.text_mm, y}, Anchor::Left, st.text));
  }
  out.sort_by_layer();
  return out;
}

DisplayList build_rate_plot(const std::vector<RateBar>& all_bars, std::optional<double> threshold,
                            const FigurePreset& preset) {
  const ChartStyle st = ChartStyle{}.scaled(preset.scale);
  const std::vector<RateBar> bars(
      all_bars.begin(),
      all_bars.begin() + static_cast<std::ptrdiff_t>(std::min(all_bars.size(), kMaxRateRows)));
  const double line = 1.5 * st.text_mm, pad = 2 * st.gap_mm;
  DisplayList out;
  out.width_mm = preset.plot_width_mm;
  out.png_dpi = preset.png_dpi;
  out.background_token = st.paper;
  const double label_w = out.width_mm * 0.42;
  const double count_w = default_text_metrics().width_mm("100000 runs", st.text_mm, false);
  const RectMm area{pad + label_w + st.gap_mm * 2, pad + line * 1.2,
                    out.width_mm - 2 * pad - label_w - count_w - st.gap_mm * 4,
                    std::max<double>(1.0, static_cast<double>(bars.size())) * line};
  out.height_mm = area.bottom_mm() + 3.2 * st.text_mm + pad;
  double top = threshold.value_or(0.0);
  for (const RateBar& b : bars) top = std::max(top, b.high);
  XAxis x{0.0, 1.0, 0.1};
  for (double limit : {0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
    if (top <= limit) {
      x.hi = limit;
      break;
    }
  }
  x.step = tick_step(x.hi, 5);
  draw_x_axis(out, st, area, x, "violation rate (share of runs inside R)");
  out.add(Layer::Text, "plot:y-label",
          token_text(st, "cell", {pad, pad}, Anchor::TopLeft, st.text));
  if (threshold) {
    const double tx = x.px(area, *threshold);
    out.add(Layer::Hazards, "plot:threshold",
            Path{{{tx, area.y_mm}, {tx, area.bottom_mm()}},
                 false,
                 stroke(st.danger, st.medium_mm, st.dash_mm),
                 std::nullopt});
    out.add(Layer::Text, "plot:threshold-label",
            token_text(st, fmt::format("check {:g}", *threshold), {tx, area.y_mm - st.gap_mm * 0.5},
                       Anchor::Bottom, st.danger));
  }
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const RateBar& b = bars[i];
    const double y = area.y_mm + (static_cast<double>(i) + 0.5) * line;
    const bool over = threshold && b.rate > *threshold;
    const std::string token = over ? st.danger : st.text;
    out.add(Layer::Text, "plot:row-label:" + b.label,
            token_text(st, fitted(b.label, st.text_mm, label_w), {area.x_mm - st.gap_mm * 2, y},
                       Anchor::Right, st.text));
    out.add(Layer::Tracks, "plot:interval:" + b.label,
            Path{{{x.px(area, b.low), y}, {x.px(area, b.high), y}},
                 false,
                 stroke(token, st.medium_mm),
                 std::nullopt});
    for (double end : {b.low, b.high}) {
      out.add(Layer::Tracks, "plot:interval-end:" + b.label,
              Path{{{x.px(area, end), y - line * 0.25}, {x.px(area, end), y + line * 0.25}},
                   false,
                   stroke(token, st.thin_mm),
                   std::nullopt});
    }
    out.add(Layer::Targets, "plot:rate:" + b.label,
            Symbol{SymbolKind::PastPosition,
                   {x.px(area, b.rate), y},
                   0.0,
                   st.past_dot_mm * 2.4,
                   stroke(token, st.thin_mm),
                   fill(token)});
    out.add(Layer::Text, "plot:count:" + b.label,
            token_text(st, fmt::format("{} runs", b.runs), {area.right_mm() + st.gap_mm * 2, y},
                       Anchor::Left, st.text_secondary));
  }
  out.sort_by_layer();
  return out;
}

DisplayList build_heat_map(const HeatMap& map, const FigurePreset& preset) {
  const ChartStyle st = ChartStyle{}.scaled(preset.scale);
  const TextMetrics& metrics = default_text_metrics();
  const double line = 1.4 * st.text_mm, pad = 2 * st.gap_mm;
  double row_w = metrics.width_mm(map.row_label, st.text_mm, false);
  for (const std::string& r : map.rows)
    row_w = std::max(row_w, metrics.width_mm(r, st.text_mm, false));
  DisplayList out;
  out.width_mm = preset.plot_width_mm;
  out.png_dpi = preset.png_dpi;
  out.background_token = st.paper;
  const std::size_t nr = std::max<std::size_t>(1, map.rows.size());
  const std::size_t nc = std::max<std::size_t>(1, map.columns.size());
  const double cell_h = 3.2 * line;
  const RectMm grid{pad + row_w + st.gap_mm * 2, pad + 2.4 * line,
                    out.width_mm - 2 * pad - row_w - st.gap_mm * 2,
                    cell_h * static_cast<double>(nr)};
  out.height_mm = grid.bottom_mm() + pad;
  const double cell_w = grid.width_mm / static_cast<double>(nc);
  out.add(Layer::Text, "heatmap:title",
          token_text(st, map.title, {pad, pad}, Anchor::TopLeft, st.text));
  out.add(Layer::Text, "heatmap:row-label",
          token_text(st, map.row_label, {pad, grid.y_mm - st.gap_mm}, Anchor::BottomLeft,
                     st.text_secondary));
  out.add(Layer::Text, "heatmap:column-label",
          token_text(st, map.column_label, {grid.right_mm(), pad}, Anchor::TopRight,
                     st.text_secondary));
  double top = 0.0;
  for (double v : map.values) top = std::isfinite(v) ? std::max(top, v) : top;
  for (std::size_t c = 0; c < map.columns.size(); ++c) {
    out.add(Layer::Text, "heatmap:column:" + map.columns[c],
            token_text(st, map.columns[c],
                       {grid.x_mm + (static_cast<double>(c) + 0.5) * cell_w, grid.y_mm - st.gap_mm},
                       Anchor::Bottom, st.text));
  }
  for (std::size_t r = 0; r < map.rows.size(); ++r) {
    const double y0 = grid.y_mm + static_cast<double>(r) * cell_h;
    out.add(Layer::Text, "heatmap:row:" + map.rows[r],
            token_text(st, map.rows[r], {grid.x_mm - st.gap_mm * 2, y0 + cell_h / 2}, Anchor::Right,
                       st.text));
    for (std::size_t c = 0; c < map.columns.size(); ++c) {
      const std::size_t k = r * map.columns.size() + c;
      const double v = k < map.values.size() ? map.values[k] : std::nan("");
      const double x0 = grid.x_mm + static_cast<double>(c) * cell_w;
      const std::vector<PointMm> box{
          {x0, y0}, {x0 + cell_w, y0}, {x0 + cell_w, y0 + cell_h}, {x0, y0 + cell_h}};
      // Shade by the share of the largest rate, so the map reads even when every rate is small.
      const double share = std::isfinite(v) && top > 0.0 ? v / top : 0.0;
      std::optional<FillStyle> shade;
      if (share > 0.0) shade = FillStyle{st.danger, 0.15 + 0.75 * share};
      out.add(Layer::Background, "heatmap:cell",
              Path{box, true, stroke(st.border, st.thin_mm), shade});
      const std::string token = share > 0.6 ? st.paper : st.text;
      out.add(Layer::Text, "heatmap:value",
              token_text(st, std::isfinite(v) ? fmt::format("{:.4f}", v) : "no runs",
                         {x0 + cell_w / 2, y0 + cell_h * 0.42}, Anchor::Centre, token));
      if (k < map.notes.size() && !map.notes[k].empty()) {
        out.add(Layer::Text, "heatmap:note",
                token_text(st, map.notes[k], {x0 + cell_w / 2, y0 + cell_h * 0.75}, Anchor::Centre,
                           token));
      }
    }
  }
  out.sort_by_layer();
  return out;
}

}  // namespace vochart::chart
