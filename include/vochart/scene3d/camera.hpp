#pragma once
// A perspective camera orbiting a target point, and the projection a renderer and the scene
// builder share (so labels and pixel tests land where GL draws). Column-major matrices as GL
// expects them; scene frame x east, y north, z up.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace vochart::scene3d {

struct Camera {
  Eigen::Vector3f target = Eigen::Vector3f::Zero();
  float distance = 10.0f;       ///< from target to eye, scene units
  float azimuth_deg = 215.0f;   ///< compass bearing of the eye seen from the target
  float elevation_deg = 25.0f;  ///< of the eye above the target's horizontal plane
  float vertical_fov_deg = 30.0f;
  float near_distance = 0.1f;
  float far_distance = 100.0f;

  Eigen::Vector3f eye() const;
  /// Unit vectors of the image plane in the scene frame: right and up on the screen.
  Eigen::Vector3f right() const;
  Eigen::Vector3f up() const;
  Eigen::Matrix4f view() const;
  Eigen::Matrix4f projection(float aspect) const;
};

struct ScreenPoint {
  Eigen::Vector2f px = Eigen::Vector2f::Zero();  ///< x right, y down, pixel centres at .5
  float ndc_depth = 0.0f;                        ///< −1 near .. 1 far
  bool in_front = false;                         ///< in front of the eye
};

/// Where a scene point lands on an image of width × height pixels.
ScreenPoint project(const Camera& camera, int width_px, int height_px,
                    const Eigen::Vector3f& point);

/// Free space kept around a framed box, as fractions of the image width (left, right) and
/// height (top, bottom), for labels and the legend.
struct FrameMargins {
  float left = 0.1f;
  float right = 0.1f;
  float top = 0.1f;
  float bottom = 0.1f;
};

/// A camera at the given azimuth and elevation whose view holds `box` inside the margins.
Camera frame_box(const Eigen::AlignedBox3f& box, float azimuth_deg, float elevation_deg,
                 float aspect, const FrameMargins& margins);

}  // namespace vochart::scene3d
