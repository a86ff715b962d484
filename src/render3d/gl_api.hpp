#pragma once
// The GL and OSMesa entry points the backend calls, looked up in libOSMesa when the 3D view is
// first drawn instead of linked: libOSMesa brings LLVM, whose loading and relocation cost every
// process 55 ms, also the many that draw no 3D view, and a machine without the library can
// still run everything else.
#include <GL/gl.h>
#include <GL/osmesa.h>

// Every entry point used, once: the table's members and its loader are made from this list
// (kept out of clang-format, which re-indents a macro of this shape on every run).
// clang-format off
#define VOCHART_GL_ENTRY_POINTS(X) \
  X(OSMesaCreateContextExt) X(OSMesaDestroyContext) X(OSMesaGetCurrentContext) \
  X(OSMesaGetIntegerv) X(OSMesaMakeCurrent) X(glBlendFunc) X(glClear) X(glClearColor) \
  X(glClearDepth) X(glColor4f) X(glColorMaterial) X(glColorPointer) X(glDepthFunc) \
  X(glDepthMask) X(glDisable) X(glDisableClientState) X(glDrawArrays) X(glEnable) \
  X(glEnableClientState) X(glFinish) X(glGetString) X(glLightModelfv) X(glLightModeli) \
  X(glLightfv) X(glLineWidth) X(glLoadIdentity) X(glLoadMatrixf) X(glMaterialf) X(glMaterialfv) \
  X(glMatrixMode) X(glNormalPointer) X(glPolygonOffset) X(glShadeModel) X(glVertexPointer) \
  X(glViewport)
// clang-format on

namespace vochart::render3d {

struct GlApi {
// `name` is a declarator here and cannot be parenthesised.
// NOLINTNEXTLINE(bugprone-macro-parentheses)
#define VOCHART_GL_MEMBER(name) decltype(&::name) name = nullptr;
  VOCHART_GL_ENTRY_POINTS(VOCHART_GL_MEMBER)
#undef VOCHART_GL_MEMBER
};

/// The entry points, loaded on the first call (once per process, thread-safe). InputError
/// naming the library and the loader's reason when it cannot be loaded.
const GlApi& gl();

}  // namespace vochart::render3d
