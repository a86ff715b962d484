#pragma once
// Colour palettes: the S-52 / S-101 colour tokens (data/s52-palettes.json: day, dusk, night), our
// print style (data/print-palette.json) and our figure tokens (data/figure-tokens.json: the plot
// paper and the collision cones), compiled into the binary. A chart names colours only
// by token; the backend resolves them with the palette chosen at render time.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace vochart::chart {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  bool operator==(const Rgb&) const = default;
};

/// "#RRGGBB" to Rgb; throws InputError on anything else.
Rgb parse_hex_colour(std::string_view hex);

class Palette {
 public:
  Palette(std::string name, std::map<std::string, Rgb, std::less<>> colours,
          std::map<std::string, double, std::less<>> fill_floors = {});
  const std::string& name() const { return name_; }
  /// The colour of a token; throws PreconditionError naming the token when the palette lacks it.
  Rgb colour(std::string_view token) const;
  bool has(std::string_view token) const;
  /// Every token, sorted.
  std::vector<std::string> tokens() const;
  /// The opacity a fill in `token` is drawn at: `requested`, raised to the palette's least for
  /// that token (a dim palette's tint on a black sea would otherwise not be seen).
  double fill_opacity(std::string_view token, double requested) const;

 private:
  std::string name_;
  std::map<std::string, Rgb, std::less<>> colours_;
  std::map<std::string, double, std::less<>> fill_floors_;
};

/// The palette of that name (`day`, `dusk`, `night`, `print`); throws InputError listing the
/// names when there is none.
const Palette& palette(std::string_view name);
/// Every palette name, in the order of the data files.
std::vector<std::string> palette_names();

}  // namespace vochart::chart
