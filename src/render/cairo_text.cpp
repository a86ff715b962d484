#include "vochart/render/cairo_text.hpp"

#include <cairo.h>

namespace vochart::render {

void set_text_options(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

void select_font(cairo_t* cr, bool bold, double size) {
  // Never destroyed: a face may still be in use by a context on another thread at exit.
  static cairo_font_face_t* const regular =
      cairo_toy_font_face_create(kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  static cairo_font_face_t* const heavy =
      cairo_toy_font_face_create(kFontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_face(cr, bold ? heavy : regular);
  cairo_set_font_size(cr, size);
}

}  // namespace vochart::render
