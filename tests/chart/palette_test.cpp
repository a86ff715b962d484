#include "vochart/chart/palette.hpp"

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "support/display_list.hpp"
#include "support/paths.hpp"
#include "support/runs.hpp"
#include "vochart/chart/composite.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/chart/plots.hpp"
#include "vochart/core/errors.hpp"

using namespace vochart;
using namespace vochart::chart;

namespace {

nlohmann::json read_json(const std::string& relative) {
  std::ifstream in(std::string(vochart::test::source_dir()) + "/" + relative);
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("every palette token of the data files is present, with its colour, in every palette",
          "[chart][palette]") {
  std::set<std::string> tokens;
  std::map<std::string, std::map<std::string, std::string>> colours;
  for (const char* file :
       {"data/s52-palettes.json", "data/print-palette.json", "data/figure-tokens.json"}) {
    const nlohmann::json data = read_json(file);
    for (const auto& palette_entry : data.at("palettes").items()) {
      for (const auto& token_entry : palette_entry.value().items()) {
        tokens.insert(token_entry.key());
        colours[palette_entry.key()][token_entry.key()] = token_entry.value().get<std::string>();
      }
    }
  }
  REQUIRE(tokens.size() == 67 + 3);  // the S-52 colour profile's and PAPER, CONEC, CONED
  const std::vector<std::string> names = palette_names();
  REQUIRE(std::set<std::string>(names.begin(), names.end()) ==
          std::set<std::string>{"day", "dusk", "night", "print"});
  for (const std::string& name : names) {
    const Palette& p = palette(name);
    for (const std::string& token : tokens) {
      INFO(name << " " << token);
      REQUIRE(p.has(token));
      CHECK(p.colour(token) == parse_hex_colour(colours.at(name).at(token)));
    }
    CHECK(p.tokens().size() == tokens.size());
  }
}

TEST_CASE("the S-52 palettes keep the IHO colour profile's values quoted in the conventions",
          "[chart][palette]") {
  // The sample table of docs/chart-conventions.md ("The palette files").
  const std::map<std::string, std::array<const char*, 3>> sample{
      {"DEPDW", {"#C9EDFF", "#000000", "#000000"}}, {"SHIPS", {"#000000", "#8CA6B3", "#364147"}},
      {"ARPAT", {"#2DA879", "#21825C", "#052A1B"}}, {"DNGHL", {"#EA5471", "#9B3549", "#390E16"}},
      {"NINFO", {"#E38039", "#86491E", "#301705"}}, {"UINFG", {"#52E83B", "#2F8E20", "#0C3406"}}};
  const nlohmann::json data = read_json("data/s52-palettes.json");
  CHECK_THAT(data.at("source").get<std::string>(), Catch::Contains("IHO S-101"));
  const std::array<const char*, 3> names{"day", "dusk", "night"};
  for (std::size_t p = 0; p < names.size(); ++p) {
    CHECK(data.at("palettes").at(names[p]).size() == 67);
    for (const auto& [token, colours] : sample) {
      INFO(names[p] << " " << token);
      CHECK(data.at("palettes").at(names[p]).at(token).get<std::string>() == colours[p]);
      CHECK(palette(names[p]).colour(token) == parse_hex_colour(colours[p]));
    }
  }
}

TEST_CASE("every token the style and the built figures use exists in every palette",
          "[chart][palette]") {
  const SimResult& run = test::paper_run(2);
  std::set<std::string> used;
  for (const std::string& t : ChartStyle{}.tokens()) used.insert(t);
  std::vector<DisplayList> lists{build_keyframe(run, run.keyframes.at(1)),
                                 build_composite(run, run.keyframes, figure_preset("double"))};
  for (PlotKind kind : all_plot_kinds())
    lists.push_back(build_plot(run, kind, figure_preset("single"), run.keyframes));
  for (const DisplayList& list : lists) {
    used.insert(list.background_token);
    for (const Item& item : list.items) {
      for (const std::string& t : tokens_of(item)) used.insert(t);
    }
  }
  for (const std::string& name : palette_names()) {
    for (const std::string& token : used) {
      INFO(name << " " << token);
      CHECK(palette(name).has(token));
    }
  }
}

TEST_CASE("an unknown palette is an input error naming the known ones", "[chart][palette]") {
  CHECK_THROWS_WITH(palette("sepia"), Catch::Contains("sepia") && Catch::Contains("night"));
  CHECK_THROWS_AS(parse_hex_colour("#12345"), InputError);
}

TEST_CASE("the print palette keeps danger, admissible and targets apart in greyscale",
          "[chart][palette]") {
  auto lightness = [](Rgb c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; };
  const Palette& p = palette("print");
  const double paper = lightness(p.colour("DEPDW"));
  const double danger = lightness(p.colour("DNGHL"));
  const double admissible = lightness(p.colour("UINFG"));
  const double target = lightness(p.colour("ARPAT"));
  CHECK(std::abs(danger - admissible) > 40.0);
  CHECK(std::abs(target - admissible) > 40.0);
  CHECK(paper - std::max({danger, admissible, target}) > 40.0);
}

namespace {

// WCAG 2.x relative luminance and contrast ratio of two sRGB colours.
double relative_luminance(Rgb c) {
  auto lin = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}
double contrast_ratio(Rgb a, Rgb b) {
  const double la = relative_luminance(a), lb = relative_luminance(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}
Rgb over(Rgb top, double alpha, Rgb under) {
  auto mix = [&](std::uint8_t t, std::uint8_t u) {
    return static_cast<std::uint8_t>(std::lround(alpha * t + (1.0 - alpha) * u));
  };
  return {mix(top.r, under.r), mix(top.g, under.g), mix(top.b, under.b)};
}

}  // namespace

TEST_CASE("the contrast ratio is WCAG's: 21 for black on white, 1 for equal colours",
          "[chart][palette]") {
  CHECK_THAT(contrast_ratio({0, 0, 0}, {255, 255, 255}), Catch::Matchers::WithinAbs(21.0, 1e-9));
  CHECK_THAT(contrast_ratio({118, 140, 151}, {118, 140, 151}), Catch::Matchers::WithinAbs(1.0, 0));
  // WCAG's example: #777777 on white is about 4.48.
  CHECK_THAT(contrast_ratio({0x77, 0x77, 0x77}, {255, 255, 255}),
             Catch::Matchers::WithinAbs(4.48, 0.01));
}

TEST_CASE("collision cones keep a contrast against the sea in every palette, as drawn",
          "[chart][palette]") {
  // The thresholds of docs/chart-conventions.md "Figure tokens": fills at least 1.2:1 (the day
  // palette's clear-cone tint); outlines 2.5:1, but at most two thirds of the best any colour of
  // the palette reaches on its sea (the S-52 night palette keeps every colour under 2.0:1).
  const SimResult& run = test::paper_run(1);
  for (const std::string& name : palette_names()) {
    const Palette& p = palette(name);
    const Rgb sea = p.colour("DEPDW");
    double best = 1.0;
    for (const std::string& token : p.tokens())
      best = std::max(best, contrast_ratio(p.colour(token), sea));
    const double outline_threshold = std::min(2.5, best * 2.0 / 3.0);
    int fills = 0, outlines = 0;
    for (const KeyFrame& f : run.keyframes) {
      const DisplayList frame = build_keyframe(run, f);
      for (const Item& item : frame.items) {
        const bool cone = item.role.starts_with("cone:");
        const bool edge = item.role.starts_with("cone-edge:");
        if (!cone && !edge) continue;
        const auto& path = std::get<Path>(item.shape);
        INFO(name << " frame " << f.label << " " << item.role);
        // A cone the decision ignored is an outline only (docs/chart-conventions.md): an edge.
        if (cone && path.fill) {
          const Rgb drawn = over(p.colour(path.fill->token),
                                 p.fill_opacity(path.fill->token, path.fill->opacity), sea);
          CHECK(contrast_ratio(drawn, sea) >= 1.2);
          ++fills;
        } else {
          REQUIRE(path.stroke);
          CHECK(contrast_ratio(over(p.colour(path.stroke->token), path.stroke->opacity, sea),
                               sea) >= outline_threshold);
          ++outlines;
        }
      }
    }
    CHECK(fills >= 4);
    CHECK(outlines >= 8);
  }
}

TEST_CASE("cone colours are S-52 colours of their palette, plot paper is white by day",
          "[chart][palette]") {
  for (const char* name : {"day", "dusk", "night"}) {
    const Palette& p = palette(name);
    for (const char* figure_token : {"CONEC", "CONED"}) {
      bool found = false;
      for (const std::string& token : p.tokens()) {
        found = found || (token != "CONEC" && token != "CONED" && token != "PAPER" &&
                          p.colour(token) == p.colour(figure_token));
      }
      INFO(name << " " << figure_token);
      CHECK(found);
    }
  }
  CHECK(palette("day").colour("PAPER") == Rgb{255, 255, 255});
  CHECK(palette("print").colour("PAPER") == Rgb{255, 255, 255});
  CHECK(palette("night").colour("PAPER") == palette("night").colour("UIBCK"));
  // At night a 25 % tint cannot be seen on the black sea: the palette raises the cone fills.
  CHECK(palette("night").fill_opacity("CONEC", 0.25) > 0.25);
  CHECK(palette("day").fill_opacity("CONEC", 0.25) == 0.25);
}
