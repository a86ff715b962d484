#pragma once
// The one text setup of every Cairo drawing, the charts' and the 3D view's labels alike
// (docs/chart-conventions.md): DejaVu Sans (installed by scripts/setup.sh), unhinted, so that
// layout is linear in size and the same at every resolution and on every machine.

// cairo.h's own declaration: this header leaves the rest of Cairo to the files that draw.
typedef struct _cairo cairo_t;  // NOLINT(modernize-use-using): must match cairo.h's typedef

namespace vochart::render {

inline constexpr const char* kFontFamily = "DejaVu Sans";

/// Unhinted metrics and outlines on `cr`.
void set_text_options(cairo_t* cr);
/// The regular or bold face at `size` em in the context's user units. The two faces are made
/// once per thread (selecting a face by name asks fontconfig every time), and no thread draws
/// with another's: Cairo 1.16 aborts now and then when threads draw with one scaled font (an
/// assertion in cairo_scaled_font_destroy), and Cairo keys scaled fonts by their face.
void select_font(cairo_t* cr, bool bold, double size);

}  // namespace vochart::render
