#pragma once
// The Cairo backend: a chart display list to pixels, PNG, SVG or PDF bytes (libosmscout's one
// library per backend). Cairo stays private to this library; pixels and PNG encoding are the
// image library's. Output is deterministic: the same display list and options give the same
// bytes (PDF dates fixed, SVG ids renumbered per document).

#include <optional>
#include <string>
#include <string_view>

#include "vochart/chart/display_list.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/chart/style.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/image/raster.hpp"
#include "vochart/render/image_format.hpp"

namespace vochart::render {

struct RenderOptions {
  std::string palette = "day";
  /// PNG only; SVG and PDF are vector, 1 mm = 2.8346 pt. Unset: the figure's own (png_dpi).
  std::optional<double> dpi;
  image::PngCompression png = image::PngCompression::Fast;
};

/// Pixels of a page of `width_mm` at `dpi`.
int pixels_for(double length_mm, double dpi);

/// A palette colour as a pixel.
image::Pixel pixel_of(chart::Rgb colour);

image::Raster rasterize(const chart::DisplayList& list, const chart::Palette& palette, double dpi);
/// The same into `out`, reusing its buffer (a replay renders hundreds of frames of one size, and
/// fresh multi-megabyte buffers cost more in page faults than the drawing).
void rasterize_into(const chart::DisplayList& list, const chart::Palette& palette, double dpi,
                    image::Raster& out);

/// Drawn and encoded straight from Cairo's surface, without an intermediate raster.
std::string render_png(const chart::DisplayList& list, const chart::Palette& palette, double dpi,
                       image::PngCompression compression = image::PngCompression::Fast);
/// SVG as a string (the HTML report inlines it). Size attributes in millimetres.
std::string render_svg(const chart::DisplayList& list, const chart::Palette& palette);
std::string render_pdf(const chart::DisplayList& list, const chart::Palette& palette);
/// Any of the three, palette by name.
std::string render(const chart::DisplayList& list, ImageFormat format,
                   const RenderOptions& options);

/// Text widths as Cairo lays them out with the pinned font (to check the builders' estimate).
class CairoTextMetrics final : public chart::TextMetrics {
 public:
  double width_mm(std::string_view utf8, double size_mm, bool bold) const override;
};

}  // namespace vochart::render
