#include "vochart/scene3d/spacetime_builder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "spacetime_parts.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/core/units.hpp"
#include "vochart/scene3d/palette.hpp"

namespace vochart::scene3d {
namespace {

std::string describe(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

void require(bool ok, const std::string& what, double value, const std::string& allowed) {
  if (!ok)
    throw InputError("space-time view: " + what + " = " + describe(value) + " is out of range (" +
                     allowed + ")");
}

void extend_bounds(Scene& scene) {
  scene.bounds.setEmpty();
  for (const auto& mesh : scene.meshes) {
    for (const auto& p : mesh.positions) scene.bounds.extend(p);
  }
  for (const auto& line : scene.lines) {
    for (const auto& p : line.points) scene.bounds.extend(p);
  }
}

void add_legend(Scene& scene, const SimResult& result, const SpacetimeColours& colours) {
  const auto& targets = result.scenario.targets;
  const bool any_static =
      std::any_of(targets.begin(), targets.end(), [](const auto& t) { return t.is_static; });
  const bool any_moving =
      std::any_of(targets.begin(), targets.end(), [](const auto& t) { return !t.is_static; });
  const double radius_m = targets.empty() ? 0.0 : targets.front().radius_m;
  const bool same_radius = std::all_of(targets.begin(), targets.end(),
                                       [&](const auto& t) { return t.radius_m == radius_m; });
  const std::string radius_text =
      same_radius && !targets.empty() ? " (R = " + describe(radius_m) + " m)" : "";
  // The legend lists what is drawn: the violation entry only when there is one.
  const bool any_violation = std::any_of(scene.meshes.begin(), scene.meshes.end(),
                                         [](const Mesh& m) { return m.role == Role::Violation; });
  scene.legend.push_back({"own track", colours.own, false});
  if (any_violation)
    scene.legend.push_back({"own track inside a safety circle", colours.danger, false});
  if (any_moving)
    scene.legend.push_back(
        {"target track and safety cylinder" + radius_text, colours.target, true});
  if (any_static)
    scene.legend.push_back(
        {"static target and safety cylinder", with_alpha(colours.danger, s52_alpha(2)), true});
  if (std::any_of(scene.lines.begin(), scene.lines.end(),
                  [](const Polyline& l) { return l.role == Role::CpaSegment; }))
    scene.legend.push_back({"closest approach, with drop lines to the sea", colours.ink, false});
  if (!result.keyframes.empty()) {
    const char last = result.keyframes.back().label;
    const std::string span =
        result.keyframes.size() > 1 ? std::string("(a)-(") + last + ")" : "(a)";
    scene.legend.push_back({"key frames " + span, with_alpha(colours.grid, 0.5f), true});
  }
}

}  // namespace

double GroundRect::wider_side_nm() const {
  return std::max(east_max_nm - east_min_nm, north_max_nm - north_min_nm);
}

void validate(const SpacetimeOptions& o) {
  require(o.width_px >= 16 && o.width_px <= 8192, "width_px", o.width_px, "16..8192");
  require(o.height_px >= 16 && o.height_px <= 8192, "height_px", o.height_px, "16..8192");
  require(o.supersample >= 1 && o.supersample <= 4, "supersample", o.supersample, "1..4");
  require(o.elevation_deg > 0.0 && o.elevation_deg <= 90.0, "elevation_deg", o.elevation_deg,
          "above 0, at most 90");
  if (o.azimuth_deg)
    require(std::isfinite(*o.azimuth_deg), "azimuth_deg", *o.azimuth_deg, "a finite bearing");
  if (o.vertical_nm_per_min) {
    require(*o.vertical_nm_per_min > 0.0 && std::isfinite(*o.vertical_nm_per_min),
            "vertical_nm_per_min", *o.vertical_nm_per_min, "above 0");
  }
}

Eigen::Vector3f SpacetimeScale::point(double north_m, double east_m, double t_s) const {
  return {static_cast<float>(m_to_nm(east_m)), static_cast<float>(m_to_nm(north_m)),
          height_of(t_s)};
}

float SpacetimeScale::height_of(double t_s) const {
  return static_cast<float>(t_s / 60.0 * vertical_nm_per_min);
}

namespace {

// The scale for a ground already worked out (a pass over every instant of the run).
SpacetimeScale scale_for(const SimResult& result, const SpacetimeOptions& options,
                         const GroundRect& ground) {
  if (options.vertical_nm_per_min) return {*options.vertical_nm_per_min};
  const double duration_min =
      result.instants.empty() ? 1.0 : std::max(result.instants.back().t_s / 60.0, 1e-6);
  return {ground.wider_side_nm() / duration_min};
}

}  // namespace

SpacetimeScale spacetime_scale(const SimResult& result, const SpacetimeOptions& options) {
  return scale_for(result, options, ground_rect(result));
}

GroundRect ground_rect(const SimResult& result) {
  double east_min = std::numeric_limits<double>::max(), east_max = -east_min;
  double north_min = east_min, north_max = -east_min;
  auto cover = [&](const Eigen::Vector2d& north_east_m, double radius_m) {
    north_min = std::min(north_min, m_to_nm(north_east_m.x() - radius_m));
    north_max = std::max(north_max, m_to_nm(north_east_m.x() + radius_m));
    east_min = std::min(east_min, m_to_nm(north_east_m.y() - radius_m));
    east_max = std::max(east_max, m_to_nm(north_east_m.y() + radius_m));
  };
  for (const auto& instant : result.instants) {
    cover({instant.own.x_m, instant.own.y_m}, 0.0);
    for (std::size_t j = 0; j < instant.targets.size() && j < result.scenario.targets.size(); ++j) {
      cover(instant.targets[j].position_m, result.scenario.targets[j].radius_m);
    }
  }
  if (east_min > east_max) east_min = north_min = -0.5, east_max = north_max = 0.5;
  GroundRect g;
  const double span = std::max({east_max - east_min, north_max - north_min, 0.1});
  g.grid_step_nm = nice_step(span, 6);
  const double pad = 0.3 * g.grid_step_nm;
  g.east_min_nm = std::floor((east_min - pad) / g.grid_step_nm) * g.grid_step_nm;
  g.east_max_nm = std::ceil((east_max + pad) / g.grid_step_nm) * g.grid_step_nm;
  g.north_min_nm = std::floor((north_min - pad) / g.grid_step_nm) * g.grid_step_nm;
  g.north_max_nm = std::ceil((north_max + pad) / g.grid_step_nm) * g.grid_step_nm;
  return g;
}

float pixel_scale(const Scene& scene) {
  const double area = static_cast<double>(scene.width_px) * scene.height_px;
  return static_cast<float>(std::clamp(std::sqrt(area / (1600.0 * 1200.0)), 0.5, 3.0));
}

double nice_step(double span, int count) {
  const double raw = std::max(span, 1e-12) / std::max(count, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double residual = raw / magnitude;
  const double factor = residual < 1.5 ? 1.0 : residual < 3.0 ? 2.0 : residual < 7.0 ? 5.0 : 10.0;
  return factor * magnitude;
}

std::string format_number(double value, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 6);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  std::string text = buffer;
  if (text.find_first_not_of("-0.") == std::string::npos)
    text = decimals == 0 ? "0" : text.substr(text[0] == '-' ? 1 : 0);
  return text;
}

std::size_t Scene::triangle_count() const {
  std::size_t count = 0;
  for (const auto& mesh : meshes) count += mesh.triangle_count();
  return count;
}

Scene build_spacetime_scene(const SimResult& result, const SpacetimeOptions& options,
                            const chart::Palette& palette) {
  validate(options);
  if (result.instants.size() < 2)
    throw InputError("space-time view: the run has fewer than two instants");
  Scene scene;
  scene.width_px = options.width_px;
  scene.height_px = options.height_px;
  const SpacetimeColours colours = spacetime_colours(palette);
  scene.background = colours.page;
  scene.overlay_text = colours.ink;
  scene.title = result.scenario.title.empty() ? result.scenario.name : result.scenario.title;
  scene.ui_scale = pixel_scale(scene);

  const GroundRect ground = ground_rect(result);
  const SpacetimeScale scale = scale_for(result, options, ground);
  const double duration_s = result.instants.back().t_s;
  // Looking straight down, the default puts north up, as on a chart.
  const double default_azimuth_deg =
      options.elevation_deg >= 90.0 ? 180.0 : result.instants.front().own.course_deg + 160.0;
  const double azimuth_deg = options.azimuth_deg.value_or(default_azimuth_deg);
  const Eigen::AlignedBox3f frame(
      Eigen::Vector3f(static_cast<float>(ground.east_min_nm),
                      static_cast<float>(ground.north_min_nm), 0.0f),
      Eigen::Vector3f(static_cast<float>(ground.east_max_nm),
                      static_cast<float>(ground.north_max_nm), scale.height_of(duration_s)));
  const float aspect = static_cast<float>(options.width_px) / static_cast<float>(options.height_px);
  FrameMargins margins;
  margins.top = options.show_legend ? 0.13f : 0.07f;
  scene.camera = frame_box(frame, static_cast<float>(std::fmod(azimuth_deg, 360.0)),
                           static_cast<float>(options.elevation_deg), aspect, margins);

  const float tube_radius = static_cast<float>(0.0045 * ground.wider_side_nm());
  add_ground(scene, ground, colours);
  add_time_axis(scene, ground, scale, duration_s, colours);
  add_depth_cues(scene, result, scale, colours);
  add_targets(scene, result, scale, tube_radius, colours);
  add_own_track(scene, result, scale, tube_radius, colours);
  add_track_names(scene, result, scale, colours);
  add_key_frames(scene, result, scale, ground, tube_radius, colours);
  if (options.show_legend) add_legend(scene, result, colours);
  extend_bounds(scene);
  return scene;
}

}  // namespace vochart::scene3d
