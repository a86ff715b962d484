#pragma once
// An 8-bit RGBA image, top row first, and the PNG encoder for it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace vochart::render3d {

struct RgbaImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgba;  ///< width × height × 4, top row first

  std::array<std::uint8_t, 4> at(int x, int y) const;
};

/// Box-filters a bottom-up framebuffer of (width·factor) × (height·factor) down to
/// width × height, flipping it top row first: the anti-aliasing step of supersampling.
RgbaImage downsample(const std::uint8_t* bottom_up_rgba, int width_px, int height_px, int factor);

/// A PNG (8-bit RGB; the figure is opaque, so alpha is dropped), zlib stream by libdeflate.
/// Note: duplicates the chart's encoder in src/render/ (issue 3) until the lead merges them.
std::vector<unsigned char> encode_png(const RgbaImage& image);

/// Writes bytes to a file. Throws InputError naming the path when it cannot.
void write_file(const std::filesystem::path& path, const std::vector<unsigned char>& bytes);

}  // namespace vochart::render3d
