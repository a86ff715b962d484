#include "vochart/render3d/supersample.hpp"

#include <cstring>
#include <string>

#include "vochart/core/errors.hpp"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace vochart::render3d {

namespace {

// Output pixel x of the source rows `rows` (top first), as RGB at `rgb`. The factor is a template
// argument so the loops unroll and the averaging divides by a constant; channels are summed two
// at a time in 16-bit lanes of a 32-bit word (at most 16 × 255 per lane). A plain per-channel
// loop took longer than the GL frame at -O2.
template <int kFactor>
void average_pixel(const std::uint8_t* const* rows, std::size_t x, std::uint8_t* rgb) {
  constexpr std::uint32_t kSamples = kFactor * kFactor;
  constexpr std::uint32_t kLanes = 0x00FF00FFu;
  std::uint32_t even = 0, odd = 0;  // channels 0 and 2 (R, B), channel 1 (G) and alpha
  for (std::size_t sy = 0; sy < kFactor; ++sy) {
    for (std::size_t sx = 0; sx < kFactor; ++sx) {
      std::uint32_t pixel;
      std::memcpy(&pixel, rows[sy] + (x * kFactor + sx) * 4, 4);
      even += pixel & kLanes;
      odd += (pixel >> 8) & kLanes;
    }
  }
  rgb[0] = static_cast<std::uint8_t>(((even & 0xFFFFu) + kSamples / 2) / kSamples);
  rgb[1] = static_cast<std::uint8_t>(((odd & 0xFFFFu) + kSamples / 2) / kSamples);
  rgb[2] = static_cast<std::uint8_t>(((even >> 16) + kSamples / 2) / kSamples);
}

template <int kFactor>
void downsample_rows(const std::uint8_t* bottom_up_rgba, image::Raster& out) {
  const std::size_t width = static_cast<std::size_t>(out.width_px);
  const std::size_t source_height = static_cast<std::size_t>(out.height_px) * kFactor;
  const std::size_t source_row = width * kFactor * 4;
  for (std::size_t y = 0; y < static_cast<std::size_t>(out.height_px); ++y) {
    // GL rows run bottom-up: output row y takes source rows counted from the top.
    const std::uint8_t* rows[kFactor];
    for (std::size_t sy = 0; sy < kFactor; ++sy)
      rows[sy] = bottom_up_rgba + (source_height - 1 - (y * kFactor + sy)) * source_row;
    std::uint8_t* row = out.row(static_cast<int>(y));
    for (std::size_t x = 0; x < width; ++x) average_pixel<kFactor>(rows, x, row + x * 3);
  }
}

#if defined(__x86_64__)
// The factor the 3D view uses, four output pixels at a time: the two source rows' eight pixels
// widened to 16-bit lanes, summed in pairs down and across, rounded as above, packed and the
// alpha dropped by one byte shuffle (3.8 ms for a 2560 × 1920 frame before). The 16-byte store
// runs 4 bytes into the next pixels' place, so the loop stops two pixels before the end of the
// row and average_pixel does the rest. The same bytes as the plain loop's.
__attribute__((target("ssse3"))) void downsample_rows_2_ssse3(const std::uint8_t* bottom_up_rgba,
                                                              image::Raster& out) {
  const std::size_t width = static_cast<std::size_t>(out.width_px);
  const std::size_t source_height = static_cast<std::size_t>(out.height_px) * 2;
  const std::size_t source_row = width * 2 * 4;
  const __m128i zero = _mm_setzero_si128();
  const __m128i two = _mm_set1_epi16(2);
  const __m128i rgb = _mm_setr_epi8(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, -1, -1, -1, -1);
  // Two source pixels of each row (16-bit lanes) to one sum of four in the low half.
  const auto pair_sum = [&](__m128i top, __m128i bottom) {
    const __m128i down = _mm_add_epi16(top, bottom);
    return _mm_add_epi16(down, _mm_srli_si128(down, 8));
  };
  // Four source pixels of each row to two rounded averages, in the low halves of 16-bit lanes.
  const auto averages = [&](__m128i top, __m128i bottom) {
    const __m128i left = pair_sum(_mm_unpacklo_epi8(top, zero), _mm_unpacklo_epi8(bottom, zero));
    const __m128i right = pair_sum(_mm_unpackhi_epi8(top, zero), _mm_unpackhi_epi8(bottom, zero));
    return _mm_srli_epi16(_mm_add_epi16(_mm_unpacklo_epi64(left, right), two), 2);
  };
  for (std::size_t y = 0; y < static_cast<std::size_t>(out.height_px); ++y) {
    const std::uint8_t* top = bottom_up_rgba + (source_height - 1 - 2 * y) * source_row;
    const std::uint8_t* bottom = top - source_row;
    std::uint8_t* row = out.row(static_cast<int>(y));
    std::size_t x = 0;
    for (; x + 6 <= width; x += 4) {
      const auto load = [&](const std::uint8_t* p) {
        return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + x * 8));
      };
      const __m128i first = averages(load(top), load(bottom));
      const __m128i second = averages(load(top + 16), load(bottom + 16));
      const __m128i pixels = _mm_packus_epi16(first, second);
      _mm_storeu_si128(reinterpret_cast<__m128i*>(row + x * 3), _mm_shuffle_epi8(pixels, rgb));
    }
    const std::uint8_t* const rows[] = {top, bottom};
    for (; x < width; ++x) average_pixel<2>(rows, x, row + x * 3);
  }
}
#endif

void downsample_2(const std::uint8_t* bottom_up_rgba, image::Raster& out) {
#if defined(__x86_64__)
  static const bool ssse3 = __builtin_cpu_supports("ssse3");
  if (ssse3) return downsample_rows_2_ssse3(bottom_up_rgba, out);
#endif
  downsample_rows<2>(bottom_up_rgba, out);
}

}  // namespace

void downsample(const std::uint8_t* bottom_up_rgba, int width_px, int height_px, int factor,
                image::Raster& out) {
  if (factor < 1 || factor > 4)
    throw InputError("downsample: factor " + std::to_string(factor) + " is out of range (1..4)");
  out.resize(width_px, height_px);
  switch (factor) {
    case 1:
      downsample_rows<1>(bottom_up_rgba, out);
      break;
    case 2:
      downsample_2(bottom_up_rgba, out);
      break;
    case 3:
      downsample_rows<3>(bottom_up_rgba, out);
      break;
    default:
      downsample_rows<4>(bottom_up_rgba, out);
      break;
  }
}

}  // namespace vochart::render3d
