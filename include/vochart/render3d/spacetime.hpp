#pragma once
// Entry points for the CLI (`vochart render --spacetime`) and the HTML report: one run in, one
// space-time figure out. All throw InputError saying why when is_available() is false, and
// InputError for bad options.

#include <string>

#include "vochart/chart/palette.hpp"
#include "vochart/image/png_encoder.hpp"
#include "vochart/image/raster.hpp"
#include "vochart/render3d/gl_context.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::render3d {

/// Loads the GL library and makes the context for views of these options' size, as the first
/// view would; for a batch to start it early. Throws as the views would.
void prepare_spacetime(const scene3d::SpacetimeOptions& options);

/// The figure as pixels (options.width_px × options.height_px) in the colours of `palette`.
image::Raster render_spacetime_image(const SimResult& result,
                                     const scene3d::SpacetimeOptions& options,
                                     const chart::Palette& palette);

/// The figure as PNG bytes.
std::string render_spacetime_png(const SimResult& result, const scene3d::SpacetimeOptions& options,
                                 const chart::Palette& palette,
                                 image::PngCompression compression = image::PngCompression::Fast);

}  // namespace vochart::render3d
