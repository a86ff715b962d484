// RGBA images: supersampling's box filter and a minimal PNG encoder (libdeflate for the zlib
// stream and the CRC). Duplicates the chart's PNG encoder (src/render/, issue 3) for now.
#include "vochart/render3d/image.hpp"

#include <libdeflate.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

#include "vochart/core/errors.hpp"

namespace vochart::render3d {
namespace {

void put_u32(std::vector<unsigned char>& out, std::uint32_t value) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<unsigned char>(value >> shift));
}

void put_chunk(std::vector<unsigned char>& out, const char type[4],
               const std::vector<unsigned char>& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put_u32(out, libdeflate_crc32(0, out.data() + type_at, data.size() + 4));
}

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return static_cast<std::uint8_t>(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

// One filtered scanline: the filter whose output has the smallest sum of |signed bytes| (the
// heuristic the PNG specification recommends).
void filter_row(const std::uint8_t* row, const std::uint8_t* above, std::size_t length,
                std::vector<std::vector<unsigned char>>& filtered,
                std::vector<unsigned char>& out) {
  constexpr std::size_t kBpp = 3;
  for (std::size_t i = 0; i < length; ++i) {
    const int a = i >= kBpp ? row[i - kBpp] : 0;
    const int b = above != nullptr ? above[i] : 0;
    const int c = i >= kBpp && above != nullptr ? above[i - kBpp] : 0;
    filtered[0][i] = row[i];
    filtered[1][i] = static_cast<unsigned char>(row[i] - a);
    filtered[2][i] = static_cast<unsigned char>(row[i] - b);
    filtered[3][i] = static_cast<unsigned char>(row[i] - (a + b) / 2);
    filtered[4][i] = static_cast<unsigned char>(row[i] - paeth(a, b, c));
  }
  std::size_t best = 0;
  long best_cost = -1;
  for (std::size_t f = 0; f < 5; ++f) {
    long cost = 0;
    for (unsigned char v : filtered[f]) cost += v < 128 ? v : 256 - v;
    if (best_cost < 0 || cost < best_cost) best = f, best_cost = cost;
  }
  out.push_back(static_cast<unsigned char>(best));
  out.insert(out.end(), filtered[best].begin(), filtered[best].end());
}

}  // namespace

std::array<std::uint8_t, 4> RgbaImage::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) +
                         static_cast<std::size_t>(x)) *
                        4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

namespace {

// The factor is a template argument so the loops unroll and the averaging divides by a
// constant; channels are summed two at a time in 16-bit lanes of a 32-bit word (at most
// 16 × 255 per lane). A plain per-channel loop took longer than the GL frame at -O2.
template <int kFactor>
void downsample_rows(const std::uint8_t* bottom_up_rgba, RgbaImage& image) {
  const std::size_t width = static_cast<std::size_t>(image.width_px);
  const std::size_t source_height = static_cast<std::size_t>(image.height_px) * kFactor;
  const std::size_t source_row = width * kFactor * 4;
  constexpr std::uint32_t kSamples = kFactor * kFactor;
  constexpr std::uint32_t kLanes = 0x00FF00FFu;
  for (std::size_t y = 0; y < static_cast<std::size_t>(image.height_px); ++y) {
    // GL rows run bottom-up: output row y takes source rows counted from the top.
    const std::uint8_t* rows[kFactor];
    for (std::size_t sy = 0; sy < kFactor; ++sy)
      rows[sy] = bottom_up_rgba + (source_height - 1 - (y * kFactor + sy)) * source_row;
    std::uint8_t* out = image.rgba.data() + y * width * 4;
    for (std::size_t x = 0; x < width; ++x) {
      std::uint32_t even = 0, odd = 0;  // channels 0 and 2, channels 1 and 3
      for (std::size_t sy = 0; sy < kFactor; ++sy) {
        for (std::size_t sx = 0; sx < kFactor; ++sx) {
          std::uint32_t pixel;
          std::memcpy(&pixel, rows[sy] + (x * kFactor + sx) * 4, 4);
          even += pixel & kLanes;
          odd += (pixel >> 8) & kLanes;
        }
      }
      out[x * 4 + 0] = static_cast<std::uint8_t>(((even & 0xFFFFu) + kSamples / 2) / kSamples);
      out[x * 4 + 1] = static_cast<std::uint8_t>(((odd & 0xFFFFu) + kSamples / 2) / kSamples);
      out[x * 4 + 2] = static_cast<std::uint8_t>(((even >> 16) + kSamples / 2) / kSamples);
      out[x * 4 + 3] = static_cast<std::uint8_t>(((odd >> 16) + kSamples / 2) / kSamples);
    }
  }
}

}  // namespace

RgbaImage downsample(const std::uint8_t* bottom_up_rgba, int width_px, int height_px, int factor) {
  RgbaImage image{width_px, height_px,
                  std::vector<std::uint8_t>(static_cast<std::size_t>(width_px) * height_px * 4)};
  switch (factor) {
    case 1:
      downsample_rows<1>(bottom_up_rgba, image);
      break;
    case 2:
      downsample_rows<2>(bottom_up_rgba, image);
      break;
    case 3:
      downsample_rows<3>(bottom_up_rgba, image);
      break;
    case 4:
      downsample_rows<4>(bottom_up_rgba, image);
      break;
    default:
      throw InputError("downsample: factor " + std::to_string(factor) + " is out of range (1..4)");
  }
  return image;
}

std::vector<unsigned char> encode_png(const RgbaImage& image) {
  const std::size_t width = static_cast<std::size_t>(image.width_px);
  const std::size_t row_bytes = width * 3;
  std::vector<unsigned char> raw;
  raw.reserve((row_bytes + 1) * static_cast<std::size_t>(image.height_px));
  std::vector<std::uint8_t> row(row_bytes), above(row_bytes);
  std::vector<std::vector<unsigned char>> scratch(5, std::vector<unsigned char>(row_bytes));
  for (int y = 0; y < image.height_px; ++y) {
    const std::uint8_t* src = image.rgba.data() + static_cast<std::size_t>(y) * width * 4;
    for (std::size_t x = 0; x < width; ++x) {
      for (std::size_t c = 0; c < 3; ++c) row[x * 3 + c] = src[x * 4 + c];
    }
    filter_row(row.data(), y == 0 ? nullptr : above.data(), row_bytes, scratch, raw);
    std::swap(row, above);
  }
  std::unique_ptr<libdeflate_compressor, decltype(&libdeflate_free_compressor)> compressor(
      libdeflate_alloc_compressor(6), &libdeflate_free_compressor);
  if (!compressor) throw InputError("PNG: libdeflate could not allocate a compressor");
  std::vector<unsigned char> zlib(libdeflate_zlib_compress_bound(compressor.get(), raw.size()));
  zlib.resize(
      libdeflate_zlib_compress(compressor.get(), raw.data(), raw.size(), zlib.data(), zlib.size()));

  std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<unsigned char> header;
  put_u32(header, static_cast<std::uint32_t>(image.width_px));
  put_u32(header, static_cast<std::uint32_t>(image.height_px));
  header.insert(header.end(),
                {8, 2, 0, 0, 0});  // 8-bit, RGB, deflate, adaptive filters, no interlace
  put_chunk(png, "IHDR", header);
  put_chunk(png, "IDAT", zlib);
  put_chunk(png, "IEND", {});
  return png;
}

void write_file(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw InputError("cannot write '" + path.string() + "'");
}

}  // namespace vochart::render3d
