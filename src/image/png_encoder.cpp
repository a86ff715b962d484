// Rows gathered into one buffer with their filter bytes, then one zlib stream: a frame is a few
// megabytes, so a single call to the compressor beats streaming, and the buffers are reused per
// thread (fresh pages for 5.8 MB cost more than the compression).
#include "vochart/image/png_encoder.hpp"

#include <array>
#include <cstdlib>
#include <span>
#include <vector>

#include "deflate.hpp"
#include "vochart/core/check.hpp"
#include "vochart/image/png_chunks.hpp"

namespace vochart::image {

namespace {

constexpr int kMaxLevel = 9;  // 12 is 8 % smaller still on a key frame but 15 times slower

struct Scratch {
  LargeBuffer rows;      // filter byte 0 and the RGB row, per row
  LargeBuffer filtered;  // adaptively filtered rows (Max only)
  LargeBuffer zlib;
  LargeBuffer alternative;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// Per row, the filter (PNG specification 9.2) whose output has the least sum of absolute
// values as signed bytes: the heuristic the specification recommends (12.8).
void filter_adaptively(std::span<const std::uint8_t> rows, std::size_t row_bytes,
                       std::span<std::uint8_t> out) {
  const std::size_t line = row_bytes + 1;
  std::array<std::vector<std::uint8_t>, 5> candidate;
  for (auto& c : candidate) c.resize(row_bytes);
  for (std::size_t y = 0; y * line < rows.size(); ++y) {
    const std::uint8_t* row = rows.data() + y * line + 1;
    const std::uint8_t* above = y > 0 ? row - line : nullptr;
    std::array<long, 5> cost{};
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int a = i >= 3 ? row[i - 3] : 0;
      const int b = above ? above[i] : 0;
      const int c = above && i >= 3 ? above[i - 3] : 0;
      const std::array<int, 5> prediction{0, a, b, (a + b) / 2, paeth(a, b, c)};
      for (std::size_t f = 0; f < 5; ++f) {
        const auto v = static_cast<std::uint8_t>(row[i] - prediction[f]);
        candidate[f][i] = v;
        cost[f] += v < 128 ? v : 256 - v;
      }
    }
    std::size_t best = 0;
    for (std::size_t f = 1; f < 5; ++f)
      if (cost[f] < cost[best]) best = f;
    out[y * line] = static_cast<std::uint8_t>(best);
    std::copy(candidate[best].begin(), candidate[best].end(), out.data() + y * line + 1);
  }
}

// The zlib stream of the image's rows, in scratch().zlib.
std::span<const std::uint8_t> compress(const ImageView& image, PngCompression compression) {
  VOCHART_CHECK(image.width_px >= 1 && image.height_px >= 1,
                "a PNG is at least 1 x 1 px, got " + std::to_string(image.width_px) + " x " +
                    std::to_string(image.height_px));
  Scratch& s = scratch();
  const std::size_t row_bytes = static_cast<std::size_t>(image.width_px) * 3;
  const std::size_t line = row_bytes + 1;
  const std::span<std::uint8_t> rows =
      s.rows.resize(line * static_cast<std::size_t>(image.height_px));
  for (int y = 0; y < image.height_px; ++y) {
    std::uint8_t* out = rows.data() + static_cast<std::size_t>(y) * line;
    out[0] = 0;  // filter type None
    image.rgb_row(y, out + 1);
  }
  if (compression == PngCompression::Fast) {
    const std::size_t size = detail::zlib_fast(rows, s.zlib);  // grows s.zlib: data() after
    return {s.zlib.data(), size};
  }
  // Flat charts compress best unfiltered, gradients filtered: keep the smaller.
  const std::size_t plain = detail::zlib_small(rows, kMaxLevel, s.zlib);
  const std::span<std::uint8_t> filtered_rows = s.filtered.resize(rows.size());
  filter_adaptively(rows, row_bytes, filtered_rows);
  const std::size_t filtered = detail::zlib_small(filtered_rows, kMaxLevel, s.alternative);
  if (filtered >= plain) return {s.zlib.data(), plain};
  return {s.alternative.data(), filtered};
}

std::string_view as_chars(std::span<const std::uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

}  // namespace

std::string png_image_data(const ImageView& image, PngCompression compression) {
  return std::string(as_chars(compress(image, compression)));
}

std::string png_image_data(const Raster& raster, PngCompression compression) {
  return png_image_data(raster.view(), compression);
}

std::string encode_png(const ImageView& image, PngCompression compression,
                       std::optional<double> dpi) {
  const std::string_view zlib = as_chars(compress(image, compression));
  std::string png(kPngSignature);
  png.reserve(png.size() + 25 + 21 + zlib.size() + 12 + 12);
  append_png_chunk(png, "IHDR", png_ihdr(image.width_px, image.height_px));
  if (dpi) append_png_chunk(png, "pHYs", png_phys(*dpi));
  append_png_chunk(png, "IDAT", zlib);
  append_png_chunk(png, "IEND", "");
  return png;
}

std::string encode_png(const Raster& raster, PngCompression compression,
                       std::optional<double> dpi) {
  return encode_png(raster.view(), compression, dpi);
}

}  // namespace vochart::image
