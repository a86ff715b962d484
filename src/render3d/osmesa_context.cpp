// The OSMesa implementation of GlContext: Mesa renders (llvmpipe here) into a buffer we own.
#include <string>

#include "gl_api.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/image/large_buffer.hpp"
#include "vochart/render3d/gl_context.hpp"

namespace vochart::render3d {
namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(int width_px, int height_px) : width_px_(width_px), height_px_(height_px) {
    // RGBA, 16-bit depth (the scene spans a small depth range; 24 bits cost a quarter of the
    // frame on llvmpipe), no stencil or accumulation.
    context_ = gl().OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, nullptr);
    if (context_ == nullptr) throw InputError("OSMesa: could not create an offscreen GL context");
    // Not zero-filled: every frame starts with glClear.
    buffer_.resize(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4);
    make_current();
    GLint max_width = 0, max_height = 0;
    gl().OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_width);
    gl().OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_height);
    if (width_px > max_width || height_px > max_height) {
      gl().OSMesaDestroyContext(context_);
      throw InputError("OSMesa: a " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                       " px buffer exceeds the driver's limit of " + std::to_string(max_width) +
                       " x " + std::to_string(max_height));
    }
  }
  ~OsmesaContext() override {
    // Unbind first, so a later context at the same address is not taken for this one.
    if (gl().OSMesaGetCurrentContext() == context_)
      gl().OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    gl().OSMesaDestroyContext(context_);
  }
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }

  void make_current() override {
    // Re-binding the same buffer makes Mesa rebuild and clear its framebuffer: skip it.
    if (gl().OSMesaGetCurrentContext() == context_) return;
    if (gl().OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_px_, height_px_) ==
        GL_FALSE) {
      throw InputError("OSMesa: could not make the " + std::to_string(width_px_) + " x " +
                       std::to_string(height_px_) + " px context current");
    }
  }

  const std::uint8_t* read_pixels() override {
    gl().glFinish();  // OSMesa renders straight into buffer_, bottom row first
    return buffer_.data();
  }

  std::string renderer_name() const override {
    const auto* name = reinterpret_cast<const char*>(gl().glGetString(GL_RENDERER));
    return name != nullptr ? name : "unknown";
  }

 private:
  int width_px_;
  int height_px_;
  OSMesaContext context_ = nullptr;
  image::LargeBuffer buffer_;
};

}  // namespace

std::unique_ptr<GlContext> create_offscreen_context(int width_px, int height_px) {
  if (width_px <= 0 || height_px <= 0) {
    throw InputError("offscreen GL context: size " + std::to_string(width_px) + " x " +
                     std::to_string(height_px) + " px is empty");
  }
  return std::make_unique<OsmesaContext>(width_px, height_px);
}

}  // namespace vochart::render3d
