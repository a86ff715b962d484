// Sea, graticule, north arrow, scale bar and the panel label (docs/chart-conventions.md "Symbols",
// last item).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "frame_parts.hpp"
#include "page_geometry.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/core/units.hpp"

namespace vochart::chart::detail {

void draw_sea(const FrameContext& c) {
  const RectMm& a = c.view.area();
  const std::vector<PointMm> corners{{a.x_mm, a.y_mm},
                                     {a.right_mm(), a.y_mm},
                                     {a.right_mm(), a.bottom_mm()},
                                     {a.x_mm, a.bottom_mm()}};
  c.add(Layer::Background, "sea", Path{corners, true, std::nullopt, fill(c.style.sea)});
  c.add(Layer::Furniture, "chart-border",
        Path{corners, true, stroke(c.style.border, c.style.thin_mm), std::nullopt});
}

namespace {

// Grid spacing: the first of 1, 2, 5 cables, 0.5, 1, 2, 5 NM that puts lines at least this far
// apart.
double grid_spacing_m(double mm_per_m, double min_gap_mm) {
  for (double cables : {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
    if (cables * kMetresPerCable * mm_per_m >= min_gap_mm) return cables * kMetresPerCable;
  }
  return 100.0 * kMetresPerCable;
}

// The first of 1, 2, 5, 10, … cables that divides the grid spacing and puts ticks at least
// min_gap_mm apart.
double tick_spacing_m(double grid_m, double mm_per_m, double min_gap_mm) {
  const long grid_cables = std::lround(grid_m / kMetresPerCable);
  for (long cables : {1L, 2L, 5L, 10L, 20L, 50L, 100L}) {
    if (grid_cables % cables != 0) continue;
    if (static_cast<double>(cables) * kMetresPerCable * mm_per_m >= min_gap_mm)
      return static_cast<double>(cables) * kMetresPerCable;
  }
  return grid_m;
}

std::string nm_label(double m, double spacing_m) {
  const int decimals = spacing_m < kMetresPerNauticalMile - 1e-6 ? 1 : 0;
  const double v = m_to_nm(m);
  const std::string number = fmt::format("{:.{}f}", std::abs(v), decimals);
  return (v < -1e-9 && number.find_first_not_of("0.") != std::string::npos ? "−" : "") + number +
         " NM";
}

std::string geo_label(double deg, bool latitude) {
  const char hemisphere = latitude ? (deg >= 0 ? 'N' : 'S') : (deg >= 0 ? 'E' : 'W');
  // Longitudes east of 180° wrap; the clamp keeps the cast to int defined whatever comes in.
  if (!latitude && std::abs(deg) > 180.0) deg = std::remainder(deg, 360.0);
  const double a = std::isfinite(deg) ? std::min(std::abs(deg), 360.0) : 0.0;
  int whole = static_cast<int>(std::floor(a));
  double minutes = std::round((a - whole) * 600.0) / 10.0;
  if (minutes >= 60.0) {
    ++whole;
    minutes -= 60.0;
  }
  return latitude ? fmt::format("{:02d}°{:04.1f}'{}", whole, minutes, hemisphere)
                  : fmt::format("{:03d}°{:04.1f}'{}", whole, minutes, hemisphere);
}

}  // namespace

void draw_graticule(const FrameContext& c, bool labels) {
  const RectMm& a = c.view.area();
  const WorldBounds vis = c.view.visible();
  const double spacing_m = grid_spacing_m(c.view.mm_per_m(), 4.5 * c.style.text_mm * 2.0);
  const StrokeStyle line = stroke(c.style.grid, c.style.thin_mm * 0.75, {}, 0.45);
  const auto& origin = c.result.scenario.origin;
  // With a geographic origin the lines are whole fractions of a minute (1' of latitude = 1 NM on
  // the local plane; longitude minutes shrink by cos φ).
  const double east_spacing_m =
      origin ? spacing_m * std::cos(deg_to_rad(origin->latitude_deg)) : spacing_m;
  auto label = [&](const std::string& role, std::string s, PointMm at, Anchor align) {
    if (!labels) return;
    Text t = c.text(std::move(s));
    t.anchor = at;
    t.align = align;
    t.token = c.style.text_secondary;
    t.backing = FillStyle{c.style.sea, 0.75};
    const RectMm box = text_box(t, c.metrics);
    for (const RectMm& b : c.labels.boxes()) {
      if (b.intersects(box)) return;  // grid labels yield to everything else
    }
    if (!a.contains(box)) return;
    c.labels.fixed(t);
    c.add(Layer::Text, role, t);
  };
  const double pad = c.style.gap_mm;
  constexpr int kMaxLines = 200, kMaxTicks = 2000;  // per direction; beyond them, a hatch
  for (double n : multiples_within(vis.north_min_m, vis.north_max_m, spacing_m, kMaxLines)) {
    const double y = c.page({n, 0.0}).y_mm;
    c.add(Layer::Graticule, "grid:north",
          Path{{{a.x_mm, y}, {a.right_mm(), y}}, false, line, std::nullopt});
    const std::string s =
        origin ? geo_label(origin->latitude_deg + m_to_nm(n) / 60.0, true) : nm_label(n, spacing_m);
    label("grid-label:north", s, {a.x_mm + pad, y - pad * 0.6}, Anchor::BottomLeft);
  }
  for (double e : multiples_within(vis.east_min_m, vis.east_max_m, east_spacing_m, kMaxLines)) {
    const double x = c.page({0.0, e}).x_mm;
    c.add(Layer::Graticule, "grid:east",
          Path{{{x, a.y_mm}, {x, a.bottom_mm()}}, false, line, std::nullopt});
    const std::string s =
        origin ? geo_label(origin->longitude_deg +
                               m_to_nm(e) / 60.0 / std::cos(deg_to_rad(origin->latitude_deg)),
                           false)
               : nm_label(e, spacing_m);
    label("grid-label:east", s, {x + pad * 0.6, a.y_mm + pad}, Anchor::TopLeft);
  }
  // Ticks along the border: the grid's fine unit without cluttering the sea, never closer than
  // a hatch would be (none when the grid lines are that close already).
  const double tick_m = tick_spacing_m(spacing_m, c.view.mm_per_m(), 2.5 * c.style.time_mark_mm);
  if (tick_m >= spacing_m) return;
  const double tick = c.style.time_mark_mm * 1.2;
  const StrokeStyle tick_line = stroke(c.style.grid, c.style.thin_mm, {}, 0.6);
  for (double n : multiples_within(vis.north_min_m, vis.north_max_m, tick_m, kMaxTicks)) {
    const double y = c.page({n, 0.0}).y_mm;
    c.add(Layer::Graticule, "grid:tick",
          Path{{{a.x_mm, y}, {a.x_mm + tick, y}}, false, tick_line, std::nullopt});
    c.add(Layer::Graticule, "grid:tick",
          Path{{{a.right_mm() - tick, y}, {a.right_mm(), y}}, false, tick_line, std::nullopt});
  }
  for (double e : multiples_within(vis.east_min_m, vis.east_max_m, tick_m, kMaxTicks)) {
    const double x = c.page({0.0, e}).x_mm;
    c.add(Layer::Graticule, "grid:tick",
          Path{{{x, a.y_mm}, {x, a.y_mm + tick}}, false, tick_line, std::nullopt});
    c.add(Layer::Graticule, "grid:tick",
          Path{{{x, a.bottom_mm() - tick}, {x, a.bottom_mm()}}, false, tick_line, std::nullopt});
  }
}

ScaleBar scale_bar_for(double mm_per_m, double size_scale, double max_mm) {
  struct Choice {
    double length_m;
    int segments;
    const char* label;
  };
  // Round lengths: 0.5, 1, 2, 5 NM for every chart of a sea encounter, cables and tens of miles
  // only for charts far smaller or larger than those.
  static const Choice choices[] = {
      {kMetresPerCable, 2, "1 cb"},
      {2 * kMetresPerCable, 2, "2 cb"},
      {kMetresPerNauticalMile / 2, 5, "0.5 NM"},
      {kMetresPerNauticalMile, 5, "1 NM"},
      {2 * kMetresPerNauticalMile, 4, "2 NM"},
      {5 * kMetresPerNauticalMile, 5, "5 NM"},
      {10 * kMetresPerNauticalMile, 5, "10 NM"},
      {20 * kMetresPerNauticalMile, 4, "20 NM"},
      {50 * kMetresPerNauticalMile, 5, "50 NM"},
  };
  const double target_mm = kScaleBarMm * size_scale;
  const Choice* best = &choices[0];
  double best_miss = std::numeric_limits<double>::infinity();
  for (const Choice& ch : choices) {
    const double mm = ch.length_m * mm_per_m;
    if (mm > max_mm && &ch != &choices[0]) continue;
    const double miss = std::abs(std::log(mm / target_mm));
    if (miss < best_miss) {
      best_miss = miss;
      best = &ch;
    }
  }
  return {best->length_m, best->length_m * mm_per_m, best->segments, best->label};
}

void draw_furniture(const FrameContext& c) {
  const RectMm& a = c.view.area();
  // The run's key frames share one choice, so that a composite's panels agree; a frame of its
  // own (a replay's, or one asked for by time) falls back on what is free in it alone.
  std::vector<KeyFrame> frames = c.result.keyframes;
  const bool among = std::any_of(frames.begin(), frames.end(), [&](const KeyFrame& f) {
    return f.instant == c.frame.instant && f.label == c.frame.label;
  });
  if (!among) frames.push_back(c.frame);
  CornerChoice choice = furniture_corners(c.result, frames, c.view, c.style, c.metrics);
  if (choice.symbols_hidden > 0 && frames.size() > 1) {
    const CornerChoice alone =
        furniture_corners(c.result, std::span(&c.frame, 1), c.view, c.style, c.metrics);
    if (alone.symbols_hidden < choice.symbols_hidden) choice = alone;
  }
  const FurnitureCorners& at = choice.corners;
  for (const FurnitureItem& item :
       {north_arrow_at(a, c.style, c.metrics, at.north),
        scale_bar_at(a, c.style, c.view, c.metrics, at.scale),
        panel_label_at(a, c.style, c.metrics, panel_label_text(c.frame, c.now.t_s), at.label)}) {
    for (const FurniturePiece& p : item.pieces) {
      if (const auto* t = std::get_if<Text>(&p.shape))
        c.add(p.layer, p.role, c.labels.fixed(*t));
      else
        c.add(p.layer, p.role, p.shape);
    }
    for (const RectMm& b : item.blocks) c.labels.block(b);
  }
}

}  // namespace vochart::chart::detail
