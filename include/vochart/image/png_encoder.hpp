#pragma once
// PNG encoding of opaque 8-bit RGB images, from a Raster or straight from a backend's memory
// (an ImageView), so that a Cairo surface or a GL framebuffer needs no intermediate copy.

#include <optional>
#include <string>

#include "vochart/image/raster.hpp"

namespace vochart::image {

/// Fast: ISA-L igzip (level 2) of the unfiltered rows, the default; a 1600 × 1200 chart in
/// about 1.5 ms. Unfiltered rows compress best at this level, for charts and for the GL view.
/// Max: the smallest file, for pages that hold many images: libdeflate level 9 of the unfiltered
/// rows and of per-row adaptive filters, the smaller kept; tens of times slower.
enum class PngCompression { Fast, Max };

/// The zlib stream of the image's rows, each with its filter byte: the data of an IDAT chunk
/// (or, after a sequence number, of an APNG fdAT chunk). The same input gives the same bytes.
std::string png_image_data(const ImageView& image,
                           PngCompression compression = PngCompression::Fast);
std::string png_image_data(const Raster& raster, PngCompression compression = PngCompression::Fast);

/// A whole PNG file (signature, IHDR, one IDAT, IEND), 8-bit RGB; with `dpi`, a pHYs chunk
/// before the IDAT records the resolution, so a word processor places the figure at its size.
std::string encode_png(const ImageView& image, PngCompression compression = PngCompression::Fast,
                       std::optional<double> dpi = std::nullopt);
std::string encode_png(const Raster& raster, PngCompression compression = PngCompression::Fast,
                       std::optional<double> dpi = std::nullopt);

}  // namespace vochart::image
