#pragma once
// Pieces of the space-time scene shared by the builder's files (internal to scene3d).

#include <string>

#include "vochart/scene3d/palette.hpp"
#include "vochart/scene3d/spacetime_builder.hpp"

namespace vochart::scene3d {

/// The ground rectangle in NM (scene x east, y north), snapped outward to the grid step.
struct GroundRect {
  double east_min_nm = 0.0;
  double east_max_nm = 1.0;
  double north_min_nm = 0.0;
  double north_max_nm = 1.0;
  double grid_step_nm = 0.5;
  double wider_side_nm() const;
};

/// Everything the run covers (tracks and safety circles), padded and snapped.
GroundRect ground_rect(const SimResult& result);

/// Sizes on the output image scale with it (1 at 1600 × 1200).
float pixel_scale(const Scene& scene);

/// 1, 2 or 5 × 10^k closest to span / count.
double nice_step(double span, int count);

/// `value` with as many decimals as `step` needs; "−0" becomes "0".
std::string format_number(double value, double step);

/// Ground plane, chart grid, border, scale bar and the NM tick labels. Needs scene.camera.
void add_ground(Scene& scene, const GroundRect& ground, const SpacetimeColours& colours);

/// The vertical time axis at the ground corner leftmost on the screen, ticks and labels in min.
void add_time_axis(Scene& scene, const GroundRect& ground, const SpacetimeScale& scale,
                   double duration_s, const SpacetimeColours& colours);

/// Depth cues: every track's shadow on the ground, and per target the segment from the own ship
/// to it at its closest approach, with the distance, and drop lines from both ends to the ground.
void add_depth_cues(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                    const SpacetimeColours& colours);

}  // namespace vochart::scene3d

namespace vochart::scene3d {

/// Key frames closer in time than this fraction of the run share one slice and label.
inline constexpr double kKeyFrameMergeFraction = 0.01;

/// A target's name as the view writes it: its own, or "T1", "T2", … when it has none.
std::string target_name(const TargetSpec& target, std::size_t j);

/// A target's colour: ARPAT when it moves, DNGHL when static.
Rgba target_colour(const TargetSpec& target, const SpacetimeColours& colours, float alpha = 1.0f);

/// The own ship's and target j's positions at t_s, interpolated between recorded instants.
Eigen::Vector3f own_point_at(const SimResult& result, const SpacetimeScale& scale, double t_s);
Eigen::Vector3f target_point_at(const SimResult& result, const SpacetimeScale& scale, std::size_t j,
                                double t_s);

/// The own track as tubes, split where it enters or leaves a safety circle; the inside parts
/// are Role::Violation in the danger colour.
void add_own_track(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                   float tube_radius, const SpacetimeColours& colours);

/// Per target: its track tube and its swept safety cylinder with rings and silhouette lines.
void add_targets(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                 float tube_radius, const SpacetimeColours& colours);

/// Every ship's name above the end of its track, stacked where names would meet on the screen.
void add_track_names(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                     const SpacetimeColours& colours);

/// A translucent slice per distinct key-frame time, with the safety circles and the own position
/// on it. Frames closer in time than kKeyFrameMergeFraction of the run share one slice and one
/// label
/// ("(c, d)  12.3 min"); slice labels that would still meet on the screen are stacked.
void add_key_frames(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                    const GroundRect& ground, float tube_radius, const SpacetimeColours& colours);

/// Depth cues: every track's shadow on the ground, and per target the segment from the own ship
/// to it at its closest approach, with the distance, and drop lines from both ends to the ground.
void add_depth_cues(Scene& scene, const SimResult& result, const SpacetimeScale& scale,
                    const SpacetimeColours& colours);

}  // namespace vochart::scene3d
