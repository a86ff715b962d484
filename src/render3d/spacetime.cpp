#include "vochart/render3d/spacetime.hpp"

#include <mutex>

#include "vochart/core/errors.hpp"
#include "vochart/render3d/renderer.hpp"

namespace vochart::render3d {

namespace {

// OSMesa contexts are made and used one at a time in a process: callers on several threads (a
// batch draws many views) take turns under this lock. The context is made on first use and kept
// for views of the same size: making one and compiling its pipeline costs more than a frame.
std::mutex gl_mutex;

OffscreenRenderer& renderer_for(const scene3d::SpacetimeOptions& options) {
  static OffscreenRenderer* renderer = nullptr;  // kept for the process's life
  if (!renderer || renderer->width_px() != options.width_px ||
      renderer->height_px() != options.height_px ||
      renderer->supersample() != options.supersample) {
    delete renderer;
    renderer = nullptr;
    renderer = new OffscreenRenderer(options.width_px, options.height_px, options.supersample);
  }
  return *renderer;
}

}  // namespace

void prepare_spacetime(const scene3d::SpacetimeOptions& options) {
  require_available();
  scene3d::validate(options);
  const std::lock_guard lock(gl_mutex);
  renderer_for(options);
}

image::Raster render_spacetime_image(const SimResult& result,
                                     const scene3d::SpacetimeOptions& options,
                                     const chart::Palette& palette) {
  require_available();
  const scene3d::Scene scene = scene3d::build_spacetime_scene(result, options, palette);
  const std::lock_guard lock(gl_mutex);
  return renderer_for(options).render(scene);
}

std::string render_spacetime_png(const SimResult& result, const scene3d::SpacetimeOptions& options,
                                 const chart::Palette& palette, image::PngCompression compression) {
  return image::encode_png(render_spacetime_image(result, options, palette), compression);
}

}  // namespace vochart::render3d
