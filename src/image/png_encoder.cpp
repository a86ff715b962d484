// The fast setting converts and compresses the rows in parts of about 256 KB, which stay in the
// cache: gathered whole, a 2067 × 2886 composite's rows were 18 MB of fresh memory per thread,
// more than its compression costs. The small setting filters and compares whole images, so it
// gathers the rows; its buffers, like the stream's, are reused per thread.
#include "vochart/image/png_encoder.hpp"

#include <algorithm>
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
  LargeBuffer rows;      // filter byte 0 and the RGB row, per row (the small setting)
  LargeBuffer filtered;  // adaptively filtered rows (Max only)
  LargeBuffer zlib;
  LargeBuffer alternative;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

constexpr std::size_t kPartBytes = std::size_t{256} << 10;

// Row y as PNG stores it unfiltered: the filter byte 0, then R, G, B per pixel.
void unfiltered_row(const ImageView& image, int y, std::uint8_t* out) {
  out[0] = 0;
  image.rgb_row(y, out + 1);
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
  const std::size_t total = line * static_cast<std::size_t>(image.height_px);
  if (compression == PngCompression::Fast) {
    const int rows_per_part = static_cast<int>(std::max<std::size_t>(1, kPartBytes / line));
    int y = 0;
    const auto next_rows = [&](std::span<std::uint8_t> part) {
      const int end = std::min(image.height_px, y + rows_per_part);
      std::size_t n = 0;
      for (; y < end; ++y, n += line) unfiltered_row(image, y, part.data() + n);
      return n;
    };
    // Grows s.zlib: data() after.
    if (const auto size =
            detail::zlib_fast_parts(total, line * static_cast<std::size_t>(rows_per_part),
                                    next_rows, detail::zlib_fast_room(total), s.zlib))
      return {s.zlib.data(), *size};
  }
  const std::span<std::uint8_t> rows = s.rows.resize(total);
  for (int y = 0; y < image.height_px; ++y)
    unfiltered_row(image, y, rows.data() + static_cast<std::size_t>(y) * line);
  if (compression == PngCompression::Fast) {
    // Rows that outgrew the room in parts: one stateless call falls back to stored blocks.
    const std::size_t size = detail::zlib_fast(rows, s.zlib);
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
