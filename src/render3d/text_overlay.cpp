#include "vochart/render3d/text_overlay.hpp"

#include <cairo.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>

#include "vochart/chart/text_metrics.hpp"
#include "vochart/core/check.hpp"
#include "vochart/render/cairo_text.hpp"
#include "vochart/scene3d/camera.hpp"
#include "vochart/scene3d/palette.hpp"

namespace vochart::render3d {
namespace {

using scene3d::Rgba;

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Context = std::unique_ptr<cairo_t, CairoDeleter>;
using Surface = std::unique_ptr<cairo_surface_t, CairoDeleter>;

float font_size_px(float cap_height_px) {
  return cap_height_px / static_cast<float>(chart::kCapHeightEm);
}

void select_font(cairo_t* cr, float cap_height_px, bool bold) {
  render::select_font(cr, bold, font_size_px(cap_height_px));
}

float advance_px(cairo_t* cr, const std::string& text) {
  cairo_text_extents_t extents;
  cairo_text_extents(cr, text.c_str(), &extents);
  return static_cast<float>(extents.x_advance);
}

void set_colour(cairo_t* cr, const Rgba& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// A text to draw: baseline start, size, colours.
struct Run {
  std::string text;
  double x_px;
  double y_px;
  float cap_height_px;
  bool bold;
  Rgba colour;
};

constexpr int kHaloStamps = 12;

// Halos of every text go down before any text, so no halo hides a neighbour's letters.
class TextLayers {
 public:
  void add(Run run) { runs_.push_back(std::move(run)); }

  void draw(cairo_t* cr, const Rgba& halo) const {
    // The halo is the text itself stamped around a ring: glyphs come from Cairo's cache, where
    // stroking their outlines (the obvious halo) cost ten times more.
    set_colour(cr, halo);
    for (const Run& run : runs_) {
      select_font(cr, run.cap_height_px, run.bold);
      const double radius = 0.175 * run.cap_height_px;
      for (int k = 0; k < kHaloStamps; ++k) {
        const double a = 2.0 * std::numbers::pi * k / kHaloStamps;
        cairo_move_to(cr, run.x_px + radius * std::cos(a), run.y_px + radius * std::sin(a));
        cairo_show_text(cr, run.text.c_str());
      }
    }
    for (const Run& run : runs_) {
      select_font(cr, run.cap_height_px, run.bold);
      set_colour(cr, run.colour);
      cairo_move_to(cr, run.x_px, run.y_px);
      cairo_show_text(cr, run.text.c_str());
      cairo_new_path(cr);
    }
  }

 private:
  std::vector<Run> runs_;
};

// A scratch context for measuring text outside drawing.
cairo_t* measuring_context() {
  static cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  thread_local Context cr = [] {
    Context made(cairo_create(surface));
    render::set_text_options(made.get());
    return made;
  }();
  return cr.get();
}

// Title and legend, top left, at the sizes the GL overlay used (1 at 1600 × 1200).
void add_legend(cairo_t* cr, const scene3d::Scene& scene, TextLayers& layers) {
  const float ui = scene.ui_scale;
  const double x = 24.0 * ui;
  double y = 42.0 * ui;
  if (!scene.title.empty()) layers.add({scene.title, x, y, 18.0f * ui, true, scene.overlay_text});
  y += 12.0 * ui;
  const float cap = 13.0f * ui;
  const double half = 7.0 * ui;
  const double swatch = 30.0 * ui;
  for (const auto& entry : scene.legend) {
    y += 24.0 * ui;
    const double mid = y - 0.5 * cap;
    if (entry.filled) {
      cairo_rectangle(cr, x, mid - half, swatch, 2.0 * half);
      set_colour(cr, entry.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, scene3d::with_alpha(entry.colour, 1.0f));
      cairo_set_line_width(cr, 1.2 * ui);
      cairo_stroke(cr);
    } else {
      cairo_move_to(cr, x, mid);
      cairo_line_to(cr, x + swatch, mid);
      set_colour(cr, entry.colour);
      cairo_set_line_width(cr, 5.0 * ui);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      cairo_stroke(cr);
    }
    layers.add({entry.text, x + swatch + 12.0 * ui, y, cap, false, scene.overlay_text});
  }
}

}  // namespace

float OverlayRaster::alpha_at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_px || y >= height_px)
    throw PreconditionError("overlay: pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                            ") is outside the raster");
  const std::uint32_t word = argb[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) +
                                  static_cast<std::size_t>(x)];
  return static_cast<float>(word >> 24) / 255.0f;
}

float text_width_px(std::string_view text, float cap_height_px) {
  cairo_t* cr = measuring_context();
  select_font(cr, cap_height_px, false);
  return advance_px(cr, std::string(text));
}

LabelBox label_box(const scene3d::Scene& scene, const scene3d::Label& label) {
  const auto at = scene3d::project(scene.camera, scene.width_px, scene.height_px, label.anchor);
  LabelBox box;
  box.visible = at.in_front;
  const float width = text_width_px(label.text, label.cap_height_px);
  const Eigen::Vector2f p = at.px + label.offset_px;
  float x = p.x();
  if (label.h_align == scene3d::HAlign::Centre) x -= 0.5f * width;
  if (label.h_align == scene3d::HAlign::Right) x -= width;
  float baseline = p.y();
  if (label.v_align == scene3d::VAlign::Top) baseline += label.cap_height_px;
  if (label.v_align == scene3d::VAlign::Middle) baseline += 0.5f * label.cap_height_px;
  box.x0_px = x;
  box.x1_px = x + width;
  box.y0_px = baseline - label.cap_height_px;
  box.y1_px = baseline;
  return box;
}

OverlayRaster draw_overlay(const scene3d::Scene& scene) {
  OverlayRaster out;
  out.width_px = scene.width_px;
  out.height_px = scene.height_px;
  out.argb.assign(
      static_cast<std::size_t>(scene.width_px) * static_cast<std::size_t>(scene.height_px), 0u);
  const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, scene.width_px);
  if (stride != scene.width_px * 4)
    throw PreconditionError("overlay: unexpected Cairo stride for " +
                            std::to_string(scene.width_px) + " px");
  const Surface surface(cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(out.argb.data()), CAIRO_FORMAT_ARGB32, scene.width_px,
      scene.height_px, stride));
  const Context cr(cairo_create(surface.get()));
  render::set_text_options(cr.get());
  TextLayers layers;
  for (const auto& label : scene.labels) {
    const LabelBox box = label_box(scene, label);
    if (!box.visible) continue;
    layers.add({label.text, box.x0_px, box.y1_px, label.cap_height_px, false, label.colour});
  }
  add_legend(cr.get(), scene, layers);
  layers.draw(cr.get(), scene.background);
  cairo_surface_flush(surface.get());
  return out;
}

void composite(const OverlayRaster& overlay, image::Raster& frame) {
  if (overlay.width_px != frame.width_px || overlay.height_px != frame.height_px)
    throw PreconditionError("overlay: " + std::to_string(overlay.width_px) + " x " +
                            std::to_string(overlay.height_px) + " px over a frame of " +
                            std::to_string(frame.width_px) + " x " +
                            std::to_string(frame.height_px) + " px");
  const std::size_t count = overlay.argb.size();
  std::uint8_t* rgb = frame.rgb.data();
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t word = overlay.argb[i];
    const std::uint32_t alpha = word >> 24;
    if (alpha == 0) continue;
    const std::uint32_t keep = 255 - alpha;
    // Premultiplied source over an opaque destination: out = src + (1 − α)·dst, rounded.
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t src = (word >> (16 - 8 * c)) & 0xFFu;
      const std::uint32_t dst = rgb[3 * i + static_cast<std::size_t>(c)];
      rgb[3 * i + static_cast<std::size_t>(c)] =
          static_cast<std::uint8_t>(src + (keep * dst + 127) / 255);
    }
  }
}

}  // namespace vochart::render3d
