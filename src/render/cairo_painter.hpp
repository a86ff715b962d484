#pragma once
// Draws display-list shapes on a Cairo context whose user unit is the millimetre.

#include <cairo.h>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/palette.hpp"

namespace vochart::render::detail {

/// Paints the page background and every item, in order, at `units_per_mm` user units per
/// millimetre: 1 on a context scaled to millimetres (rasters, whose two axes may differ by a
/// rounded pixel), points on an unscaled vector surface (an SVG then needs no transform on
/// every stroked path).
void paint_display_list(cairo_t* cr, const chart::DisplayList& list, const chart::Palette& palette,
                        double units_per_mm = 1.0);

}  // namespace vochart::render::detail
