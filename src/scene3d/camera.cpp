#include "vochart/scene3d/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace vochart::scene3d {
namespace {

constexpr float kDegToRad = std::numbers::pi_v<float> / 180.0f;

Eigen::Vector3f eye_direction(float azimuth_deg, float elevation_deg) {
  const float az = azimuth_deg * kDegToRad;
  const float el = elevation_deg * kDegToRad;
  return {std::sin(az) * std::cos(el), std::cos(az) * std::cos(el), std::sin(el)};
}

std::array<Eigen::Vector3f, 8> corners(const Eigen::AlignedBox3f& box) {
  std::array<Eigen::Vector3f, 8> out;
  for (int i = 0; i < 8; ++i)
    out[static_cast<std::size_t>(i)] = box.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i));
  return out;
}

}  // namespace

Eigen::Vector3f Camera::eye() const {
  return target + distance * eye_direction(azimuth_deg, elevation_deg);
}

// From the azimuth alone: forward × up-axis normalised is the same vector at every elevation
// below 90°, and this stays defined looking straight down, where that cross product vanishes.
// Top-down, the screen's up is then the bearing away from the eye's azimuth, the limit of the
// oblique views.
Eigen::Vector3f Camera::right() const {
  const float az = azimuth_deg * kDegToRad;
  return {-std::cos(az), std::sin(az), 0.0f};
}

Eigen::Vector3f Camera::up() const {
  const Eigen::Vector3f forward = -eye_direction(azimuth_deg, elevation_deg);
  return right().cross(forward);
}

Eigen::Matrix4f Camera::view() const {
  const Eigen::Vector3f r = right();
  const Eigen::Vector3f u = up();
  const Eigen::Vector3f back = eye_direction(azimuth_deg, elevation_deg);
  const Eigen::Vector3f e = eye();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = back.transpose();
  m(0, 3) = -r.dot(e);
  m(1, 3) = -u.dot(e);
  m(2, 3) = -back.dot(e);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float f = 1.0f / std::tan(0.5f * vertical_fov_deg * kDegToRad);
  const float n = near_distance;
  const float fa = far_distance;
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (fa + n) / (n - fa);
  m(2, 3) = 2.0f * fa * n / (n - fa);
  m(3, 2) = -1.0f;
  return m;
}

ScreenPoint project(const Camera& camera, int width_px, int height_px,
                    const Eigen::Vector3f& point) {
  const float aspect = static_cast<float>(width_px) / static_cast<float>(height_px);
  const Eigen::Vector4f clip = camera.projection(aspect) * camera.view() * point.homogeneous();
  ScreenPoint out;
  out.in_front = clip.w() > 0.0f;
  const float w = std::abs(clip.w()) > 1e-12f ? clip.w() : 1e-12f;
  const Eigen::Vector3f ndc = clip.head<3>() / w;
  out.px = {(ndc.x() + 1.0f) * 0.5f * static_cast<float>(width_px),
            (1.0f - ndc.y()) * 0.5f * static_cast<float>(height_px)};
  out.ndc_depth = ndc.z();
  return out;
}

Camera frame_box(const Eigen::AlignedBox3f& box, float azimuth_deg, float elevation_deg,
                 float aspect, const FrameMargins& margins) {
  Camera camera;
  camera.azimuth_deg = azimuth_deg;
  camera.elevation_deg = elevation_deg;
  camera.target = box.center();
  const float size = std::max(box.diagonal().norm(), 1e-6f);
  camera.distance = 2.0f * size;
  const float tan_y = std::tan(0.5f * camera.vertical_fov_deg * kDegToRad);
  const float tan_x = tan_y * aspect;
  // The free window in normalised device coordinates, and its centre.
  const float x_lo = -1.0f + 2.0f * margins.left;
  const float x_hi = 1.0f - 2.0f * margins.right;
  const float y_lo = -1.0f + 2.0f * margins.bottom;
  const float y_hi = 1.0f - 2.0f * margins.top;
  const auto points = corners(box);
  // Fixed-point iteration: scale the distance by how much the projection overflows the window,
  // then slide the target so the projection is centred. Converges in a few rounds.
  for (int round = 0; round < 12; ++round) {
    const Eigen::Vector3f e = camera.eye();
    const Eigen::Vector3f r = camera.right();
    const Eigen::Vector3f u = camera.up();
    const Eigen::Vector3f back = (e - camera.target).normalized();
    float min_x = std::numeric_limits<float>::max(), max_x = -min_x;
    float min_y = min_x, max_y = -min_x;
    for (const auto& p : points) {
      const Eigen::Vector3f rel = p - e;
      const float depth = std::max(-rel.dot(back), 1e-6f);
      const float x = rel.dot(r) / (depth * tan_x);
      const float y = rel.dot(u) / (depth * tan_y);
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
    const float overflow =
        std::max((max_x - min_x) / (x_hi - x_lo), (max_y - min_y) / (y_hi - y_lo));
    const float shift_x = 0.5f * (min_x + max_x) - 0.5f * (x_lo + x_hi);
    const float shift_y = 0.5f * (min_y + max_y) - 0.5f * (y_lo + y_hi);
    camera.target +=
        r * (shift_x * camera.distance * tan_x) + u * (shift_y * camera.distance * tan_y);
    camera.distance *= overflow;
  }
  float nearest = std::numeric_limits<float>::max(), farthest = 0.0f;
  const Eigen::Vector3f e = camera.eye();
  const Eigen::Vector3f back = (e - camera.target).normalized();
  for (const auto& p : points) {
    const float depth = -(p - e).dot(back);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
  camera.near_distance = std::max(0.5f * nearest, 1e-3f * size);
  camera.far_distance = 2.0f * farthest + size;
  return camera;
}

}  // namespace vochart::scene3d
