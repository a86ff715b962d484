#include "vochart/render/cairo_text.hpp"

#include <cairo-ft.h>
#include <cairo.h>
#include <fontconfig/fontconfig.h>

#include <new>

namespace vochart::render {

namespace {

// What cairo_toy_font_face_create(kFontFamily, normal slant, weight) asks fontconfig for; the
// toy call itself returns one shared face per family and weight, whichever thread asks.
cairo_font_face_t* face_for(int weight) {
  FcPattern* pattern = FcPatternCreate();
  if (pattern == nullptr) throw std::bad_alloc();
  FcPatternAddString(pattern, FC_FAMILY, reinterpret_cast<const FcChar8*>(kFontFamily));
  FcPatternAddInteger(pattern, FC_SLANT, FC_SLANT_ROMAN);
  FcPatternAddInteger(pattern, FC_WEIGHT, weight);
  cairo_font_face_t* face = cairo_ft_font_face_create_for_pattern(pattern);
  FcPatternDestroy(pattern);
  return face;
}

// Destroyed with the thread: a scaled font that Cairo keeps longer holds a face of its own.
struct ThreadFaces {
  cairo_font_face_t* regular = face_for(FC_WEIGHT_MEDIUM);
  cairo_font_face_t* heavy = face_for(FC_WEIGHT_BOLD);
  ThreadFaces() = default;
  ThreadFaces(const ThreadFaces&) = delete;
  ThreadFaces& operator=(const ThreadFaces&) = delete;
  ~ThreadFaces() {
    cairo_font_face_destroy(regular);
    cairo_font_face_destroy(heavy);
  }
};

}  // namespace

void set_text_options(cairo_t* cr) {
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

void select_font(cairo_t* cr, bool bold, double size) {
  thread_local const ThreadFaces faces;
  cairo_set_font_face(cr, bold ? faces.heavy : faces.regular);
  cairo_set_font_size(cr, size);
}

}  // namespace vochart::render
