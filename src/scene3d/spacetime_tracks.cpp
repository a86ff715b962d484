// The moving parts of the space-time view: own track (with violations), targets, key frames.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "label_stack.hpp"
#include "mesh_building.hpp"
#include "spacetime_parts.hpp"
#include "vochart/core/units.hpp"
#include "vochart/scene3d/palette.hpp"

namespace vochart::scene3d {
namespace {

constexpr int kOwnTubeSides = 12;
constexpr int kTargetTubeSides = 12;
constexpr int kCylinderSides = 48;
constexpr std::size_t kOwnSamples = 240;  // tube rings along the own track
constexpr std::size_t kCylinderSamples =
    16;  // rings along a target's cylinder (straight: few suffice)

/// Whether the own ship is inside any safety circle at t, by the run's violation spans.
bool inside_at(const SimResult& r, double t_s) {
  for (const TargetOutcome& o : r.outcomes) {
    for (const ViolationSpan& v : o.violations) {
      if (v.start_s <= t_s && t_s <= v.end_s) return true;
    }
  }
  return false;
}

/// The first span boundary (first or last step inside) in (t0, t1], where inside_at changes.
double boundary_in(const SimResult& r, double t0_s, double t1_s) {
  double first = t1_s;
  for (const TargetOutcome& o : r.outcomes) {
    for (const ViolationSpan& v : o.violations) {
      for (double t : {v.start_s, v.end_s}) {
        if (t > t0_s && t <= t1_s) first = std::min(first, t);
      }
    }
  }
  return first;
}

Eigen::Vector3f target_point(const SimResult& r, const SpacetimeScale& scale, std::size_t k,
                             std::size_t j) {
  const auto& p = r.instants[k].targets[j].position_m;
  return scale.point(p.x(), p.y(), r.instants[k].t_s);
}

std::vector<std::size_t> sample_indices(std::size_t count, std::size_t samples) {
  const std::size_t stride = std::max<std::size_t>(1, count / samples);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < count; k += stride) out.push_back(k);
  if (out.back() != count - 1) out.push_back(count - 1);
  return out;
}

/// Angles θ where a swept circle's surface turns edge-on to the eye: its silhouette lines.
std::vector<float> silhouette_angles(const Path3& centres, float radius,
                                     const Eigen::Vector3f& eye) {
  const Eigen::Vector3f& mid = centres[centres.size() / 2];
  const Eigen::Vector3f axis = centres.back() - centres.front();
  auto facing = [&](float a) {
    const Eigen::Vector3f radial(std::cos(a), std::sin(a), 0.0f);
    Eigen::Vector3f normal = Eigen::Vector3f(-std::sin(a), std::cos(a), 0.0f).cross(axis);
    if (normal.dot(radial) < 0.0f) normal = -normal;
    return normal.dot(mid + radius * radial - eye);
  };
  std::vector<float> out;
  constexpr int kSteps = 720;
  const float step = 2.0f * std::numbers::pi_v<float> / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    const float a0 = static_cast<float>(i) * step;
    const float f0 = facing(a0), f1 = facing(a0 + step);
    if ((f0 < 0.0f) != (f1 < 0.0f)) out.push_back(a0 + step * f0 / (f0 - f1));
  }
  return out;
}

Label name_label(const Eigen::Vector3f& anchor, const std::string& text, float ui,
                 const SpacetimeColours& colours) {
  Label label;
  label.anchor = anchor;
  label.offset_px = Eigen::Vector2f(0.0f, -10.0f * ui);
  label.text = text;
  label.colour = colours.ink;
  label.cap_height_px = 15.0f * ui;
  label.h_align = HAlign::Centre;
  return label;
}

}  // namespace

std::string target_name(const TargetSpec& target, std::size_t j) {
  // Appended, not "T" + to_string(): GCC 12 misreads that operator+ as an overlapping memcpy
  // (-Wrestrict) in release builds.
  std::string name = target.name;
  if (name.empty()) name.append("T").append(std::to_string(j + 1));
  return name;
}

Rgba target_colour(const TargetSpec& target, const SpacetimeColours& colours, float alpha) {
  return with_alpha(target.is_static ? colours.danger : colours.target, alpha);
}

void add_own_track(Scene& scene, const SimResult& r, const SpacetimeScale& scale, float tube_radius,
                   const SpacetimeColours& colours) {
  const auto& instants = r.instants;
  const std::size_t n = instants.size();
  const std::size_t stride = std::max<std::size_t>(1, n / kOwnSamples);
  auto point = [&](std::size_t k) {
    return scale.point(instants[k].own.x_m, instants[k].own.y_m, instants[k].t_s);
  };
  auto close_run = [&](bool inside, const Path3& path) {
    Mesh mesh;
    mesh.role = inside ? Role::Violation : Role::OwnTrack;
    mesh.colour = inside ? colours.danger : colours.own;
    mesh.over_translucent = inside;  // a violation always lies inside a cylinder: show it unveiled
    // A violation is drawn a little fatter so that even a short one catches the eye.
    add_tube(mesh, path, inside ? 1.5f * tube_radius : tube_radius, kOwnTubeSides);
    if (!mesh.positions.empty()) scene.meshes.push_back(std::move(mesh));
  };
  bool inside = inside_at(r, instants[0].t_s);
  Path3 run{point(0)};
  for (std::size_t k = 1; k < n; ++k) {
    if (inside_at(r, instants[k].t_s) != inside) {
      // Split where the span begins or ends, shared by both runs, so the tube stays continuous.
      const double t0 = instants[k - 1].t_s, t1 = instants[k].t_s;
      const float f = static_cast<float>((boundary_in(r, t0, t1) - t0) / (t1 - t0));
      const Eigen::Vector3f crossing = point(k - 1) + f * (point(k) - point(k - 1));
      run.push_back(crossing);
      close_run(inside, run);
      run = {crossing};
      inside = !inside;
    }
    if (k % stride == 0 || k + 1 == n) run.push_back(point(k));
  }
  close_run(inside, run);
}

void add_targets(Scene& scene, const SimResult& r, const SpacetimeScale& scale, float tube_radius,
                 const SpacetimeColours& colours) {
  const float ui = pixel_scale(scene);
  const auto indices = sample_indices(r.instants.size(), kCylinderSamples);
  const Eigen::Vector3f eye = scene.camera.eye();
  for (std::size_t j = 0; j < r.scenario.targets.size(); ++j) {
    const TargetSpec& spec = r.scenario.targets[j];
    if (r.instants.front().targets.size() <= j) break;
    const float radius = static_cast<float>(m_to_nm(spec.radius_m));
    Path3 centres;
    for (std::size_t k : indices) centres.push_back(target_point(r, scale, k, j));

    Mesh track;
    track.role = Role::TargetTrack;
    track.target = j;
    track.colour = target_colour(spec, colours);
    add_tube(track, centres, 0.7f * tube_radius, kTargetTubeSides);
    scene.meshes.push_back(std::move(track));

    Mesh cylinder;
    cylinder.role = Role::SafetyCylinder;
    cylinder.target = j;
    cylinder.colour = target_colour(spec, colours, s52_alpha(3));
    add_swept_circle(cylinder, centres, radius, kCylinderSides);
    scene.meshes.push_back(std::move(cylinder));

    auto outline = [&](Path3 points, float width_px) {
      Polyline line;
      line.role = Role::SafetyOutline;
      line.target = j;
      line.colour = target_colour(spec, colours);
      line.width_px = width_px * ui;
      line.points = std::move(points);
      scene.lines.push_back(std::move(line));
    };
    outline(horizontal_circle(centres.front(), radius, kCylinderSides), 1.2f);
    outline(horizontal_circle(centres.back(), radius, kCylinderSides), 1.2f);
    for (float a : silhouette_angles(centres, radius, eye)) {
      Path3 generator;
      for (const auto& c : centres)
        generator.push_back(c + radius * Eigen::Vector3f(std::cos(a), std::sin(a), 0.0f));
      outline(std::move(generator), 1.2f);
    }
  }
}

void add_track_names(Scene& scene, const SimResult& r, const SpacetimeScale& scale,
                     const SpacetimeColours& colours) {
  const float ui = pixel_scale(scene);
  const std::size_t last = r.instants.size() - 1;
  const auto& own = r.instants[last].own;
  Label own_name =
      name_label(scale.point(own.x_m, own.y_m, r.instants[last].t_s),
                 r.scenario.own_ship.name.empty() ? "OS" : r.scenario.own_ship.name, ui, colours);
  std::vector<Label> names;
  for (std::size_t j = 0; j < r.scenario.targets.size() && j < r.instants[last].targets.size(); ++j)
    names.push_back(name_label(target_point(r, scale, last, j),
                               target_name(r.scenario.targets[j], j), ui, colours));
  // Tracks that end near one another on the screen would print their names over each other:
  // stacked, the own ship's first, so it stays at its track.
  LabelStack stack(scene);
  stack.place(own_name);
  for (Label& name : names) stack.place(name);
  for (Label& name : names) scene.labels.push_back(std::move(name));
  scene.labels.push_back(std::move(own_name));
}

}  // namespace vochart::scene3d
