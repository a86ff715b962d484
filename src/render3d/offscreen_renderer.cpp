#include <string>

#include "gl_passes.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/render3d/renderer.hpp"
#include "vochart/render3d/supersample.hpp"
#include "vochart/render3d/text_overlay.hpp"

namespace vochart::render3d {

OffscreenRenderer::OffscreenRenderer(int width_px, int height_px, int supersample)
    : width_px_(width_px), height_px_(height_px), supersample_(supersample) {
  if (supersample < 1 || supersample > 4) {
    throw InputError("offscreen renderer: supersample = " + std::to_string(supersample) +
                     " is out of range (1..4)");
  }
  context_ = create_offscreen_context(width_px * supersample, height_px * supersample);
}

OffscreenRenderer::~OffscreenRenderer() = default;

image::Raster OffscreenRenderer::render(const scene3d::Scene& scene) {
  if (scene.width_px != width_px_ || scene.height_px != height_px_) {
    throw InputError("offscreen renderer: the scene is " + std::to_string(scene.width_px) + " x " +
                     std::to_string(scene.height_px) + " px, the renderer " +
                     std::to_string(width_px_) + " x " + std::to_string(height_px_) + " px");
  }
  context_->make_current();
  draw_world(scene, supersample_);
  image::Raster frame;
  downsample(context_->read_pixels(), width_px_, height_px_, supersample_, frame);
  // Text is drawn at the output size, where Cairo anti-aliases it itself.
  composite(draw_overlay(scene), frame);
  return frame;
}

std::string OffscreenRenderer::renderer_name() const { return context_->renderer_name(); }

}  // namespace vochart::render3d
