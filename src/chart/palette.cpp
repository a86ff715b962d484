#include "vochart/chart/palette.hpp"

#include <algorithm>
#include <charconv>

#include "palette_table.hpp"
#include "vochart/core/check.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::chart {

namespace {

struct Palettes {
  std::vector<std::string> names;
  std::vector<Palette> palettes;
};

// Built once from the generated table; the table is constant, so this is thread-safe after the
// first call (a function-local static).
const Palettes& all_palettes() {
  static const Palettes loaded = [] {
    std::vector<std::string> names;
    std::map<std::string, std::map<std::string, Rgb, std::less<>>> by_name;
    for (const detail::PaletteRow& row : detail::palette_rows()) {
      if (!by_name.contains(row.palette)) names.emplace_back(row.palette);
      by_name[row.palette][row.token] = parse_hex_colour(row.hex);
    }
    std::map<std::string, std::map<std::string, double, std::less<>>> floors;
    for (const detail::FillFloorRow& row : detail::fill_floor_rows())
      floors[row.palette][row.token] = row.least_opacity;
    Palettes p;
    p.names = names;
    for (const std::string& n : names) p.palettes.emplace_back(n, by_name[n], floors[n]);
    return p;
  }();
  return loaded;
}

}  // namespace

Rgb parse_hex_colour(std::string_view hex) {
  auto channel = [&](std::size_t at) {
    unsigned value = 0;
    const char* first = hex.data() + at;
    const auto [end, ec] = std::from_chars(first, first + 2, value, 16);
    if (ec != std::errc{} || end != first + 2)
      throw InputError("bad colour '" + std::string(hex) + "'");
    return static_cast<std::uint8_t>(value);
  };
  if (hex.size() != 7 || hex[0] != '#')
    throw InputError("bad colour '" + std::string(hex) + "', want #RRGGBB");
  return Rgb{channel(1), channel(3), channel(5)};
}

Palette::Palette(std::string name, std::map<std::string, Rgb, std::less<>> colours,
                 std::map<std::string, double, std::less<>> fill_floors)
    : name_(std::move(name)), colours_(std::move(colours)), fill_floors_(std::move(fill_floors)) {}

double Palette::fill_opacity(std::string_view token, double requested) const {
  const auto it = fill_floors_.find(token);
  return it == fill_floors_.end() ? requested : std::max(requested, it->second);
}

Rgb Palette::colour(std::string_view token) const {
  const auto it = colours_.find(token);
  VOCHART_CHECK(it != colours_.end(),
                "palette '" + name_ + "' has no token '" + std::string(token) + "'");
  return it->second;
}

bool Palette::has(std::string_view token) const { return colours_.contains(token); }

std::vector<std::string> Palette::tokens() const {
  std::vector<std::string> out;
  for (const auto& [token, rgb] : colours_) out.push_back(token);
  return out;
}

const Palette& palette(std::string_view name) {
  const Palettes& p = all_palettes();
  for (std::size_t i = 0; i < p.names.size(); ++i) {
    if (p.names[i] == name) return p.palettes[i];
  }
  std::string known;
  for (const std::string& n : p.names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown palette '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> palette_names() { return all_palettes().names; }

}  // namespace vochart::chart
