// The PNG encoder and the supersampling filter need no GL: they run in every build.
#include <libdeflate.h>

#include <catch2/catch.hpp>
#include <cstring>

#include "render3d/png_decode.hpp"
#include "vochart/render3d/image.hpp"

using namespace vochart::render3d;

TEST_CASE("a PNG decodes back to the image it was made from", "[render3d][png]") {
  RgbaImage image{37, 21, std::vector<std::uint8_t>(37 * 21 * 4)};
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : (i * 7919) % 251);
  const auto png = encode_png(image);
  const RgbaImage decoded = vochart::test::decode_png(png);
  CHECK(decoded.width_px == 37);
  CHECK(decoded.height_px == 21);
  CHECK(decoded.rgba == image.rgba);
}

TEST_CASE("supersampling averages each block and turns GL's bottom-up rows top-down",
          "[render3d][image]") {
  // 4 × 2 source (bottom row first) → 2 × 1: left block 0/100/200/... right block all 40.
  const std::uint8_t bottom_up[] = {0,   0,   0,  255, 100, 100, 100, 255, 40,  40,  40,
                                    255, 40,  40, 40,  255, 200, 200, 200, 255, 100, 100,
                                    100, 255, 40, 40,  40,  255, 40,  40,  40,  255};
  const RgbaImage out = downsample(bottom_up, 2, 1, 2);
  CHECK(out.at(0, 0) == std::array<std::uint8_t, 4>{100, 100, 100, 255});
  CHECK(out.at(1, 0) == std::array<std::uint8_t, 4>{40, 40, 40, 255});

  // Factor 1 only flips.
  const std::uint8_t two_rows[] = {1, 2, 3, 4, 5, 6, 7, 8};
  const RgbaImage flipped = downsample(two_rows, 1, 2, 1);
  CHECK(flipped.at(0, 0) == std::array<std::uint8_t, 4>{5, 6, 7, 8});
}
