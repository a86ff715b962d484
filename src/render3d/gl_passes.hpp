#pragma once
// The GL passes of OffscreenRenderer (internal; compiled only with OSMesa). Each expects a
// current context whose framebuffer is scene size × supersample.

#include "vochart/scene3d/scene.hpp"

namespace vochart::render3d {

/// Clears, then draws opaque meshes, lines, the translucent meshes back to front and last the
/// meshes marked over_translucent.
void draw_world(const scene3d::Scene& scene, int supersample);

}  // namespace vochart::render3d
