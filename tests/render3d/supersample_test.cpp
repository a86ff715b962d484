// The supersampling filter needs no GL: it runs in every build.
#include "vochart/render3d/supersample.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <vector>

#include "vochart/core/errors.hpp"

using namespace vochart;
using render3d::downsample;

TEST_CASE("supersampling averages each block, turns GL's bottom-up rows top-down, drops alpha",
          "[render3d][image]") {
  // 4 × 2 source (bottom row first) → 2 × 1: left block 0/100/200/100 → 100, right block 40.
  const std::uint8_t bottom_up[] = {0,   0,   0,  255, 100, 100, 100, 255, 40,  40,  40,
                                    255, 40,  40, 40,  255, 200, 200, 200, 255, 100, 100,
                                    100, 255, 40, 40,  40,  255, 40,  40,  40,  255};
  image::Raster out;
  downsample(bottom_up, 2, 1, 2, out);
  REQUIRE(out.width_px == 2);
  REQUIRE(out.height_px == 1);
  CHECK(out.at(0, 0) == image::Pixel{100, 100, 100});
  CHECK(out.at(1, 0) == image::Pixel{40, 40, 40});

  // Factor 1 only flips; channels stay apart.
  const std::uint8_t two_rows[] = {1, 2, 3, 4, 5, 6, 7, 8};
  downsample(two_rows, 1, 2, 1, out);
  CHECK(out.at(0, 0) == image::Pixel{5, 6, 7});
  CHECK(out.at(0, 1) == image::Pixel{1, 2, 3});
}

TEST_CASE("supersampling rounds each channel of a 3 x 3 block to the nearest level",
          "[render3d][image]") {
  // Nine samples: red 0..8, green all 255, blue 1 in one sample only.
  std::uint8_t block[9 * 4];
  for (int i = 0; i < 9; ++i) {
    block[i * 4 + 0] = static_cast<std::uint8_t>(i);
    block[i * 4 + 1] = 255;
    block[i * 4 + 2] = i == 4 ? 5 : 0;
    block[i * 4 + 3] = 255;
  }
  image::Raster out;
  downsample(block, 1, 1, 3, out);
  CHECK(out.at(0, 0) == image::Pixel{4, 255, 1});  // 36/9 = 4; 5/9 rounds to 1
  CHECK_THROWS_AS(downsample(block, 1, 1, 5, out), InputError);
  CHECK_THROWS_AS(downsample(block, 1, 1, 0, out), InputError);
}

TEST_CASE("supersampling of random frames of awkward sizes matches a per-channel average",
          "[render3d][image][oracle]") {
  // Every factor, widths around the vector loop's steps (4 pixels, stopping 2 short of the end):
  // each output channel is the rounded mean of its k × k samples, rows flipped.
  std::mt19937 rng(2412);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int factor = 1; factor <= 4; ++factor) {
    for (int width : {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 13, 37, 333}) {
      for (int height : {1, 2, 5}) {
        const int sw = width * factor, sh = height * factor;
        std::vector<std::uint8_t> source(static_cast<std::size_t>(sw) * sh * 4);
        for (auto& v : source) v = static_cast<std::uint8_t>(byte(rng));
        image::Raster out;
        downsample(source.data(), width, height, factor, out);
        const int samples = factor * factor;
        for (int y = 0; y < height; ++y) {
          for (int x = 0; x < width; ++x) {
            for (int c = 0; c < 3; ++c) {
              int sum = 0;
              for (int sy = 0; sy < factor; ++sy) {
                const int bottom_up_row = sh - 1 - (y * factor + sy);
                for (int sx = 0; sx < factor; ++sx)
                  sum +=
                      source[(static_cast<std::size_t>(bottom_up_row) * sw + x * factor + sx) * 4 +
                             c];
              }
              INFO("factor " << factor << ", " << width << " x " << height << ", pixel " << x << ","
                             << y << ", channel " << c);
              REQUIRE(out.at(x, y)[static_cast<std::size_t>(c)] == (sum + samples / 2) / samples);
            }
          }
        }
      }
    }
  }
}
