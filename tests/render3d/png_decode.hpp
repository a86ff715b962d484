#pragma once
// A PNG reader just good enough for our own output (8-bit RGB or RGBA, one zlib stream, any
// filter), so tests can check what the encoder wrote.

#include <libdeflate.h>

#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "vochart/render3d/image.hpp"

namespace vochart::test {

inline std::uint32_t read_u32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

inline render3d::RgbaImage decode_png(const std::vector<unsigned char>& png) {
  const unsigned char signature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (png.size() < 8 || !std::equal(signature, signature + 8, png.begin()))
    throw std::runtime_error("not a PNG");
  render3d::RgbaImage image;
  int channels = 0;
  std::vector<unsigned char> zlib;
  for (std::size_t at = 8; at + 12 <= png.size();) {
    const std::uint32_t length = read_u32(&png[at]);
    const std::string type(reinterpret_cast<const char*>(&png[at + 4]), 4);
    const unsigned char* data = &png[at + 8];
    if (libdeflate_crc32(0, &png[at + 4], length + 4) != read_u32(data + length))
      throw std::runtime_error("bad CRC in " + type);
    if (type == "IHDR") {
      image.width_px = static_cast<int>(read_u32(data));
      image.height_px = static_cast<int>(read_u32(data + 4));
      channels = data[9] == 2 ? 3 : data[9] == 6 ? 4 : 0;
      if (data[8] != 8 || channels == 0) throw std::runtime_error("unsupported PNG format");
    } else if (type == "IDAT") {
      zlib.insert(zlib.end(), data, data + length);
    }
    at += 12 + length;
  }
  const std::size_t stride = static_cast<std::size_t>(image.width_px) * channels;
  std::vector<unsigned char> raw((stride + 1) * static_cast<std::size_t>(image.height_px));
  libdeflate_decompressor* d = libdeflate_alloc_decompressor();
  const auto status =
      libdeflate_zlib_decompress(d, zlib.data(), zlib.size(), raw.data(), raw.size(), nullptr);
  libdeflate_free_decompressor(d);
  if (status != LIBDEFLATE_SUCCESS) throw std::runtime_error("bad zlib stream");
  std::vector<unsigned char> previous(stride, 0), row(stride);
  image.rgba.assign(static_cast<std::size_t>(image.width_px) * image.height_px * 4, 255);
  for (int y = 0; y < image.height_px; ++y) {
    const unsigned char* line = &raw[static_cast<std::size_t>(y) * (stride + 1)];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? row[i - channels] : 0;
      const int b = previous[i];
      const int c = i >= static_cast<std::size_t>(channels) ? previous[i - channels] : 0;
      int predictor = 0;
      switch (line[0]) {
        case 1:
          predictor = a;
          break;
        case 2:
          predictor = b;
          break;
        case 3:
          predictor = (a + b) / 2;
          break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
          break;
        }
        default:
          break;
      }
      row[i] = static_cast<unsigned char>(line[1 + i] + predictor);
    }
    for (int x = 0; x < image.width_px; ++x) {
      for (int ch = 0; ch < channels; ++ch) {
        image.rgba[(static_cast<std::size_t>(y) * image.width_px + x) * 4 + ch] =
            row[static_cast<std::size_t>(x) * channels + ch];
      }
    }
    std::swap(previous, row);
  }
  return image;
}

}  // namespace vochart::test
