#pragma once
// A small stroke font (ISO 3098-like technical lettering) so labels need no font library and
// draw the same on any GL. Glyphs are polylines on a grid with cap height 10, x-height 7,
// baseline 0 and descenders to −3.

#include <Eigen/Core>
#include <string_view>
#include <vector>

namespace vochart::render3d {

using Stroke = std::vector<Eigen::Vector2f>;

/// Polylines of `text` in pixels: origin at the left end of the baseline, x right, y down.
std::vector<Stroke> layout_text(std::string_view text, float cap_height_px);

/// Advance width of `text` in pixels.
float text_width(std::string_view text, float cap_height_px);

/// Pen width that suits the cap height.
float stroke_width_px(float cap_height_px);

}  // namespace vochart::render3d
