#pragma once
// Draws display-list shapes on a Cairo context whose user unit is the millimetre.

#include <cairo.h>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/palette.hpp"

namespace vochart::render::detail {

inline constexpr const char* kFontFamily = "DejaVu Sans";

/// Unhinted metrics and outlines: layout is linear in size and the same at every resolution.
void set_text_options(cairo_t* cr);
void select_font(cairo_t* cr, bool bold, double size_mm);
/// Paints the page background and every item, in order.
void paint_display_list(cairo_t* cr, const chart::DisplayList& list, const chart::Palette& palette);

}  // namespace vochart::render::detail
