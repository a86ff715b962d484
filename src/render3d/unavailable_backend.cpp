// Compiled instead of the OSMesa context and the GL renderer when the build has no OSMesa
// (Drake's stub engine): everything links, and every entry point says why it cannot draw.
#include "vochart/core/errors.hpp"
#include "vochart/render3d/gl_context.hpp"
#include "vochart/render3d/renderer.hpp"

namespace vochart::render3d {

bool is_available() { return false; }

void require_available() { throw InputError(kUnavailableMessage); }

std::unique_ptr<GlContext> create_offscreen_context(int, int) {
  throw InputError(kUnavailableMessage);
}

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px, int supersample)
    : width_px_(width_px), height_px_(height_px), supersample_(supersample) {
  throw InputError(kUnavailableMessage);
}

OffscreenRenderer::~OffscreenRenderer() = default;

image::Raster OffscreenRenderer::render(const scene3d::Scene&) {
  throw InputError(kUnavailableMessage);
}

std::string OffscreenRenderer::renderer_name() const { return "none"; }

}  // namespace vochart::render3d
