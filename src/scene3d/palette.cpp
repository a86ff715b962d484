#include "vochart/scene3d/palette.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace vochart::scene3d {
namespace {

struct TokenColour {
  std::string_view token;
  unsigned rgb;
};

// Day values from /work/shared/spec/s52-palettes.json (IHO S-101 colour profile = S-52 PresLib
// Ed 6.0). Replace with the shared chart palette once include/vochart/chart/palette.hpp exists.
constexpr std::array<TokenColour, 10> kDayTokens{{
    {"DEPDW", 0xC9EDFF},  // deep water: the ground (sea)
    {"CHBLK", 0x000000},  // graticule, axes, text
    {"CHGRD", 0x4C5B63},  // dark grey: outlines, scale bar
    {"CHGRF", 0x768C97},  // light grey: grid, key-frame slices
    {"SHIPS", 0x000000},  // own ship
    {"ARPAT", 0x2DA879},  // tracked targets
    {"DNGHL", 0xEA5471},  // danger highlight: violations, static obstacle
    {"NINFO", 0xE38039},  // mariner's information (orange)
    {"UINFG", 0x52E83B},  // user-interface green
    {"SCLBR", 0xE38039},  // scale bar
}};

float channel(unsigned rgb, int shift) {
  return static_cast<float>((rgb >> shift) & 0xFFu) / 255.0f;
}

}  // namespace

Rgba palette_colour(std::string_view token, float alpha) {
  for (const auto& entry : kDayTokens) {
    if (entry.token == token) {
      return {channel(entry.rgb, 16), channel(entry.rgb, 8), channel(entry.rgb, 0), alpha};
    }
  }
  throw std::out_of_range("scene3d: no palette colour for S-52 token '" + std::string(token) + "'");
}

Rgba page_colour() { return {1.0f, 1.0f, 1.0f, 1.0f}; }

}  // namespace vochart::scene3d
