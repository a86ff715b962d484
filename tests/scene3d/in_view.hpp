#pragma once
// A check shared by the scene3d tests: the whole scene lies in front of the camera and inside
// the image.

#include <catch2/catch.hpp>

#include "vochart/scene3d/camera.hpp"
#include "vochart/scene3d/scene.hpp"

namespace vochart::test {

/// Every corner of the scene's bounds projects in front of `camera`, within the image.
inline void check_scene_in_view(const scene3d::Camera& camera, const scene3d::Scene& scene) {
  for (int i = 0; i < 8; ++i) {
    const auto corner = scene.bounds.corner(static_cast<Eigen::AlignedBox3f::CornerType>(i));
    const scene3d::ScreenPoint p =
        scene3d::project(camera, scene.width_px, scene.height_px, corner);
    INFO("corner " << i << " at " << p.px.transpose());
    CHECK(p.in_front);
    CHECK(p.px.x() >= 0.0f);
    CHECK(p.px.x() <= static_cast<float>(scene.width_px));
    CHECK(p.px.y() >= 0.0f);
    CHECK(p.px.y() <= static_cast<float>(scene.height_px));
  }
}

}  // namespace vochart::test
