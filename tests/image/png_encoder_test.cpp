#include "vochart/image/png_encoder.hpp"

#include <catch2/catch.hpp>
#include <cstring>
#include <thread>

#include "image/test_rasters.hpp"
#include "support/png_decode.hpp"
#include "vochart/core/check.hpp"
#include "vochart/image/png_chunks.hpp"

using namespace vochart;
using image::PngCompression;
using test::Texture;

namespace {

// Decodes with zlib and the specification's filters (tests/support), never with our code.
void check_round_trip(const image::Raster& r, const std::string& png) {
  const auto chunks = test::png_chunks(png);
  REQUIRE(chunks.size() == 3);
  CHECK(chunks[0].type == "IHDR");
  CHECK(chunks[1].type == "IDAT");
  CHECK(chunks[2].type == "IEND");
  const test::DecodedPng decoded = test::decode_png(png);
  CHECK(decoded.width_px == r.width_px);
  CHECK(decoded.height_px == r.height_px);
  CHECK(decoded.channels == 3);
  CHECK(decoded.pixels == r.rgb);
}

}  // namespace

TEST_CASE("random rasters of every texture and awkward sizes decode to their pixels",
          "[image][png]") {
  const std::pair<int, int> sizes[] = {{1, 1}, {1, 37}, {53, 1}, {2, 2}, {64, 48}, {333, 127}};
  std::uint32_t seed = 1;
  for (const auto& [w, h] : sizes) {
    for (Texture t : {Texture::Noise, Texture::Flat, Texture::Gradient}) {
      const image::Raster r = test::generated_raster(w, h, t, seed++);
      for (PngCompression c : {PngCompression::Fast, PngCompression::Max}) {
        INFO(w << " x " << h << " " << test::texture_name(t)
               << (c == PngCompression::Fast ? " fast" : " max"));
        check_round_trip(r, image::encode_png(r, c));
      }
    }
  }
}

TEST_CASE("max compression picks per-row filters where they help and is never larger",
          "[image][png]") {
  for (Texture t : {Texture::Flat, Texture::Gradient}) {
    INFO(test::texture_name(t));
    const image::Raster r = test::generated_raster(400, 300, t, 11);
    const std::string fast = image::encode_png(r, PngCompression::Fast);
    const std::string max = image::encode_png(r, PngCompression::Max);
    CHECK(max.size() <= fast.size());
    const std::string rows =
        test::inflate(test::png_chunks(max)[1].data, (400 * 3 + 1) * std::size_t{300});
    bool any_filter = false;
    for (std::size_t y = 0; y < 300; ++y) any_filter = any_filter || rows[y * (400 * 3 + 1)] != 0;
    // A gradient compresses far better filtered; flat colour unfiltered.
    if (t == Texture::Gradient) CHECK(any_filter);
  }
}

TEST_CASE("image data is the IDAT payload: a zlib stream of the filtered rows", "[image][png]") {
  const image::Raster r = test::generated_raster(90, 70, Texture::Flat, 5);
  const std::string data = image::png_image_data(r);
  CHECK(data == test::png_chunks(image::encode_png(r))[1].data);
  const std::string rows = test::inflate(data, (90 * 3 + 1) * std::size_t{70});
  for (std::size_t y = 0; y < 70; ++y) {
    CHECK(rows[y * (90 * 3 + 1)] == 0);  // fast: unfiltered
    CHECK(std::memcmp(rows.data() + y * (90 * 3 + 1) + 1, r.row(static_cast<int>(y)), 90 * 3) == 0);
  }
}

TEST_CASE("every pixel layout a backend draws in encodes like the same RGB raster",
          "[image][png]") {
  const image::Raster r = test::generated_raster(31, 17, Texture::Noise, 3);
  // The same pixels as GL's RGBA bytes and as Cairo's native-endian xRGB words, rows padded.
  const std::ptrdiff_t stride = 31 * 4 + 12;
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(stride) * 17, 0xEE);
  std::vector<std::uint8_t> xrgb(rgba.size(), 0xEE);
  for (int y = 0; y < 17; ++y) {
    for (int x = 0; x < 31; ++x) {
      const image::Pixel p = r.at(x, y);
      std::uint8_t* a = rgba.data() + y * stride + x * 4;
      a[0] = p[0], a[1] = p[1], a[2] = p[2], a[3] = static_cast<std::uint8_t>(x * 8);
      const std::uint32_t word =
          0xAB000000u | std::uint32_t{p[0]} << 16 | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]};
      std::memcpy(xrgb.data() + y * stride + x * 4, &word, 4);
    }
  }
  const std::string expected = image::encode_png(r);
  CHECK(image::encode_png(
            image::ImageView{rgba.data(), 31, 17, stride, image::PixelLayout::Rgba8}) == expected);
  CHECK(image::encode_png(
            image::ImageView{xrgb.data(), 31, 17, stride, image::PixelLayout::Xrgb32}) == expected);
}

TEST_CASE("the same raster gives the same bytes, on any thread and after other images",
          "[image][png][determinism]") {
  const image::Raster r = test::generated_raster(500, 400, Texture::Flat, 21);
  const image::Raster other = test::generated_raster(700, 100, Texture::Noise, 22);
  for (PngCompression c : {PngCompression::Fast, PngCompression::Max}) {
    const std::string first = image::encode_png(r, c);
    (void)image::encode_png(other, c);  // scratch buffers of another size in between
    std::string on_thread;
    std::thread([&] { on_thread = image::encode_png(r, c); }).join();
    CHECK(image::encode_png(r, c) == first);
    CHECK(on_thread == first);
  }
}

TEST_CASE("the fast encoding gives the pinned bytes: the same on every x86-64 CPU with SSE4.2",
          "[image][png][determinism]") {
  // igzip picks code paths by CPU; with SSE4.2 (every x86-64 CPU since 2008–2011) all of them
  // give these bytes (docs/png-encoding.md). A CPU without SSE4.2, another architecture or
  // another ISA-L release may not: this test says so there, instead of goldens drifting silently.
  const image::Raster flat = test::generated_raster(320, 240, Texture::Flat, 2024);
  const image::Raster gradient = test::generated_raster(320, 240, Texture::Gradient, 2025);
  CHECK(image::crc32(image::encode_png(flat)) == 0x5266B0EAu);
  CHECK(image::crc32(image::encode_png(gradient)) == 0x74ECAE86u);
  // Rows of 1.4 MB, compressed in parts of 256 KB.
  const image::Raster large = test::generated_raster(1000, 480, Texture::Flat, 2026);
  CHECK(image::crc32(image::encode_png(large)) == 0x93D403DEu);
}

TEST_CASE("an empty image is refused", "[image][png]") {
  image::Raster empty;
  CHECK_THROWS_AS(image::encode_png(empty), PreconditionError);
  CHECK_THROWS_AS(image::png_image_data(empty), PreconditionError);
}
