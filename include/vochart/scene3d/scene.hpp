#pragma once
// An abstract 3D scene (MuJoCo's mjvScene): triangle meshes, lines and text anchors in one
// right-handed frame, with no GL. A renderer (render3d/) draws it; tests inspect it.
//
// Frame: x east, y north (both in nautical miles from the scenario origin), z up (time, scaled
// by SpacetimeScale). Colours are straight (not premultiplied) sRGB with alpha.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vochart/scene3d/camera.hpp"

namespace vochart::scene3d {

struct Rgba {
  float r = 0.0f;
  float g = 0.0f;
  float b = 0.0f;
  float a = 1.0f;
  bool operator==(const Rgba&) const = default;
};

/// What an item shows, so tests and renderers can find it without relying on order.
enum class Role {
  Ground,
  Grid,
  Axis,
  ScaleBar,
  OwnTrack,
  Violation,  ///< own track inside a target's safety circle
  TargetTrack,
  SafetyCylinder,  ///< a target's safety circle swept along its track
  SafetyOutline,   ///< rings and silhouette lines of a safety cylinder
  KeyFrameSlice,   ///< one per distinct key-frame time (frames at one time share it)
  KeyFrameOutline,
  Shadow,      ///< a track projected onto the ground (t = 0), muted
  CpaSegment,  ///< own ship to a target at that target's closest approach
  DropLine,    ///< from an end of a CPA segment straight down to the ground
};

/// A lit triangle list: three positions per triangle, one unit normal per position. Translucent
/// meshes (alpha < 1) are drawn after everything opaque, back to front.
struct Mesh {
  Role role = Role::Ground;
  std::optional<std::size_t> target;  ///< index into Scenario::targets, when it belongs to one
  Rgba colour;
  /// Drawn after the translucent meshes, so that what lies inside a translucent surface (a
  /// violation inside a safety cylinder) keeps its own colour. Opaque meshes still hide it.
  bool over_translucent = false;
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;

  std::size_t triangle_count() const { return positions.size() / 3; }
  bool translucent() const { return colour.a < 1.0f; }
};

/// A line strip, or separate segments (point pairs) when `segments` is set.
struct Polyline {
  Role role = Role::Grid;
  std::optional<std::size_t> target;
  Rgba colour;
  float width_px = 1.0f;  ///< on the output image
  bool segments = false;
  std::vector<Eigen::Vector3f> points;
};

enum class HAlign { Left, Centre, Right };
enum class VAlign { Top, Middle, Baseline };

/// Text at a 3D anchor, drawn upright on the screen (never rotated, docs/chart-conventions.md).
struct Label {
  Eigen::Vector3f anchor = Eigen::Vector3f::Zero();
  Eigen::Vector2f offset_px = Eigen::Vector2f::Zero();  ///< on the screen, x right, y down
  std::string text;
  Rgba colour;
  float cap_height_px = 14.0f;
  HAlign h_align = HAlign::Left;
  VAlign v_align = VAlign::Baseline;
};

/// One row of the legend in the top-left corner: a swatch and its meaning.
struct LegendEntry {
  std::string text;
  Rgba colour;
  bool filled = false;  ///< a filled square (surfaces) instead of a short line (tracks)
};

struct Scene {
  int width_px = 1600;
  int height_px = 1200;
  Rgba background;
  Camera camera;
  Eigen::AlignedBox3f bounds;  ///< everything drawn in 3D, labels excluded
  std::vector<Mesh> meshes;
  std::vector<Polyline> lines;
  std::vector<Label> labels;
  std::string title;  ///< top left, above the legend
  std::vector<LegendEntry> legend;
  Rgba overlay_text;      ///< the title's and the legend's text
  float ui_scale = 1.0f;  ///< overlay sizes relative to a 1600 × 1200 figure

  std::size_t triangle_count() const;
};

}  // namespace vochart::scene3d
