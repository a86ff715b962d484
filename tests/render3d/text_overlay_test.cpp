// The Cairo text layer of the space-time view: lettering (the decimal point that a stroke font
// lost), blending over the GL frame, and label placement on every shipped scenario and on
// generated encounters. None of it needs GL.
#include "vochart/render3d/text_overlay.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "support/shipped_scenarios.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"

using namespace vochart;
using namespace vochart::render3d;
using Catch::Matchers::WithinAbs;

namespace {

// A scene with one label whose anchor lands at the image centre (the camera's target).
scene3d::Scene one_label(const std::string& text, float cap_height_px) {
  scene3d::Scene scene;
  scene.width_px = 400;
  scene.height_px = 200;
  scene.background = {1.0f, 1.0f, 1.0f, 1.0f};
  scene3d::Label label;
  label.anchor = scene.camera.target;
  label.text = text;
  label.colour = {0.0f, 0.0f, 0.0f, 1.0f};
  label.cap_height_px = cap_height_px;
  label.h_align = scene3d::HAlign::Left;
  scene.labels.push_back(label);
  return scene;
}

// Columns [x0, x1) of rows [y0, y1) hold a pixel mostly of the black text (not of its white
// halo): opaque and dark.
bool inked(const OverlayRaster& overlay, float x0, float x1, float y0, float y1) {
  for (int y = static_cast<int>(y0); y < static_cast<int>(y1); ++y) {
    for (int x = static_cast<int>(x0); x < static_cast<int>(x1); ++x) {
      const std::uint32_t word = overlay.argb[static_cast<std::size_t>(y * overlay.width_px + x)];
      const float red = static_cast<float>((word >> 16) & 0xFFu) / 255.0f;
      if (overlay.alpha_at(x, y) > 0.9f && red < 0.5f) return true;
    }
  }
  return false;
}

}  // namespace

TEST_CASE("the label 32.0 min has its decimal point between the 2 and the 0, on the baseline",
          "[render3d][text]") {
  const float cap = 20.0f;
  const scene3d::Scene scene = one_label("32.0 min", cap);
  const LabelBox box = label_box(scene, scene.labels.front());
  REQUIRE(box.visible);
  const OverlayRaster overlay = draw_overlay(scene);
  const float dot_from = box.x0_px + text_width_px("32", cap);
  const float dot_to = box.x0_px + text_width_px("32.", cap);
  REQUIRE(dot_to - dot_from > 0.2f * cap);  // the point has an advance of its own
  // Ink in the point's cell at the baseline; none above it (a point, not a stroke).
  CHECK(inked(overlay, dot_from, dot_to, box.y1_px - 0.25f * cap, box.y1_px + 1.0f));
  CHECK_FALSE(inked(overlay, dot_from + 1.0f, dot_to - 1.0f, box.y0_px, box.y1_px - 0.45f * cap));
  // The same text without the point is narrower by the point's advance.
  CHECK_THAT(text_width_px("32.0", cap) - text_width_px("320", cap),
             WithinAbs(dot_to - dot_from, 0.01));
}

TEST_CASE("text widths grow with the cap height in proportion", "[render3d][text]") {
  const float small = text_width_px("(c)  12.3 min", 10.0f);
  CHECK(small > 0.0f);
  CHECK_THAT(text_width_px("(c)  12.3 min", 30.0f), WithinAbs(3.0f * small, 0.01f * small));
}

TEST_CASE(
    "the overlay blends over the frame: text in its colour, a halo of the page around it, "
    "the rest untouched",
    "[render3d][text]") {
  scene3d::Scene scene = one_label("CPA 553 m", 24.0f);
  scene.labels.front().colour = {1.0f, 0.0f, 0.0f, 1.0f};
  scene.background = {0.0f, 0.0f, 1.0f, 1.0f};
  const OverlayRaster overlay = draw_overlay(scene);
  image::Raster frame;
  frame.resize(scene.width_px, scene.height_px);
  frame.fill({0, 200, 0});
  composite(overlay, frame);
  int red = 0, blue = 0;
  for (int y = 0; y < frame.height_px; ++y) {
    for (int x = 0; x < frame.width_px; ++x) {
      const image::Pixel p = frame.at(x, y);
      const float a = overlay.alpha_at(x, y);
      if (a == 0.0f) {
        REQUIRE(p == image::Pixel{0, 200, 0});
      } else if (a == 1.0f) {
        CHECK(p[1] == 0);  // fully covered: nothing of the frame shows through
        red += p == image::Pixel{255, 0, 0};
        blue += p == image::Pixel{0, 0, 255};
      }
    }
  }
  CHECK(red > 50);
  CHECK(blue > 50);
  image::Raster wrong;
  wrong.resize(10, 10);
  CHECK_THROWS(composite(overlay, wrong));
}

TEST_CASE(
    "every label of every shipped scenario and generated encounter lands inside the image, "
    "at any elevation",
    "[render3d][text][placement]") {
  std::vector<SimResult> runs;
  for (const auto& file : test::shipped_scenario_files())
    runs.push_back(simulate(io::load_scenario_file(file.string())));
  for (const auto& g : test::generated_encounters({1, 1})) runs.push_back(simulate(g.scenario));
  for (const SimResult& r : runs) {
    for (double elevation : {24.0, 30.0, 60.0, 90.0}) {
      INFO(r.scenario.name << " at elevation " << elevation);
      scene3d::SpacetimeOptions options;
      options.elevation_deg = elevation;
      const scene3d::Scene scene =
          scene3d::build_spacetime_scene(r, options, chart::palette("day"));
      for (const auto& label : scene.labels) {
        INFO(label.text);
        const LabelBox box = label_box(scene, label);
        CHECK(box.visible);
        CHECK(box.x0_px >= 0.0f);
        CHECK(box.x1_px <= static_cast<float>(scene.width_px));
        CHECK(box.y0_px >= 0.0f);
        CHECK(box.y1_px <= static_cast<float>(scene.height_px));
      }
    }
  }
}
