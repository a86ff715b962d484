#pragma once
// An offscreen OpenGL context behind one small interface (Drake's optional render engine).
// Today it is OSMesa; Mesa removed OSMesa in release 25.1, so an EGL surfaceless context
// (EGL_MESA_platform_surfaceless + a pbuffer-less FBO) will implement the same interface.
// A build without OSMesa links a stub whose creation throws a clear InputError.

#include <cstdint>
#include <memory>
#include <string>

namespace vochart::render3d {

#if defined(VOCHART_HAS_OSMESA) && VOCHART_HAS_OSMESA
inline constexpr bool kHasOsmesa = true;
#else
inline constexpr bool kHasOsmesa = false;
#endif

/// Whether this process can draw the 3D space-time view: the build has the GL backend and
/// libOSMesa loads (it is loaded by the first call, not at start-up).
bool is_available();
/// Returns when is_available(); else throws InputError saying why (no GL backend in the build,
/// or why libOSMesa would not load).
void require_available();

/// What require_available() throws when the build has no GL.
inline constexpr const char* kUnavailableMessage =
    "the 3D space-time view is unavailable: vochart was built without OSMesa";

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  /// Binds the context to this thread (GL's one piece of global state).
  virtual void make_current() = 0;
  /// The finished frame: RGBA8, width × height, bottom row first (GL's order).
  virtual const std::uint8_t* read_pixels() = 0;
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  virtual std::string renderer_name() const = 0;
};

/// A current offscreen context of the given size. Throws InputError when the build has no GL
/// backend, the size exceeds the backend's limit, or the driver refuses.
std::unique_ptr<GlContext> create_offscreen_context(int width_px, int height_px);

}  // namespace vochart::render3d
