#pragma once
// The space-time view of one run: north and east on the ground, time rising. The own
// track and the target tracks are tubes; each target's safety circle sweeps a translucent
// cylinder (tilted by the target's motion, upright for a static target); the own track is in the
// danger colour wherever it lies inside a cylinder; translucent slices mark the key frames.

#include <optional>

#include "vochart/chart/palette.hpp"
#include "vochart/scene3d/scene.hpp"
#include "vochart/sim/result.hpp"

namespace vochart::scene3d {

struct SpacetimeOptions {
  int width_px = 1600;
  int height_px = 1200;
  /// Compass bearing of the camera from the encounter's centre. Default: the own ship's initial
  /// course + 160°, astern and a little to starboard, so the own track rises away from the eye
  /// and the lateral gaps to the targets it passes open up across the image. Looking straight
  /// down (elevation 90), 180: north up.
  std::optional<double> azimuth_deg;
  double elevation_deg = 24.0;  ///< of the camera above the ground, (0, 90]
  /// Vertical exaggeration: height of one minute in NM of the ground. Default: the run's
  /// duration as tall as the wider side of the ground.
  std::optional<double> vertical_nm_per_min;
  int supersample = 2;  ///< render k× larger and average down (anti-aliasing), 1..4
  bool show_legend = true;
};

/// Throws InputError naming the bad value (sizes 16..8192 px, elevation, exaggeration > 0).
void validate(const SpacetimeOptions& options);

/// How run coordinates map into the scene frame (x east NM, y north NM, z time).
struct SpacetimeScale {
  double vertical_nm_per_min = 1.0;
  Eigen::Vector3f point(double north_m, double east_m, double t_s) const;
  float height_of(double t_s) const;
};

/// The scale the builder uses for this run and these options.
SpacetimeScale spacetime_scale(const SimResult& result, const SpacetimeOptions& options);

/// The whole scene with a camera framing it, in the colours of `palette` (the chart palettes:
/// day, dusk, night, print). Needs at least two instants.
Scene build_spacetime_scene(const SimResult& result, const SpacetimeOptions& options,
                            const chart::Palette& palette);

}  // namespace vochart::scene3d
