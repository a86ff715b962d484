#pragma once
// The screen-space layer of the space-time view: labels at their projected anchors, the title
// and the legend, drawn with Cairo in DejaVu Sans (the charts' font) into a transparent raster
// of the image's size and blended over the GL frame. Text never goes through GL, so the view's
// lettering is the charts' lettering and needs no font of its own (docs/architecture.md).
// Compiled with and without OSMesa (it needs no GL).

#include <cstdint>
#include <string_view>
#include <vector>

#include "vochart/image/raster.hpp"
#include "vochart/scene3d/scene.hpp"

namespace vochart::render3d {

/// Premultiplied ARGB, one native-endian 32-bit word per pixel (Cairo's ARGB32), top row first.
struct OverlayRaster {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint32_t> argb;

  /// Coverage 0..1 at column x, row y; PreconditionError outside the raster.
  float alpha_at(int x, int y) const;
};

/// Where a label's text lands on the image: the box from the top of its capitals to its
/// baseline, its advance wide. `visible` is false for anchors behind the eye (not drawn).
struct LabelBox {
  float x0_px = 0.0f;
  float y0_px = 0.0f;
  float x1_px = 0.0f;
  float y1_px = 0.0f;
  bool visible = false;
};

/// The box of `label` in `scene` (its anchor projected by the scene's camera, then offset and
/// aligned), as draw_overlay places it.
LabelBox label_box(const scene3d::Scene& scene, const scene3d::Label& label);

/// Advance width of `text` in pixels at a cap height, as Cairo lays out DejaVu Sans.
float text_width_px(std::string_view text, float cap_height_px);

/// Every label, the title and the legend of `scene`, each text over a halo of the page colour
/// so it stays legible over tubes and grid, on a transparent raster of the scene's size.
OverlayRaster draw_overlay(const scene3d::Scene& scene);

/// Blends `overlay` over `frame` (source over); both of one size (PreconditionError otherwise).
void composite(const OverlayRaster& overlay, image::Raster& frame);

}  // namespace vochart::render3d
