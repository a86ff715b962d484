// Headless renders through OSMesa (llvmpipe in CI), checked by their pixels. Absent from a build
// without OSMesa, whose behaviour unavailable_test.cpp checks instead.
#include "vochart/render3d/gl_context.hpp"

#if VOCHART_HAS_OSMESA

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "support/png_decode.hpp"
#include "support/runs.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/render3d/renderer.hpp"
#include "vochart/render3d/spacetime.hpp"

using namespace vochart;
using namespace vochart::render3d;

namespace {

struct Rgb {
  int r, g, b;
};

Rgb pixel(const image::Raster& image, int x, int y) {
  const image::Pixel p =
      image.at(std::clamp(x, 0, image.width_px - 1), std::clamp(y, 0, image.height_px - 1));
  return {p[0], p[1], p[2]};
}

const chart::Palette& day() { return chart::palette("day"); }

// The danger colour DNGHL (#EA5471) as lighting leaves it on an opaque tube: strong red, little
// green. The translucent static cylinder (DNGHL at 25 % over the sea) stays far paler.
bool is_danger(const Rgb& c) { return c.r > 150 && c.g < 120 && c.b < 150 && c.r - c.g > 80; }
bool is_own_ship(const Rgb& c) { return c.r < 70 && c.g < 70 && c.b < 70; }  // SHIPS black, lit

template <typename Predicate>
bool any_near(const image::Raster& image, const Eigen::Vector2f& at, int radius_px,
              Predicate predicate) {
  for (int dy = -radius_px; dy <= radius_px; ++dy) {
    for (int dx = -radius_px; dx <= radius_px; ++dx) {
      if (predicate(pixel(image, static_cast<int>(at.x()) + dx, static_cast<int>(at.y()) + dy)))
        return true;
    }
  }
  return false;
}

// Where instant k of the own track lands on the figure.
Eigen::Vector2f own_on_screen(const SimResult& result, const scene3d::Scene& scene, std::size_t k) {
  const auto scale = scene3d::spacetime_scale(result, {});
  const auto& own = result.instants[k].own;
  return scene3d::project(scene.camera, scene.width_px, scene.height_px,
                          scale.point(own.x_m, own.y_m, result.instants[k].t_s))
      .px;
}

}  // namespace

TEST_CASE("this build has the OSMesa context", "[render3d][gl]") {
  STATIC_REQUIRE(kHasOsmesa);
  CHECK(is_available());
  const auto context = create_offscreen_context(64, 48);
  CHECK(context->width_px() == 64);
  CHECK_FALSE(context->renderer_name().empty());
}

TEST_CASE(
    "a headless render shows the page at its corners and the own track in the own-ship colour",
    "[render3d][gl][pixels]") {
  const SimResult result = test::paper_run(2);
  const scene3d::Scene scene = scene3d::build_spacetime_scene(result, {}, day());
  const image::Raster image = render_spacetime_image(result, {}, day());
  REQUIRE(image.width_px == 1600);
  REQUIRE(image.height_px == 1200);
  const chart::Rgb page = day().colour("UIBCK");
  for (const auto& [x, y] : {std::pair{0, 0}, {1599, 0}, {0, 1199}, {1599, 1199}}) {
    const Rgb c = pixel(image, x, y);
    INFO("corner " << x << "," << y);
    CHECK(c.r == page.r);
    CHECK(c.g == page.g);
    CHECK(c.b == page.b);
  }
  // Sample the track away from its ends (labels) and key frames (slice rings around it).
  int dark = 0, samples = 0;
  for (double f : {0.15, 0.3, 0.45, 0.6, 0.7, 0.85}) {
    const auto k = static_cast<std::size_t>(f * static_cast<double>(result.instants.size() - 1));
    ++samples;
    if (any_near(image, own_on_screen(result, scene, k), 2, is_own_ship)) ++dark;
  }
  CHECK(dark == samples);
}

TEST_CASE("a run made to collide shows its violation in the danger colour",
          "[render3d][gl][pixels]") {
  const SimResult result = test::collision_run();
  REQUIRE(result.outcomes.at(0).violated);
  const scene3d::Scene scene = scene3d::build_spacetime_scene(result, {}, day());
  const image::Raster image = render_spacetime_image(result, {}, day());
  // The instant of closest approach lies inside the circle.
  const std::size_t k = result.instant_at(result.outcomes[0].t_min_distance_s);
  CHECK(any_near(image, own_on_screen(result, scene, k), 2, is_danger));
  // Early on the track is still outside: own-ship colour there.
  CHECK(any_near(image, own_on_screen(result, scene, result.instants.size() / 8), 2, is_own_ship));
}

TEST_CASE("the kept context draws a run after another as a fresh context draws it",
          "[render3d][gl][stability]") {
  const SimResult first = test::collision_run();
  const SimResult& other = test::paper_run(2);
  scene3d::SpacetimeOptions options;
  options.width_px = 640;
  options.height_px = 480;
  render_spacetime_image(first, options, day());
  render_spacetime_image(other, options, chart::palette("night"));
  const image::Raster again = render_spacetime_image(first, options, day());
  OffscreenRenderer fresh(options.width_px, options.height_px, options.supersample);
  const image::Raster expected =
      fresh.render(scene3d::build_spacetime_scene(first, options, day()));
  REQUIRE(again.rgb.size() == expected.rgb.size());
  int worst = 0;
  for (std::size_t i = 0; i < again.rgb.size(); ++i)
    worst = std::max(worst, std::abs(int{again.rgb[i]} - int{expected.rgb[i]}));
  CHECK(worst <= 8);
}

TEST_CASE("the same run renders the same pixels every time", "[render3d][gl][stability]") {
  const SimResult result = test::collision_run();
  scene3d::SpacetimeOptions options;
  options.width_px = 640;
  options.height_px = 480;
  const image::Raster first = render_spacetime_image(result, options, day());
  const image::Raster second = render_spacetime_image(result, options, day());
  REQUIRE(first.rgb.size() == second.rgb.size());
  int worst = 0;
  double total = 0.0;
  for (std::size_t i = 0; i < first.rgb.size(); ++i) {
    const int d = std::abs(int{first.rgb[i]} - int{second.rgb[i]});
    worst = std::max(worst, d);
    total += d;
  }
  CHECK(worst <= 8);
  CHECK(total / static_cast<double>(first.rgb.size()) < 0.05);
}

TEST_CASE("scenario 2 becomes a PNG of the chosen size that decodes to the rendered pixels",
          "[render3d][gl][png]") {
  const SimResult result = test::paper_run(2);
  scene3d::SpacetimeOptions options;
  options.width_px = 800;
  options.height_px = 600;
  options.supersample = 1;
  const image::Raster pixels = render_spacetime_image(result, options, day());
  for (image::PngCompression c : {image::PngCompression::Fast, image::PngCompression::Max}) {
    const test::DecodedPng decoded =
        test::decode_png(render_spacetime_png(result, options, day(), c));
    CHECK(decoded.width_px == 800);
    CHECK(decoded.height_px == 600);
    CHECK(decoded.channels == 3);
    // llvmpipe may differ by a rounding between two frames (see the stability test).
    REQUIRE(decoded.pixels.size() == pixels.rgb.size());
    int worst = 0;
    for (std::size_t i = 0; i < pixels.rgb.size(); ++i)
      worst = std::max(worst, std::abs(int{decoded.pixels[i]} - int{pixels.rgb[i]}));
    CHECK(worst <= 8);
  }
}

TEST_CASE("the chosen palette colours the rendered page and sea", "[render3d][gl][palette]") {
  const SimResult result = test::collision_run();
  scene3d::SpacetimeOptions options;
  options.width_px = 320;
  options.height_px = 240;
  for (const char* name : {"day", "dusk", "night", "print"}) {
    INFO(name);
    const chart::Palette& palette = chart::palette(name);
    const image::Raster image = render_spacetime_image(result, options, palette);
    const chart::Rgb page = palette.colour("UIBCK");
    const Rgb corner = pixel(image, 0, image.height_px - 1);
    CHECK(std::abs(corner.r - page.r) <= 1);
    CHECK(std::abs(corner.g - page.g) <= 1);
    CHECK(std::abs(corner.b - page.b) <= 1);
  }
}

TEST_CASE("a top-down view (elevation 90) renders the scene, and differently from an oblique one",
          "[render3d][gl][elevation]") {
  const SimResult& result = test::paper_run(2);
  scene3d::SpacetimeOptions options;
  options.width_px = 480;
  options.height_px = 360;
  options.elevation_deg = 90.0;
  const image::Raster top = render_spacetime_image(result, options, day());
  options.elevation_deg = 30.0;
  const image::Raster oblique = render_spacetime_image(result, options, day());
  REQUIRE(top.rgb.size() == oblique.rgb.size());
  // Non-empty: a good share of the image is not the page, and the own ship's track is there.
  const chart::Rgb page = day().colour("UIBCK");
  std::size_t drawn = 0, differ = 0;
  for (int y = 0; y < top.height_px; ++y) {
    for (int x = 0; x < top.width_px; ++x) {
      const Rgb c = pixel(top, x, y);
      drawn += c.r != page.r || c.g != page.g || c.b != page.b;
      const Rgb o = pixel(oblique, x, y);
      differ += c.r != o.r || c.g != o.g || c.b != o.b;
    }
  }
  const std::size_t total = static_cast<std::size_t>(top.width_px * top.height_px);
  CHECK(drawn > total / 6);
  CHECK(differ > total / 10);
  // Looking down, the own ship's start lies under its end: both are on the screen and the track
  // between them is drawn in the own-ship colour.
  options.elevation_deg = 90.0;
  const scene3d::Scene scene = scene3d::build_spacetime_scene(result, options, day());
  const auto scale = scene3d::spacetime_scale(result, options);
  const auto& own = result.instants[result.instants.size() / 3].own;
  const Eigen::Vector2f at =
      scene3d::project(
          scene.camera, scene.width_px, scene.height_px,
          scale.point(own.x_m, own.y_m, result.instants[result.instants.size() / 3].t_s))
          .px;
  // Seen through the cylinders above it, the black tube darkens to no more than 100 a channel;
  // page, sea and every translucent surface over the sea stay far lighter.
  CHECK(any_near(top, at, 2, [](const Rgb& c) { return std::max({c.r, c.g, c.b}) < 100; }));
}

TEST_CASE("a renderer refuses a scene of another size", "[render3d][gl]") {
  const scene3d::Scene scene = scene3d::build_spacetime_scene(test::collision_run(), {}, day());
  OffscreenRenderer renderer(320, 240, 1);
  CHECK_THROWS_AS(renderer.render(scene), InputError);
}

#endif  // VOCHART_HAS_OSMESA
