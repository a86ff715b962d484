#pragma once
// The raw palette rows generated from data/*.json at configure time (src/CMakeLists.txt).

#include <span>

namespace vochart::chart::detail {

struct PaletteRow {
  const char* palette;
  const char* token;
  const char* hex;  ///< "#RRGGBB", sRGB
};

std::span<const PaletteRow> palette_rows();

struct FillFloorRow {
  const char* palette;
  const char* token;
  double least_opacity;  ///< fills in this token are drawn at least this opaque
};

std::span<const FillFloorRow> fill_floor_rows();

}  // namespace vochart::chart::detail
