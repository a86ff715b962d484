#include "gl_api.hpp"

#include <dlfcn.h>

#include <string>

#include "vochart/core/errors.hpp"
#include "vochart/render3d/gl_context.hpp"

namespace vochart::render3d {

namespace {

// The ABI Debian 12 ships, then the development link name.
constexpr const char* kLibraries[] = {"libOSMesa.so.8", "libOSMesa.so"};

struct Loaded {
  GlApi api;
  std::string error;  // empty when every entry point was found
};

template <class Function>
void find(void* library, const char* name, Function& slot, std::string& error) {
  slot = reinterpret_cast<Function>(dlsym(library, name));
  if (slot == nullptr && error.empty()) error = std::string("libOSMesa has no ") + name;
}

Loaded load() {
  Loaded out;
  void* library = nullptr;
  for (const char* name : kLibraries) {
    library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (library != nullptr) break;
    const char* why = dlerror();
    if (out.error.empty() && why != nullptr) out.error = why;
  }
  if (library == nullptr) {
    out.error = std::string("cannot load ") + kLibraries[0] + " (" + out.error + ")";
    return out;
  }
  out.error.clear();
  // Kept loaded for the process's life: GL state lives in it.
// NOLINTNEXTLINE(bugprone-macro-parentheses): `name` is a member name, not an expression
#define VOCHART_GL_LOAD(name) find(library, #name, out.api.name, out.error);
  VOCHART_GL_ENTRY_POINTS(VOCHART_GL_LOAD)
#undef VOCHART_GL_LOAD
  return out;
}

const Loaded& loaded() {
  static const Loaded once = load();
  return once;
}

}  // namespace

const GlApi& gl() {
  const Loaded& l = loaded();
  if (!l.error.empty())
    throw InputError(std::string("the 3D space-time view is unavailable: ") + l.error);
  return l.api;
}

bool is_available() { return loaded().error.empty(); }

void require_available() { gl(); }

}  // namespace vochart::render3d
