#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "in_view.hpp"
#include "support/runs.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/units.hpp"
#include "vochart/scene3d/palette.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"

using namespace vochart;
using namespace vochart::scene3d;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

const chart::Palette& day() { return chart::palette("day"); }

std::size_t count_meshes(const Scene& scene, Role role) {
  return static_cast<std::size_t>(std::count_if(scene.meshes.begin(), scene.meshes.end(),
                                                [&](const Mesh& m) { return m.role == role; }));
}

const Mesh& cylinder_of(const Scene& scene, std::size_t target) {
  for (const auto& mesh : scene.meshes) {
    if (mesh.role == Role::SafetyCylinder && mesh.target == target) return mesh;
  }
  FAIL("no cylinder for target " << target);
  throw;  // unreachable
}

bool has_label(const Scene& scene, const std::string& prefix) {
  return std::any_of(scene.labels.begin(), scene.labels.end(),
                     [&](const Label& l) { return l.text.rfind(prefix, 0) == 0; });
}

bool same_rgb(const Rgba& a, const Rgba& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

// Horizontal spread of a mesh in NM: the larger of its east and north extents.
float horizontal_spread(const Mesh& mesh) {
  Eigen::AlignedBox3f box;
  for (const auto& p : mesh.positions) box.extend(p);
  return std::max(box.sizes().x(), box.sizes().y());
}

}  // namespace

TEST_CASE(
    "the scenario-2 scene has a track and a safety cylinder per target and a slice per later key "
    "frame",
    "[scene3d][counts]") {
  const SimResult result = test::paper_run(2);
  const Scene scene = build_spacetime_scene(result, {}, day());
  REQUIRE(result.scenario.targets.size() == 3);
  CHECK(count_meshes(scene, Role::TargetTrack) == 3);
  CHECK(count_meshes(scene, Role::SafetyCylinder) == 3);
  CHECK(count_meshes(scene, Role::OwnTrack) >= 1);
  CHECK(count_meshes(scene, Role::Ground) == 1);
  const auto later_frames =
      std::count_if(result.keyframes.begin(), result.keyframes.end(),
                    [&](const KeyFrame& k) { return k.t_s > 0.01 * result.instants.back().t_s; });
  CHECK(count_meshes(scene, Role::KeyFrameSlice) == static_cast<std::size_t>(later_frames));
  for (const auto& frame : result.keyframes)
    CHECK(has_label(scene, std::string("(") + frame.label + ")"));
  for (const char* text : {"OS", "TS1", "TS2", "ST", "E (NM)", "N (NM)", "t (min)", "1 NM"}) {
    INFO(text);
    CHECK(has_label(scene, text));
  }
  CHECK(scene.triangle_count() < 40000);
}

TEST_CASE(
    "the own track passes scenario 2 without a violation and enters the circle of a blinded "
    "head-on target",
    "[scene3d][violation]") {
  const Scene passing = build_spacetime_scene(test::paper_run(2), {}, day());
  CHECK(count_meshes(passing, Role::Violation) == 0);

  const SimResult collision = test::collision_run();
  REQUIRE(collision.outcomes.at(0).violated);
  const Scene colliding = build_spacetime_scene(collision, {}, day());
  REQUIRE(count_meshes(colliding, Role::Violation) >= 1);
  // The violation lies where the run was inside the circle: between the first and last instants
  // closer than R (the tube's radius aside).
  const SpacetimeScale scale = spacetime_scale(collision, {});
  double first_s = 1e9, last_s = -1e9;
  for (const auto& instant : collision.instants) {
    const double d =
        (instant.targets[0].position_m - Eigen::Vector2d(instant.own.x_m, instant.own.y_m)).norm();
    if (d < collision.scenario.targets[0].radius_m)
      first_s = std::min(first_s, instant.t_s), last_s = std::max(last_s, instant.t_s);
  }
  for (const auto& mesh : colliding.meshes) {
    if (mesh.role != Role::Violation) continue;
    CHECK(same_rgb(mesh.colour, spacetime_colours(day()).danger));
    for (const auto& p : mesh.positions) {
      CHECK(p.z() >= scale.height_of(first_s) - 0.05f);
      CHECK(p.z() <= scale.height_of(last_s) + 0.05f);
    }
  }
}

TEST_CASE("every colour of the scene is its palette's token for what it shows, in every palette",
          "[scene3d][colours]") {
  const SimResult result = test::paper_run(2);
  for (const std::string& name : chart::palette_names()) {
    INFO(name);
    const chart::Palette& palette = chart::palette(name);
    const auto token = [&](std::string_view t) {
      const chart::Rgb c = palette.colour(t);
      return Rgba{c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, 1.0f};
    };
    const Scene scene = build_spacetime_scene(result, {}, palette);
    CHECK(scene.background == token("UIBCK"));
    CHECK(scene.overlay_text == token("CHBLK"));
    for (const auto& mesh : scene.meshes) {
      if (mesh.role == Role::OwnTrack) CHECK(mesh.colour == token("SHIPS"));
      if (mesh.role == Role::Ground) CHECK(mesh.colour == token("DEPDW"));
      if (mesh.role == Role::SafetyCylinder) CHECK(mesh.translucent());
      if (mesh.role == Role::KeyFrameSlice) CHECK(same_rgb(mesh.colour, token("CHGRF")));
    }
    CHECK(same_rgb(cylinder_of(scene, 0).colour, token("ARPAT")));  // TS1 moves
    CHECK(same_rgb(cylinder_of(scene, 2).colour, token("DNGHL")));  // ST is static
    for (const auto& label : scene.labels) CHECK(label.colour == token("CHBLK"));
    REQUIRE_FALSE(scene.legend.empty());
    CHECK(same_rgb(scene.legend.front().colour, token("SHIPS")));
  }
}

TEST_CASE("each palette gives the 3D view its own colours", "[scene3d][colours]") {
  const SimResult result = test::paper_run(2);
  const auto colours_of = [&](const char* name) {
    const Scene scene = build_spacetime_scene(result, {}, chart::palette(name));
    std::vector<Rgba> all{scene.background};
    for (const auto& mesh : scene.meshes) all.push_back(mesh.colour);
    for (const auto& line : scene.lines) all.push_back(line.colour);
    for (const auto& label : scene.labels) all.push_back(label.colour);
    return all;
  };
  const std::vector<std::vector<Rgba>> by_palette{colours_of("day"), colours_of("dusk"),
                                                  colours_of("night"), colours_of("print")};
  for (std::size_t a = 0; a < by_palette.size(); ++a) {
    for (std::size_t b = a + 1; b < by_palette.size(); ++b) {
      INFO("palettes " << a << " and " << b);
      REQUIRE(by_palette[a].size() == by_palette[b].size());  // the same scene, recoloured
      CHECK(by_palette[a] != by_palette[b]);
    }
  }
  // Night is darker than day: the own track and the page.
  const SpacetimeColours day_colours = spacetime_colours(chart::palette("day"));
  const SpacetimeColours night_colours = spacetime_colours(chart::palette("night"));
  const auto lightness = [](const Rgba& c) { return c.r + c.g + c.b; };
  CHECK(lightness(night_colours.page) < lightness(day_colours.page));
  CHECK(lightness(night_colours.grid) < lightness(day_colours.grid));
}

TEST_CASE("every token the 3D view uses exists in every palette, each used once",
          "[scene3d][colours]") {
  const auto tokens = spacetime_tokens();
  CHECK(tokens.size() == sizeof(SpacetimeColours) / sizeof(Rgba));
  for (std::size_t i = 0; i < tokens.size(); ++i)
    for (std::size_t j = i + 1; j < tokens.size(); ++j) CHECK(tokens[i] != tokens[j]);
  for (const std::string& name : chart::palette_names()) {
    for (std::string_view token : tokens) {
      INFO(name << " " << token);
      CHECK(chart::palette(name).has(token));
    }
  }
  const chart::Palette partial("partial", {{"UIBCK", {1, 2, 3}}});
  CHECK_THROWS_WITH(spacetime_colours(partial), Contains("DEPDW"));
}

TEST_CASE("a static target's cylinder is upright and a moving target's is tilted",
          "[scene3d][geometry]") {
  const SimResult result = test::paper_run(2);
  const Scene scene = build_spacetime_scene(result, {}, day());
  const float diameter_nm = static_cast<float>(2.0 * m_to_nm(500.0));
  CHECK_THAT(horizontal_spread(cylinder_of(scene, 2)), WithinAbs(diameter_nm, 1e-3));  // ST
  CHECK(horizontal_spread(cylinder_of(scene, 0)) > diameter_nm + 1.0f);  // TS1 runs 2.5 NM
}

TEST_CASE("the scene spans the run's time and the ground holds every track", "[scene3d][bounds]") {
  const SimResult result = test::paper_run(2);
  const Scene scene = build_spacetime_scene(result, {}, day());
  const SpacetimeScale scale = spacetime_scale(result, {});
  CHECK(scene.bounds.min().z() <= 0.0f);  // the tubes' end caps reach a tube radius below
  CHECK(scene.bounds.min().z() > -0.05f);
  CHECK(scene.bounds.max().z() >= scale.height_of(result.instants.back().t_s));
  for (const auto& instant : result.instants) {
    CHECK(scene.bounds.contains(scale.point(instant.own.x_m, instant.own.y_m, instant.t_s)));
  }
  // Default exaggeration: the run is as tall as the wider side of the ground.
  const float ground_side = std::max(scene.bounds.sizes().x(), scene.bounds.sizes().y());
  CHECK_THAT(scale.height_of(result.instants.back().t_s),
             WithinAbs(ground_side, 0.05 * ground_side));
}

TEST_CASE("the default camera frames the whole scene inside the image", "[scene3d][camera]") {
  const Scene scene = build_spacetime_scene(test::paper_run(2), {}, day());
  test::check_scene_in_view(scene.camera, scene);
}

TEST_CASE("camera azimuth, elevation and time exaggeration follow the options",
          "[scene3d][camera]") {
  const SimResult result = test::paper_run(2);
  SpacetimeOptions options;
  options.azimuth_deg = 90.0;
  options.elevation_deg = 40.0;
  options.vertical_nm_per_min = 0.1;
  const Scene scene = build_spacetime_scene(result, options, day());
  CHECK_THAT(scene.camera.azimuth_deg, WithinAbs(90.0, 1e-4));
  CHECK_THAT(scene.camera.elevation_deg, WithinAbs(40.0, 1e-4));
  CHECK(scene.camera.eye().x() > scene.camera.target.x());  // east of the encounter
  CHECK_THAT(spacetime_scale(result, options).height_of(600.0), WithinAbs(1.0, 1e-6));
}

TEST_CASE("options out of range are refused with the value named", "[scene3d][options]") {
  const SimResult result = test::collision_run();
  SpacetimeOptions options;
  options.width_px = 0;
  CHECK_THROWS_WITH(build_spacetime_scene(result, options, day()), Contains("width_px = 0"));
  options = {};
  options.elevation_deg = 95.0;
  CHECK_THROWS_AS(build_spacetime_scene(result, options, day()), InputError);
  options = {};
  options.vertical_nm_per_min = -1.0;
  CHECK_THROWS_WITH(build_spacetime_scene(result, options, day()), Contains("vertical_nm_per_min"));
}

TEST_CASE("building the scene twice gives the same scene", "[scene3d][determinism]") {
  const SimResult result = test::collision_run();
  const Scene a = build_spacetime_scene(result, {}, day());
  const Scene b = build_spacetime_scene(result, {}, day());
  REQUIRE(a.meshes.size() == b.meshes.size());
  for (std::size_t i = 0; i < a.meshes.size(); ++i)
    CHECK(a.meshes[i].positions == b.meshes[i].positions);
  CHECK(a.labels.size() == b.labels.size());
}
