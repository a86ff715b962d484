#include "cairo_painter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vochart/chart/text_metrics.hpp"
#include "vochart/core/angles.hpp"

namespace vochart::render::detail {

namespace {

void set_colour(cairo_t* cr, const chart::Palette& palette, const std::string& token,
                double opacity) {
  const chart::Rgb c = palette.colour(token);
  cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, opacity);
}

void fill_and_stroke(cairo_t* cr, const chart::Palette& palette,
                     const std::optional<chart::FillStyle>& fill,
                     const std::optional<chart::StrokeStyle>& stroke) {
  if (fill) {
    set_colour(cr, palette, fill->token, palette.fill_opacity(fill->token, fill->opacity));
    if (stroke)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (stroke) {
    set_colour(cr, palette, stroke->token, stroke->opacity);
    cairo_set_line_width(cr, stroke->width_mm);
    cairo_set_dash(cr, stroke->dash_mm.empty() ? nullptr : stroke->dash_mm.data(),
                   static_cast<int>(stroke->dash_mm.size()), 0.0);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

// Compass degrees (clockwise from page-up) to Cairo's angle (clockwise from +x on a y-down page).
double cairo_angle(double compass_deg) { return deg_to_rad(compass_deg - 90.0); }

void paint_shape(cairo_t* cr, const chart::Shape& shape, const chart::Palette& palette);

void paint_path(cairo_t* cr, const chart::Path& p, const chart::Palette& palette) {
  if (p.points.empty()) return;
  cairo_move_to(cr, p.points.front().x_mm, p.points.front().y_mm);
  for (std::size_t k = 1; k < p.points.size(); ++k)
    cairo_line_to(cr, p.points[k].x_mm, p.points[k].y_mm);
  if (p.closed) cairo_close_path(cr);
  fill_and_stroke(cr, palette, p.fill, p.stroke);
}

void paint_arc(cairo_t* cr, const chart::Arc& a, const chart::Palette& palette) {
  const bool full = a.sweep_deg >= 360.0;
  if (a.sector && !full)
    cairo_move_to(cr, a.centre.x_mm, a.centre.y_mm);
  else
    cairo_new_sub_path(cr);
  cairo_arc(cr, a.centre.x_mm, a.centre.y_mm, a.radius_mm, cairo_angle(a.from_deg),
            cairo_angle(a.from_deg + (full ? 360.0 : a.sweep_deg)));
  if (a.sector || full) cairo_close_path(cr);
  fill_and_stroke(cr, palette, a.fill, a.stroke);
}

void paint_text(cairo_t* cr, const chart::Text& t, const chart::Palette& palette) {
  select_font(cr, t.bold, t.size_mm);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, t.text.c_str(), &ext);
  const chart::PointMm o = chart::text_origin(t, ext.x_advance);
  if (t.backing) {
    const double pad = 0.15 * t.size_mm;
    cairo_rectangle(cr, o.x_mm - pad, o.y_mm - chart::kAscentEm * t.size_mm - pad,
                    ext.x_advance + 2 * pad,
                    (chart::kAscentEm + chart::kDescentEm) * t.size_mm + 2 * pad);
    set_colour(cr, palette, t.backing->token, t.backing->opacity);
    cairo_fill(cr);
  }
  set_colour(cr, palette, t.token, 1.0);
  cairo_move_to(cr, o.x_mm, o.y_mm);
  cairo_show_text(cr, t.text.c_str());
  cairo_new_path(cr);
}

void paint_shape(cairo_t* cr, const chart::Shape& shape, const chart::Palette& palette) {
  if (const auto* p = std::get_if<chart::Path>(&shape)) return paint_path(cr, *p, palette);
  if (const auto* a = std::get_if<chart::Arc>(&shape)) return paint_arc(cr, *a, palette);
  if (const auto* t = std::get_if<chart::Text>(&shape)) return paint_text(cr, *t, palette);
  for (const chart::Shape& part : chart::expand_symbol(std::get<chart::Symbol>(shape)))
    paint_shape(cr, part, palette);
}

}  // namespace

void set_text_options(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

void select_font(cairo_t* cr, bool bold, double size_mm) {
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size_mm);
}

namespace {

// Runs of open, solid polylines in one stroke style (border ticks, plot grids) are stroked as
// one Cairo path: a vector document then writes the style once for the run, not per segment.
// A translucent run takes a polyline only while its box meets none already in the run, so no
// overlap that separate strokes would darken is drawn once; dashes restart per stroke, so
// dashed lines are stroked one by one.
class StrokeRun {
 public:
  StrokeRun(cairo_t* cr, const chart::Palette& palette) : cr_(cr), palette_(palette) {}

  static bool takes(const chart::Path& p) {
    return !p.closed && !p.fill && p.stroke && p.stroke->dash_mm.empty() && p.points.size() >= 2;
  }

  void add(const chart::Path& p) {
    const chart::StrokeStyle& style = *p.stroke;
    chart::RectMm box = box_of(p);
    const bool translucent = style.opacity < 1.0;
    if (style_ && (!same(*style_, style) || (translucent && meets_run(box)))) flush();
    cairo_move_to(cr_, p.points.front().x_mm, p.points.front().y_mm);
    for (std::size_t k = 1; k < p.points.size(); ++k)
      cairo_line_to(cr_, p.points[k].x_mm, p.points[k].y_mm);
    style_ = &style;
    if (translucent) boxes_.push_back(box);
  }

  void flush() {
    if (!style_) return;
    fill_and_stroke(cr_, palette_, std::nullopt, *style_);
    style_ = nullptr;
    boxes_.clear();
  }

 private:
  static bool same(const chart::StrokeStyle& a, const chart::StrokeStyle& b) {
    return a.token == b.token && a.width_mm == b.width_mm && a.opacity == b.opacity;
  }
  static chart::RectMm box_of(const chart::Path& p) {
    double x0 = p.points.front().x_mm, x1 = x0, y0 = p.points.front().y_mm, y1 = y0;
    for (const chart::PointMm& q : p.points) {
      x0 = std::min(x0, q.x_mm);
      x1 = std::max(x1, q.x_mm);
      y0 = std::min(y0, q.y_mm);
      y1 = std::max(y1, q.y_mm);
    }
    // Half the line and a pixel of antialiasing at 100 DPI on either side.
    return chart::RectMm{x0, y0, x1 - x0, y1 - y0}.inflated(p.stroke->width_mm / 2 + 0.25);
  }
  bool meets_run(const chart::RectMm& box) const {
    return std::any_of(boxes_.begin(), boxes_.end(),
                       [&](const chart::RectMm& b) { return b.intersects(box); });
  }

  cairo_t* cr_;
  const chart::Palette& palette_;
  const chart::StrokeStyle* style_ = nullptr;
  std::vector<chart::RectMm> boxes_;
};

}  // namespace

void paint_display_list(cairo_t* cr, const chart::DisplayList& list,
                        const chart::Palette& palette) {
  set_text_options(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  set_colour(cr, palette, list.background_token, 1.0);
  cairo_rectangle(cr, 0, 0, list.width_mm, list.height_mm);
  cairo_fill(cr);
  StrokeRun run(cr, palette);
  for (const chart::Item& item : list.items) {
    const auto* path = std::get_if<chart::Path>(&item.shape);
    if (path && StrokeRun::takes(*path)) {
      run.add(*path);
      continue;
    }
    run.flush();
    paint_shape(cr, item.shape, palette);
  }
  run.flush();
}

}  // namespace vochart::render::detail
