// Depth cues, merged key-frame slices and the camera's range, on the paper's runs and on
// generated encounters of every type.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "in_view.hpp"
#include "spacetime_parts.hpp"
#include "support/generated_encounters.hpp"
#include "support/runs.hpp"
#include "vochart/chart/palette.hpp"
#include "vochart/chart/text_metrics.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/time_text.hpp"
#include "vochart/core/units.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"

using namespace vochart;
using namespace vochart::scene3d;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

const chart::Palette& day() { return chart::palette("day"); }

std::vector<const Polyline*> lines_of(const Scene& scene, Role role) {
  std::vector<const Polyline*> out;
  for (const auto& line : scene.lines)
    if (line.role == role) out.push_back(&line);
  return out;
}

std::size_t slices(const Scene& scene) {
  return static_cast<std::size_t>(
      std::count_if(scene.meshes.begin(), scene.meshes.end(),
                    [](const Mesh& m) { return m.role == Role::KeyFrameSlice; }));
}

std::vector<const Label*> key_frame_labels(const Scene& scene) {
  std::vector<const Label*> out;
  for (const auto& label : scene.labels)
    if (label.text.rfind("(", 0) == 0 && label.text.ends_with(" s")) out.push_back(&label);
  return out;
}

const std::vector<SimResult>& generated_runs() {
  static const std::vector<SimResult> runs = [] {
    std::vector<SimResult> out;
    for (const auto& g : test::generated_encounters({1, 2})) out.push_back(simulate(g.scenario));
    return out;
  }();
  return runs;
}

// The smallest distance between own ship and target j over the recorded instants.
double sampled_min_distance_m(const SimResult& r, std::size_t j) {
  double best = std::numeric_limits<double>::max();
  for (const auto& instant : r.instants) {
    const Eigen::Vector2d own(instant.own.x_m, instant.own.y_m);
    best = std::min(best, (instant.targets[j].position_m - own).norm());
  }
  return best;
}

}  // namespace

TEST_CASE("two key frames at one time share one slice and one label naming both",
          "[scene3d][keyframes]") {
  SimResult result = test::paper_run(2);
  REQUIRE(result.keyframes.size() == 4);
  const std::size_t before = slices(build_spacetime_scene(result, {}, day()));
  result.keyframes[2].t_s = result.keyframes[1].t_s;
  result.keyframes[2].instant = result.keyframes[1].instant;
  const Scene scene = build_spacetime_scene(result, {}, day());
  CHECK(slices(scene) == before - 1);
  const auto labels = key_frame_labels(scene);
  REQUIRE(labels.size() == 3);
  CHECK(labels[1]->text == "(b, c)  " + compact_time_text(result.keyframes[1].t_s));
}

TEST_CASE("key frames closer than the merge distance share a slice whose label spans their times",
          "[scene3d][keyframes]") {
  SimResult result = test::paper_run(2);
  const double merge_s = kKeyFrameMergeFraction * result.instants.back().t_s;
  REQUIRE(merge_s > 6.0);  // wide enough that a 6 s difference fits inside it
  result.keyframes[2].t_s = result.keyframes[1].t_s + 6.0;
  result.keyframes[2].instant = result.instant_at(result.keyframes[2].t_s);
  const Scene scene = build_spacetime_scene(result, {}, day());
  const auto labels = key_frame_labels(scene);
  REQUIRE(labels.size() == 3);
  CHECK_THAT(labels[1]->text, Contains("(b, c)"));
  CHECK_THAT(labels[1]->text, Contains(compact_time_text(result.keyframes[1].t_s) + "\u2013" +
                                       compact_time_text(result.keyframes[2].t_s)));
}

TEST_CASE("in every generated encounter each slice stands for key frames of one time",
          "[scene3d][keyframes][generated]") {
  for (const SimResult& r : generated_runs()) {
    INFO(r.scenario.name);
    const Scene scene = build_spacetime_scene(r, {}, day());
    // Every frame's letter appears in exactly one label.
    const auto labels = key_frame_labels(scene);
    for (const KeyFrame& k : r.keyframes) {
      const std::size_t naming =
          static_cast<std::size_t>(std::count_if(labels.begin(), labels.end(), [&](const Label* l) {
            const std::string names = l->text.substr(0, l->text.find(')'));
            return names.find(k.label) != std::string::npos;
          }));
      CHECK(naming == 1);
    }
    // Slices differ in height by more than the merge distance.
    std::vector<float> heights;
    for (const auto& mesh : scene.meshes)
      if (mesh.role == Role::KeyFrameSlice) heights.push_back(mesh.positions.front().z());
    std::sort(heights.begin(), heights.end());
    const float merge_z = spacetime_scale(r, {}).height_of(kKeyFrameMergeFraction * r.end_s());
    for (std::size_t i = 1; i < heights.size(); ++i) CHECK(heights[i] - heights[i - 1] > merge_z);
  }
}

TEST_CASE("key-frame labels never overprint one another, looking down or from the side",
          "[scene3d][keyframes][generated]") {
  std::vector<const SimResult*> runs{&test::paper_run(1), &test::paper_run(2)};
  for (const SimResult& r : generated_runs()) runs.push_back(&r);
  for (const SimResult* r : runs) {
    for (double elevation : {10.0, 30.0, 60.0, 90.0}) {
      INFO(r->scenario.name << " at elevation " << elevation);
      SpacetimeOptions options;
      options.elevation_deg = elevation;
      const Scene scene = build_spacetime_scene(*r, options, day());
      const auto labels = key_frame_labels(scene);
      for (std::size_t a = 0; a < labels.size(); ++a) {
        for (std::size_t b = a + 1; b < labels.size(); ++b) {
          const auto at = [&](const Label* l) -> Eigen::Vector2f {
            const ScreenPoint p = project(scene.camera, scene.width_px, scene.height_px, l->anchor);
            return p.px + l->offset_px;
          };
          const Eigen::Vector2f d = at(labels[a]) - at(labels[b]);
          CHECK((std::abs(d.y()) >= labels[a]->cap_height_px || std::abs(d.x()) > 40.0f));
        }
      }
    }
  }
}

TEST_CASE(
    "each approaching target has a CPA segment as long as its closest distance, with drop "
    "lines to the ground",
    "[scene3d][cues][generated]") {
  std::vector<const SimResult*> runs{&test::paper_run(1), &test::paper_run(2)};
  for (const SimResult& r : generated_runs()) runs.push_back(&r);
  for (const SimResult* r : runs) {
    INFO(r->scenario.name);
    const Scene scene = build_spacetime_scene(*r, {}, day());
    const auto segments = lines_of(scene, Role::CpaSegment);
    const auto drops = lines_of(scene, Role::DropLine);
    for (std::size_t j = 0; j < r->scenario.targets.size(); ++j) {
      INFO("target " << j);
      const auto segment = std::find_if(segments.begin(), segments.end(),
                                        [&](const Polyline* l) { return l->target == j; });
      if (r->outcomes[j].t_min_distance_s <= 0.0) {
        CHECK(segment == segments.end());
        continue;
      }
      REQUIRE(segment != segments.end());
      const auto& p = (*segment)->points;
      REQUIRE(p.size() == 2);
      // Level (both ends at one time) and as long as the closest distance.
      CHECK_THAT(p[0].z(), WithinAbs(p[1].z(), 1e-6));
      const double length_m = nm_to_m((p[0] - p[1]).norm());
      CHECK_THAT(length_m, WithinAbs(r->outcomes[j].min_distance_m, 2.0));
      // The oracle: no recorded instant is closer than the segment, and one is nearly as close.
      const double sampled_m = sampled_min_distance_m(*r, j);
      CHECK(length_m <= sampled_m + 2.0);
      CHECK(length_m >= sampled_m - 0.05 * r->scenario.targets[j].radius_m);
      CHECK_THAT(
          p[0].z(),
          WithinAbs(spacetime_scale(*r, {}).height_of(r->outcomes[j].t_min_distance_s), 1e-4));
      const auto drop = std::find_if(drops.begin(), drops.end(),
                                     [&](const Polyline* l) { return l->target == j; });
      REQUIRE(drop != drops.end());
      REQUIRE((*drop)->points.size() == 4);
      for (std::size_t i = 0; i < 4; i += 2) {
        CHECK((*drop)->points[i + 1].z() == 0.0f);
        CHECK((*drop)->points[i + 1].head<2>() == (*drop)->points[i].head<2>());
      }
      const std::string text = target_name(r->scenario.targets[j], j) + " CPA " +
                               std::to_string(std::lround(r->outcomes[j].min_distance_m)) + " m";
      CHECK(std::any_of(scene.labels.begin(), scene.labels.end(),
                        [&](const Label& l) { return l.text == text; }));
    }
  }
}

TEST_CASE("every moving track casts a shadow on the ground in a colour between its own and the sea",
          "[scene3d][cues]") {
  const SimResult& r = test::paper_run(2);
  const Scene scene = build_spacetime_scene(r, {}, day());
  const SpacetimeColours colours = spacetime_colours(day());
  const auto shadows = lines_of(scene, Role::Shadow);
  std::size_t moving = 0;
  for (const auto& t : r.scenario.targets) moving += t.is_static ? 0 : 1;
  REQUIRE(shadows.size() == moving + 1);
  const SpacetimeScale scale = spacetime_scale(r, {});
  for (const Polyline* shadow : shadows) {
    for (const auto& p : shadow->points) CHECK(p.z() == 0.0f);
    const Rgba& track = shadow->target ? colours.target : colours.own;
    const auto between = [](float c, float a, float b) {
      return c >= std::min(a, b) - 1e-6f && c <= std::max(a, b) + 1e-6f;
    };
    CHECK(between(shadow->colour.r, track.r, colours.sea.r));
    CHECK(between(shadow->colour.g, track.g, colours.sea.g));
    CHECK(between(shadow->colour.b, track.b, colours.sea.b));
    CHECK_FALSE(shadow->colour == track);
    // Start and end right under the track's first and last positions.
    const Eigen::Vector3f first = shadow->target ? target_point_at(r, scale, *shadow->target, 0.0)
                                                 : own_point_at(r, scale, 0.0);
    const Eigen::Vector3f last = shadow->target
                                     ? target_point_at(r, scale, *shadow->target, r.end_s())
                                     : own_point_at(r, scale, r.end_s());
    CHECK((shadow->points.front().head<2>() - first.head<2>()).norm() < 1e-5f);
    CHECK((shadow->points.back().head<2>() - last.head<2>()).norm() < 1e-5f);
  }
}

TEST_CASE("a camera looking straight down has a defined, level up vector and frames the scene",
          "[scene3d][camera]") {
  const SimResult& r = test::paper_run(2);
  for (double azimuth : {0.0, 137.0, 250.0}) {
    INFO("azimuth " << azimuth);
    SpacetimeOptions options;
    options.elevation_deg = 90.0;
    options.azimuth_deg = azimuth;
    const Scene scene = build_spacetime_scene(r, options, day());
    const Camera& camera = scene.camera;
    const Eigen::Vector3f right = camera.right(), up = camera.up();
    REQUIRE(right.allFinite());
    REQUIRE(up.allFinite());
    CHECK_THAT(right.norm(), WithinAbs(1.0, 1e-5));
    CHECK_THAT(up.norm(), WithinAbs(1.0, 1e-5));
    CHECK_THAT(right.dot(up), WithinAbs(0.0, 1e-5));
    CHECK_THAT(up.z(), WithinAbs(0.0, 1e-5));  // level: the screen's up lies in the ground
    CHECK(camera.eye().z() > camera.target.z());
    CHECK_THAT((camera.eye() - camera.target).head<2>().norm(), WithinAbs(0.0, 1e-3));
    // The limit of oblique views: the screen's up at 90° is the one at 89.9°.
    Camera oblique = camera;
    oblique.elevation_deg = 89.9f;
    CHECK((oblique.up() - up).norm() < 0.01f);
    REQUIRE(camera.view().allFinite());
    test::check_scene_in_view(camera, scene);
  }
}

TEST_CASE("an elevation of 0 or less or above 90 is refused, the message names value and range",
          "[scene3d][options]") {
  SpacetimeOptions options;
  options.elevation_deg = 90.0;
  CHECK_NOTHROW(validate(options));
  options.elevation_deg = 0.001;
  CHECK_NOTHROW(validate(options));
  options.elevation_deg = 90.5;
  CHECK_THROWS_WITH(validate(options),
                    "space-time view: elevation_deg = 90.5 is out of range (above 0, at most 90)");
  options.elevation_deg = 0.0;
  CHECK_THROWS_WITH(validate(options),
                    "space-time view: elevation_deg = 0 is out of range (above 0, at most 90)");
  options.elevation_deg = -30.0;
  CHECK_THROWS_AS(validate(options), InputError);
  options.elevation_deg = std::nan("");
  CHECK_THROWS_AS(validate(options), InputError);
}

namespace {

// The screen box of a centred label, as the overprint checks see it (capitals above the baseline).
Eigen::AlignedBox2f screen_box(const Scene& scene, const Label& label) {
  const ScreenPoint p = project(scene.camera, scene.width_px, scene.height_px, label.anchor);
  const Eigen::Vector2f at = p.px + label.offset_px;
  const auto half =
      static_cast<float>(0.5 * chart::default_text_metrics().width_mm(
                                   label.text, label.cap_height_px / chart::kCapHeightEm, false));
  return {at - Eigen::Vector2f(half, label.cap_height_px), at + Eigen::Vector2f(half, 0.0f)};
}

}  // namespace

TEST_CASE("ships' names at the ends of their tracks never overprint one another",
          "[scene3d][cues][generated]") {
  // Two targets on one track end at one spot: their names met there exactly.
  Scenario twins = io::load_scenario_file(test::scenario_file("tian2015-scenario1.yaml"));
  twins.name = "twins";
  twins.targets.push_back(twins.targets.front());
  twins.targets.back().name = "TWIN";
  const SimResult twin_run = simulate(twins);
  std::vector<const SimResult*> runs{&test::paper_run(1), &test::paper_run(2), &twin_run};
  for (const SimResult& r : generated_runs()) runs.push_back(&r);
  for (const SimResult* r : runs) {
    std::vector<std::string> names{r->scenario.own_ship.name.empty() ? "OS"
                                                                     : r->scenario.own_ship.name};
    for (std::size_t j = 0; j < r->scenario.targets.size(); ++j)
      names.push_back(target_name(r->scenario.targets[j], j));
    for (double elevation : {10.0, 30.0, 60.0, 90.0}) {
      INFO(r->scenario.name << " at elevation " << elevation);
      SpacetimeOptions options;
      options.elevation_deg = elevation;
      const Scene scene = build_spacetime_scene(*r, options, day());
      std::vector<Eigen::AlignedBox2f> boxes;
      for (const auto& label : scene.labels) {
        if (std::find(names.begin(), names.end(), label.text) == names.end()) continue;
        const Eigen::AlignedBox2f box = screen_box(scene, label);
        for (const auto& other : boxes) CHECK_FALSE(other.intersects(box));
        boxes.push_back(box);
      }
      CHECK(boxes.size() == names.size());
    }
  }
}

TEST_CASE("CPA labels of targets passing at one spot are stacked, not overprinted",
          "[scene3d][cues][generated]") {
  std::vector<const SimResult*> runs{&test::paper_run(2)};
  for (const SimResult& r : generated_runs()) runs.push_back(&r);
  for (const SimResult* r : runs) {
    INFO(r->scenario.name);
    const Scene scene = build_spacetime_scene(*r, {}, day());
    std::vector<Eigen::AlignedBox2f> boxes;
    for (const auto& label : scene.labels) {
      if (label.text.find(" CPA ") == std::string::npos) continue;
      const Eigen::AlignedBox2f box = screen_box(scene, label);
      for (const auto& other : boxes) CHECK_FALSE(other.intersects(box));
      boxes.push_back(box);
    }
  }
}
