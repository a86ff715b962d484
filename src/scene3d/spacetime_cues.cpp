// Depth cues of the space-time view. A tube seen in perspective does not show how far it is from
// another: the own track may seem to pass through a cylinder it clears. Shadows on the ground
// give every track its plan view, and the segment at each closest approach shows the gap itself,
// with its length, tied to the ground by drop lines.
#include <algorithm>
#include <cmath>
#include <string>

#include "label_stack.hpp"
#include "mesh_building.hpp"
#include "spacetime_parts.hpp"
#include "vochart/scene3d/palette.hpp"

namespace vochart::scene3d {
namespace {

constexpr std::size_t kShadowSamples = 400;  // points along a shadow; enough for any turn

/// The recorded instants around t_s and the weight of the later one.
struct Bracket {
  std::size_t before = 0;
  std::size_t after = 0;
  double weight = 0.0;
};

Bracket bracket(const SimResult& r, double t_s) {
  const auto& instants = r.instants;
  const auto later = std::lower_bound(instants.begin(), instants.end(), t_s,
                                      [](const Instant& i, double t) { return i.t_s < t; });
  Bracket b;
  if (later == instants.begin()) return b;  // at or before the start
  if (later == instants.end()) {
    b.before = b.after = instants.size() - 1;
    return b;
  }
  b.after = static_cast<std::size_t>(later - instants.begin());
  b.before = b.after - 1;
  const double span = instants[b.after].t_s - instants[b.before].t_s;
  b.weight = span > 0.0 ? (t_s - instants[b.before].t_s) / span : 0.0;
  return b;
}

Eigen::Vector3f on_ground(Eigen::Vector3f p) {
  p.z() = 0.0f;
  return p;
}

/// The colour of a shadow: the track's own colour, faded into the sea.
Rgba muted(const Rgba& colour, const Rgba& sea) {
  constexpr float kKeep = 0.45f;
  return {kKeep * colour.r + (1.0f - kKeep) * sea.r, kKeep * colour.g + (1.0f - kKeep) * sea.g,
          kKeep * colour.b + (1.0f - kKeep) * sea.b, 1.0f};
}

void add_shadow(Scene& scene, Path3 points, const Rgba& colour, std::optional<std::size_t> target,
                float ui) {
  Polyline shadow;
  shadow.role = Role::Shadow;
  shadow.target = target;
  shadow.colour = colour;
  shadow.width_px = 2.0f * ui;
  shadow.points = std::move(points);
  scene.lines.push_back(std::move(shadow));
}

}  // namespace

Eigen::Vector3f own_point_at(const SimResult& r, const SpacetimeScale& scale, double t_s) {
  const Bracket b = bracket(r, t_s);
  const auto& p = r.instants[b.before].own;
  const auto& q = r.instants[b.after].own;
  return scale.point(p.x_m + b.weight * (q.x_m - p.x_m), p.y_m + b.weight * (q.y_m - p.y_m), t_s);
}

Eigen::Vector3f target_point_at(const SimResult& r, const SpacetimeScale& scale, std::size_t j,
                                double t_s) {
  const Bracket b = bracket(r, t_s);
  const Eigen::Vector2d& p = r.instants[b.before].targets[j].position_m;
  const Eigen::Vector2d& q = r.instants[b.after].targets[j].position_m;
  const Eigen::Vector2d at = p + b.weight * (q - p);
  return scale.point(at.x(), at.y(), t_s);
}

void add_depth_cues(Scene& scene, const SimResult& r, const SpacetimeScale& scale,
                    const SpacetimeColours& colours) {
  const float ui = pixel_scale(scene);
  const std::size_t n = r.instants.size();
  const std::size_t stride = std::max<std::size_t>(1, n / kShadowSamples);
  const auto sampled = [&](auto&& point_at) {
    Path3 path;
    for (std::size_t k = 0; k < n; k += stride) path.push_back(on_ground(point_at(k)));
    if ((n - 1) % stride != 0) path.push_back(on_ground(point_at(n - 1)));
    return path;
  };
  add_shadow(scene, sampled([&](std::size_t k) {
               return scale.point(r.instants[k].own.x_m, r.instants[k].own.y_m, 0.0);
             }),
             muted(colours.own, colours.sea), std::nullopt, ui);
  LabelStack stack(scene);  // targets passing at one time meet at one spot of the image
  const std::size_t targets =
      std::min(r.scenario.targets.size(), r.instants.front().targets.size());
  for (std::size_t j = 0; j < targets; ++j) {
    const TargetSpec& spec = r.scenario.targets[j];
    // A static target's shadow is a point, which its cylinder's foot already marks.
    if (!spec.is_static) {
      add_shadow(scene, sampled([&](std::size_t k) {
                   const auto& p = r.instants[k].targets[j].position_m;
                   return scale.point(p.x(), p.y(), 0.0);
                 }),
                 muted(target_colour(spec, colours), colours.sea), j, ui);
    }
    if (j >= r.outcomes.size()) continue;
    const TargetOutcome& outcome = r.outcomes[j];
    // A target closest at the start only opens: its gap is the ground's, seen there already.
    if (outcome.t_min_distance_s <= r.instants.front().t_s) continue;
    const double t_s = outcome.t_min_distance_s;
    const Eigen::Vector3f own = own_point_at(r, scale, t_s);
    const Eigen::Vector3f target = target_point_at(r, scale, j, t_s);
    Polyline segment;
    segment.role = Role::CpaSegment;
    segment.target = j;
    segment.colour = colours.ink;
    segment.width_px = 1.8f * ui;
    segment.segments = true;
    segment.points = {own, target};
    scene.lines.push_back(std::move(segment));
    Polyline drops;
    drops.role = Role::DropLine;
    drops.target = j;
    drops.colour = with_alpha(colours.ink, s52_alpha(2));
    drops.width_px = 1.0f * ui;
    drops.segments = true;
    drops.points = {own, on_ground(own), target, on_ground(target)};
    scene.lines.push_back(std::move(drops));

    Label label;
    label.anchor = 0.5f * (own + target);
    label.offset_px = Eigen::Vector2f(0.0f, -6.0f * ui);
    label.text = target_name(spec, j) + " CPA " +
                 std::to_string(static_cast<long>(std::lround(outcome.min_distance_m))) + " m";
    label.colour = colours.ink;
    label.cap_height_px = 12.0f * ui;
    label.h_align = HAlign::Centre;
    stack.place(label);
    scene.labels.push_back(label);
  }
}

}  // namespace vochart::scene3d
