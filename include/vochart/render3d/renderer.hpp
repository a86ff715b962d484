#pragma once
// Draws an abstract scene (scene3d/) with legacy fixed-function GL into an offscreen context:
// opaque meshes, lines, translucent meshes sorted back to front. Anti-aliasing by
// supersampling: the context is `supersample` times larger and the frame is averaged down.
// Labels, title and legend are then drawn with Cairo at the output size and blended on top.

#include <memory>
#include <string>

#include "vochart/image/raster.hpp"
#include "vochart/render3d/gl_context.hpp"
#include "vochart/scene3d/scene.hpp"

namespace vochart::render3d {

class OffscreenRenderer {
 public:
  /// Creates the context. Throws InputError when the build has no GL (kHasOsmesa false) or the
  /// context cannot be made.
  OffscreenRenderer(int width_px, int height_px, int supersample = 2);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// One frame. The scene's size must equal the renderer's (InputError otherwise).
  image::Raster render(const scene3d::Scene& scene);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  int supersample() const { return supersample_; }
  std::string renderer_name() const;

 private:
  std::unique_ptr<GlContext> context_;
  int width_px_;
  int height_px_;
  int supersample_;
};

}  // namespace vochart::render3d
