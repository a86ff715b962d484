// The 3D space-time view through the program: the palette reaches it from `render` and
// `report`, and a bad camera elevation gets one error line. In a build without OSMesa the
// command says so instead (checked here too).
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "support/cli_run.hpp"
#include "support/paths.hpp"
#include "support/png_decode.hpp"

namespace fs = std::filesystem;
using namespace vochart::test;

namespace {

constexpr const char* kUnavailable =
    "vochart: error: the 3D space-time view is unavailable: vochart was built without OSMesa\n";

// A palette's colour of a token, read from the palette files the build embeds.
std::array<int, 3> token_colour(const std::string& palette, const std::string& token) {
  for (const char* file : {"s52-palettes.json", "print-palette.json"}) {
    const auto json =
        nlohmann::json::parse(slurp(fs::path(vochart::test::source_dir()) / "data" / file));
    if (!json["palettes"].contains(palette)) continue;
    const std::string hex = json["palettes"][palette][token];
    return {std::stoi(hex.substr(1, 2), nullptr, 16), std::stoi(hex.substr(3, 2), nullptr, 16),
            std::stoi(hex.substr(5, 2), nullptr, 16)};
  }
  FAIL("no palette " << palette);
  return {};
}

std::array<int, 3> corner_of(const fs::path& png) {
  const DecodedPng image = decode_png(slurp(png));
  REQUIRE(image.width_px > 0);
  return {image.pixels[0], image.pixels[1], image.pixels[2]};
}

}  // namespace

TEST_CASE("render --spacetime draws the 3D view in the palette --palette names",
          "[cli][spacetime]") {
  const fs::path dir = fresh_dir("spacetime-palette");
  for (const char* palette : {"night", "print"}) {
    INFO(palette);
    const Run r = run_vochart("render " + scenario_path("tian2015-scenario1.yaml") +
                                  " --spacetime --spacetime-size 200x150 --format svg -o out " +
                                  "--palette " + palette,
                              dir);
    if (r.err == kUnavailable) return;  // a build without OSMesa: said, and nothing else
    REQUIRE(r.exit_code == 0);
    CHECK(corner_of(dir / "out/tian2015-scenario1/spacetime.png") ==
          token_colour(palette, "UIBCK"));
  }
  fs::remove_all(dir);
}

TEST_CASE("report --palette colours the report's 3D view too", "[cli][spacetime][report]") {
  const fs::path dir = fresh_dir("spacetime-report-palette");
  const Run r = run_vochart(
      "report " + scenario_path("tian2015-scenario1.yaml") + " -o out --palette night", dir);
  REQUIRE(r.exit_code == 0);
  const fs::path png = dir / "out/tian2015-scenario1/spacetime.png";
  if (fs::exists(png)) CHECK(corner_of(png) == token_colour("night", "UIBCK"));
  fs::remove_all(dir);
}

TEST_CASE(
    "render --elevation takes above 0 up to 90 (90: straight down), refuses the rest in one line",
    "[cli][spacetime][errors]") {
  const fs::path dir = fresh_dir("spacetime-elevation");
  const std::string base = "render " + scenario_path("tian2015-scenario1.yaml") +
                           " --spacetime --spacetime-size 160x120 --format svg ";
  const Run top = run_vochart(base + "-o out --elevation 90", dir);
  if (top.err == kUnavailable) return;
  CHECK(top.exit_code == 0);
  CHECK(top.err.empty());
  CHECK(fs::is_regular_file(dir / "out/tian2015-scenario1/spacetime.png"));
  for (const char* bad : {"95", "0", "-10"}) {
    INFO(bad);
    const Run r = run_vochart(base + "--elevation " + bad + " -o refused", dir);
    CHECK(r.exit_code == 2);
    CHECK(r.err == std::string("vochart: error: space-time view: elevation_deg = ") + bad +
                       " is out of range (above 0, at most 90)\n");
    CHECK_FALSE(fs::exists(dir / "refused"));
  }
  fs::remove_all(dir);
}

TEST_CASE("only a command that draws the 3D view loads the GL library", "[cli][spacetime]") {
  const fs::path dir = fresh_dir("spacetime-lazy-gl");
  // The dynamic loader's own record of the libraries a process opens.
  const auto libraries_opened = [&](const std::string& args) {
    const std::string cmd = "cd '" + dir.string() + "' && LD_DEBUG=files '" + binary() + "' " +
                            args + " >/dev/null 2>'" + (dir / "loader.txt").string() + "'";
    const int status = std::system(cmd.c_str());
    INFO(args);
    CHECK(WIFEXITED(status));
    return slurp(dir / "loader.txt");
  };
  const std::string scenario = scenario_path("tian2015-scenario1.yaml");
  const std::string validate = libraries_opened("validate " + scenario);
  REQUIRE(validate.find("libcairo") != std::string::npos);  // the record lists what is linked
  CHECK(validate.find("libOSMesa") == std::string::npos);
  CHECK(libraries_opened("render " + scenario + " --format svg -o out").find("libOSMesa") ==
        std::string::npos);
  const std::string spacetime = libraries_opened(
      "render " + scenario + " --spacetime --spacetime-size 200x150 --format svg -o out");
  if (spacetime.find("without OSMesa") != std::string::npos) return;  // a build without GL
  CHECK(spacetime.find("libOSMesa") != std::string::npos);
  fs::remove_all(dir);
}
