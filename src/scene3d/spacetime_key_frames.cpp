// The key-frame slices of the space-time view: one translucent plane per distinct time, with the
// safety circles and the own position of each frame on it and one label naming its frames.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mesh_building.hpp"
#include "spacetime_parts.hpp"
#include "vochart/core/time_text.hpp"
#include "vochart/core/units.hpp"
#include "vochart/scene3d/palette.hpp"

namespace vochart::scene3d {
namespace {

constexpr int kCircleSides = 48;

/// Frames of the run that share one slice: consecutive frames no further apart than the merge
/// distance from the group's first.
std::vector<std::vector<const KeyFrame*>> group_by_time(const SimResult& r) {
  const double merge_s = kKeyFrameMergeFraction * r.instants.back().t_s;
  std::vector<const KeyFrame*> frames;
  for (const auto& frame : r.keyframes) {
    if (frame.instant < r.instants.size()) frames.push_back(&frame);
  }
  std::stable_sort(frames.begin(), frames.end(),
                   [](const KeyFrame* a, const KeyFrame* b) { return a->t_s < b->t_s; });
  std::vector<std::vector<const KeyFrame*>> groups;
  for (const KeyFrame* frame : frames) {
    if (!groups.empty() && frame->t_s - groups.back().front()->t_s <= merge_s)
      groups.back().push_back(frame);
    else
      groups.push_back({frame});
  }
  return groups;
}

/// "(a)  0 s", "(c, d)  12 min 18 s", or with a span when the merged times differ in the label's
/// precision: "(c, d)  12 min 18 s–12 min 30 s" (the figures' compact time,
/// docs/chart-conventions.md "Times").
std::string group_label(const std::vector<const KeyFrame*>& group) {
  std::string names = "(";
  for (std::size_t i = 0; i < group.size(); ++i) {
    if (i > 0) names += ", ";
    names += group[i]->label;
  }
  names += ")  ";
  const std::string first = compact_time_text(group.front()->t_s);
  const std::string last = compact_time_text(group.back()->t_s);
  return names + (first == last ? first : first + "\u2013" + last);
}

}  // namespace

void add_key_frames(Scene& scene, const SimResult& r, const SpacetimeScale& scale,
                    const GroundRect& g, float tube_radius, const SpacetimeColours& colours) {
  const float ui = pixel_scale(scene);
  std::vector<Eigen::Vector2f> placed_px;  // label positions so far, to stack those that meet
  for (const auto& group : group_by_time(r)) {
    const double t_s = group.front()->t_s;
    const float z = scale.height_of(t_s);
    const auto corner = [&](double east_nm, double north_nm) {
      return Eigen::Vector3f(static_cast<float>(east_nm), static_cast<float>(north_nm), z);
    };
    const std::array<Eigen::Vector3f, 4> c{
        corner(g.east_min_nm, g.north_min_nm), corner(g.east_max_nm, g.north_min_nm),
        corner(g.east_max_nm, g.north_max_nm), corner(g.east_min_nm, g.north_max_nm)};
    // A key frame at the start lies on the ground, which then stands in for its slice.
    if (t_s > 0.01 * r.instants.back().t_s) {
      Mesh slice;
      slice.role = Role::KeyFrameSlice;
      slice.colour = with_alpha(colours.grid, 0.16f);
      add_quad(slice, c[0], c[1], c[2], c[3], Eigen::Vector3f::UnitZ());
      scene.meshes.push_back(std::move(slice));
    }

    auto line = [&](Path3 points, const Rgba& colour, float width_px,
                    std::optional<std::size_t> target) {
      Polyline l;
      l.role = Role::KeyFrameOutline;
      l.target = target;
      l.colour = colour;
      l.width_px = width_px * ui;
      l.points = std::move(points);
      scene.lines.push_back(std::move(l));
    };
    line({c[0], c[1], c[2], c[3], c[0]}, colours.outline, 1.0f, std::nullopt);
    // Each frame's circles, drawn at the slice's height (the frames of a group differ little).
    for (const KeyFrame* frame : group) {
      const Instant& instant = r.instants[frame->instant];
      for (std::size_t j = 0; j < r.scenario.targets.size() && j < instant.targets.size(); ++j) {
        const auto& p = instant.targets[j].position_m;
        line(horizontal_circle(scale.point(p.x(), p.y(), t_s),
                               static_cast<float>(m_to_nm(r.scenario.targets[j].radius_m)),
                               kCircleSides),
             target_colour(r.scenario.targets[j], colours), 1.8f, j);
      }
      line(horizontal_circle(scale.point(instant.own.x_m, instant.own.y_m, t_s), 3.0f * tube_radius,
                             24),
           colours.own, 2.0f, std::nullopt);
    }

    // The label sits off the slice corner rightmost on the screen, away from the time axis.
    Eigen::Vector3f anchor = c[0];
    float right_x = -std::numeric_limits<float>::max();
    for (const auto& corner_point : c) {
      const float x = project(scene.camera, scene.width_px, scene.height_px, corner_point).px.x();
      if (x > right_x) right_x = x, anchor = corner_point;
    }
    Label label;
    label.anchor = anchor;
    label.offset_px = Eigen::Vector2f(10.0f * ui, 0.0f);
    label.text = group_label(group);
    label.colour = colours.ink;
    label.cap_height_px = 15.0f * ui;
    label.v_align = VAlign::Middle;
    // Slices seen nearly edge-on or from above put their labels on one spot: stack them.
    const Eigen::Vector2f at = project(scene.camera, scene.width_px, scene.height_px, anchor).px;
    const float pitch = 1.5f * label.cap_height_px;
    const auto meets = [&](const Eigen::Vector2f& p) {
      return std::any_of(placed_px.begin(), placed_px.end(), [&](const Eigen::Vector2f& q) {
        return std::abs(p.x() - q.x()) < 40.0f * ui && std::abs(p.y() - q.y()) < pitch;
      });
    };
    while (meets(at + label.offset_px)) label.offset_px.y() += pitch;
    placed_px.push_back(at + label.offset_px);
    scene.labels.push_back(label);
  }
}

}  // namespace vochart::scene3d
