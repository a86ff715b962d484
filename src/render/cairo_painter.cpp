#include "cairo_painter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "vochart/chart/text_metrics.hpp"
#include "vochart/core/angles.hpp"
#include "vochart/render/cairo_text.hpp"

namespace vochart::render::detail {

namespace {

// The context and what every shape needs to draw on it: the palette, and the device units per
// millimetre (1 when the caller has scaled the context to millimetres).
struct Canvas {
  cairo_t* cr;
  const chart::Palette& palette;
  double k;

  void move_to(chart::PointMm p) const { cairo_move_to(cr, k * p.x_mm, k * p.y_mm); }
  void line_to(chart::PointMm p) const { cairo_line_to(cr, k * p.x_mm, k * p.y_mm); }
  void colour(const std::string& token, double opacity) const {
    const chart::Rgb c = palette.colour(token);
    cairo_set_source_rgba(cr, c.r / 255.0, c.g / 255.0, c.b / 255.0, opacity);
  }
};

void fill_and_stroke(const Canvas& c, const std::optional<chart::FillStyle>& fill,
                     const std::optional<chart::StrokeStyle>& stroke) {
  if (fill) {
    c.colour(fill->token, c.palette.fill_opacity(fill->token, fill->opacity));
    if (stroke)
      cairo_fill_preserve(c.cr);
    else
      cairo_fill(c.cr);
  }
  if (stroke) {
    c.colour(stroke->token, stroke->opacity);
    cairo_set_line_width(c.cr, c.k * stroke->width_mm);
    std::vector<double> dash = stroke->dash_mm;
    for (double& d : dash) d *= c.k;
    cairo_set_dash(c.cr, dash.empty() ? nullptr : dash.data(), static_cast<int>(dash.size()), 0.0);
    cairo_stroke(c.cr);
  }
  cairo_new_path(c.cr);
}

// Compass degrees (clockwise from page-up) to Cairo's angle (clockwise from +x on a y-down page).
double cairo_angle(double compass_deg) { return deg_to_rad(compass_deg - 90.0); }

void paint_shape(const Canvas& c, const chart::Shape& shape);

void paint_path(const Canvas& c, const chart::Path& p) {
  if (p.points.empty()) return;
  c.move_to(p.points.front());
  for (std::size_t k = 1; k < p.points.size(); ++k) c.line_to(p.points[k]);
  if (p.closed) cairo_close_path(c.cr);
  fill_and_stroke(c, p.fill, p.stroke);
}

void paint_arc(const Canvas& c, const chart::Arc& a) {
  const bool full = a.sweep_deg >= 360.0;
  if (a.sector && !full)
    c.move_to(a.centre);
  else
    cairo_new_sub_path(c.cr);
  cairo_arc(c.cr, c.k * a.centre.x_mm, c.k * a.centre.y_mm, c.k * a.radius_mm,
            cairo_angle(a.from_deg), cairo_angle(a.from_deg + (full ? 360.0 : a.sweep_deg)));
  if (a.sector || full) cairo_close_path(c.cr);
  fill_and_stroke(c, a.fill, a.stroke);
}

void paint_text(const Canvas& c, const chart::Text& t) {
  select_font(c.cr, t.bold, c.k * t.size_mm);
  cairo_text_extents_t ext;
  cairo_text_extents(c.cr, t.text.c_str(), &ext);
  const double width_mm = ext.x_advance / c.k;
  const chart::PointMm o = chart::text_origin(t, width_mm);
  if (t.backing) {
    const double pad = 0.15 * t.size_mm;
    cairo_rectangle(c.cr, c.k * (o.x_mm - pad), c.k * (o.y_mm - chart::kAscentEm * t.size_mm - pad),
                    c.k * (width_mm + 2 * pad),
                    c.k * ((chart::kAscentEm + chart::kDescentEm) * t.size_mm + 2 * pad));
    c.colour(t.backing->token, t.backing->opacity);
    cairo_fill(c.cr);
  }
  c.colour(t.token, 1.0);
  c.move_to(o);
  cairo_show_text(c.cr, t.text.c_str());
  cairo_new_path(c.cr);
}

void paint_shape(const Canvas& c, const chart::Shape& shape) {
  if (const auto* p = std::get_if<chart::Path>(&shape)) return paint_path(c, *p);
  if (const auto* a = std::get_if<chart::Arc>(&shape)) return paint_arc(c, *a);
  if (const auto* t = std::get_if<chart::Text>(&shape)) return paint_text(c, *t);
  for (const chart::Shape& part : chart::expand_symbol(std::get<chart::Symbol>(shape)))
    paint_shape(c, part);
}

// Runs of open, solid polylines in one stroke style (border ticks, plot grids) are stroked as
// one Cairo path: a vector document then writes the style once for the run, not per segment.
// A translucent run takes a polyline only while its box meets none already in the run, so no
// overlap that separate strokes would darken is drawn once; dashes restart per stroke, so
// dashed lines are stroked one by one.
class StrokeRun {
 public:
  explicit StrokeRun(const Canvas& canvas) : canvas_(canvas) {}

  static bool takes(const chart::Path& p) {
    return !p.closed && !p.fill && p.stroke && p.stroke->dash_mm.empty() && p.points.size() >= 2;
  }

  void add(const chart::Path& p) {
    const chart::StrokeStyle& style = *p.stroke;
    const chart::RectMm box = box_of(p);
    const bool translucent = style.opacity < 1.0;
    if (style_ && (!same(*style_, style) || (translucent && meets_run(box)))) flush();
    canvas_.move_to(p.points.front());
    for (std::size_t k = 1; k < p.points.size(); ++k) canvas_.line_to(p.points[k]);
    style_ = &style;
    if (translucent) boxes_.push_back(box);
  }

  void flush() {
    if (!style_) return;
    fill_and_stroke(canvas_, std::nullopt, *style_);
    style_ = nullptr;
    boxes_.clear();
  }

 private:
  static bool same(const chart::StrokeStyle& a, const chart::StrokeStyle& b) {
    return a.token == b.token && a.width_mm == b.width_mm && a.opacity == b.opacity;
  }
  static chart::RectMm box_of(const chart::Path& p) {
    // Half the line and a pixel of antialiasing at 100 DPI on either side.
    return chart::points_bounds(p.points, p.stroke->width_mm / 2 + 0.25);
  }
  bool meets_run(const chart::RectMm& box) const {
    return std::any_of(boxes_.begin(), boxes_.end(),
                       [&](const chart::RectMm& b) { return b.intersects(box); });
  }

  const Canvas& canvas_;
  const chart::StrokeStyle* style_ = nullptr;
  std::vector<chart::RectMm> boxes_;
};

}  // namespace

void paint_display_list(cairo_t* cr, const chart::DisplayList& list, const chart::Palette& palette,
                        double units_per_mm) {
  const Canvas canvas{cr, palette, units_per_mm};
  set_text_options(cr);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  canvas.colour(list.background_token, 1.0);
  cairo_rectangle(cr, 0, 0, units_per_mm * list.width_mm, units_per_mm * list.height_mm);
  cairo_fill(cr);
  StrokeRun run(canvas);
  for (const chart::Item& item : list.items) {
    const auto* path = std::get_if<chart::Path>(&item.shape);
    if (path && StrokeRun::takes(*path)) {
      run.add(*path);
      continue;
    }
    run.flush();
    paint_shape(canvas, item.shape);
  }
  run.flush();
}

}  // namespace vochart::render::detail
