#pragma once
// The pieces of a PNG file, for writers that assemble their own (the animated PNG of a replay):
// the signature, chunks with their CRC, the IHDR of an 8-bit RGB image and the zlib stream of a
// raster's rows. encode_png is built from the same pieces.

#include <string>
#include <string_view>

#include "vochart/render/cairo_render.hpp"

namespace vochart::render {

inline constexpr std::string_view kPngSignature{"\x89PNG\r\n\x1a\n", 8};

/// Appends one chunk to `out`: big-endian length, the four-letter type, the data, CRC-32.
void append_png_chunk(std::string& out, std::string_view type, std::string_view data);

/// The 13 data bytes of the IHDR chunk of an 8-bit RGB, non-interlaced image.
std::string png_ihdr(int width_px, int height_px);

/// The zlib stream of the raster's rows with their filter bytes: the data of an IDAT (or, after a
/// sequence number, an APNG fdAT) chunk.
std::string png_image_data(const Raster& raster, PngCompression compression = PngCompression::Fast);

}  // namespace vochart::render
