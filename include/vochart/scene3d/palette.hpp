#pragma once
// The S-52 colour tokens the space-time view uses, day palette (ECDIS.md, s52-palettes.json).
//
// A stop-gap of our own: the chart work (issue 3) brings the shared palette in
// include/vochart/chart/palette.hpp; when it lands, palette_colour() should forward to it and the
// table in src/scene3d/palette.cpp should go. Nothing else in scene3d holds a literal colour.

#include <string_view>

#include "vochart/scene3d/scene.hpp"

namespace vochart::scene3d {

/// The day colour of an S-52 token (`DEPDW`, `CHBLK`, `CHGRD`, `CHGRF`, `SHIPS`, `ARPAT`,
/// `DNGHL`, `NINFO`, `UINFG`, `SCLBR`) with the given alpha. Throws std::out_of_range for a
/// token outside that list (a programming error, not user input).
Rgba palette_colour(std::string_view token, float alpha = 1.0f);

/// The page behind the figure: white, so it prints (OURS; no S-52 token is a paper colour).
Rgba page_colour();

/// S-52 transparency level n (0..4) as alpha: 1 − 0.25·n.
constexpr float s52_alpha(int transparency_level) {
  return 1.0f - 0.25f * static_cast<float>(transparency_level);
}

}  // namespace vochart::scene3d
