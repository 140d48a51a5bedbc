// The GL and OSMesa entry points of gl.hpp, filled from libOSMesa the first time a context is made.
#include "gl.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cstring>
#include <mutex>
#include <string>

#include "dynlab/render3d/renderer.hpp"

#ifndef DYNLAB_OSMESA_SONAME
#error \
    "DYNLAB_OSMESA_SONAME (libOSMesa's soname) comes from CMake: see cmake/DynlabDependencies.cmake"
#endif

namespace dynlab::render3d {

namespace gl {
#define DYNLAB_GL_DEFINE(name) decltype(&::gl##name) name = nullptr;
DYNLAB_GL_ENTRY_POINTS(DYNLAB_GL_DEFINE)
#undef DYNLAB_GL_DEFINE
}  // namespace gl

namespace osmesa {
#define DYNLAB_OSMESA_DEFINE(name) decltype(&::OSMesa##name) name = nullptr;
DYNLAB_OSMESA_ENTRY_POINTS(DYNLAB_OSMESA_DEFINE)
#undef DYNLAB_OSMESA_DEFINE
}  // namespace osmesa

namespace {

/// Every pointer, looked up before any of gl:: and osmesa:: is set.
struct EntryPoints {
#define DYNLAB_GL_MEMBER(name) decltype(&::gl##name) gl_##name = nullptr;
#define DYNLAB_OSMESA_MEMBER(name) decltype(&::OSMesa##name) OSMesa_##name = nullptr;
  DYNLAB_GL_ENTRY_POINTS(DYNLAB_GL_MEMBER)
  DYNLAB_OSMESA_ENTRY_POINTS(DYNLAB_OSMESA_MEMBER)
#undef DYNLAB_GL_MEMBER
#undef DYNLAB_OSMESA_MEMBER
};

/// `symbol` of the library `handle` into `pointer`; false when the library has no such symbol.
template <class Function>
bool look_up(void* handle, const char* symbol, Function& pointer) {
  void* address = ::dlsym(handle, symbol);
  if (!address) return false;
  // dlsym gives an object pointer; POSIX guarantees a function's address converts (memcpy, as the
  // cast between object and function pointers is only conditionally supported in C++).
  static_assert(sizeof pointer == sizeof address);
  std::memcpy(&pointer, &address, sizeof pointer);
  return true;
}

/// "" once gl:: and osmesa:: are filled from `soname`, else why not (and nothing is filled).
std::string load_from(const char* soname) {
  // RTLD_LOCAL: libOSMesa's symbols stay out of the global scope (nothing else may bind to them);
  // RTLD_NOW: an unresolvable library fails here, with a reason, not at a first draw.
  void* handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* reason = ::dlerror();
    return fmt::format(
        "render3d: cannot load libOSMesa (Mesa's offscreen OpenGL, which the 3D pictures are drawn "
        "with) by its soname {}: {}",
        soname, reason ? reason : "dlopen gives no reason");
  }
  EntryPoints e;
  std::string missing;
#define DYNLAB_LOOK_UP(prefix, name)                      \
  if (!look_up(handle, #prefix #name, e.prefix##_##name)) \
    missing += std::string(missing.empty() ? "" : ", ") + #prefix #name;
#define DYNLAB_GL_LOOK_UP(name) DYNLAB_LOOK_UP(gl, name)
#define DYNLAB_OSMESA_LOOK_UP(name) DYNLAB_LOOK_UP(OSMesa, name)
  DYNLAB_GL_ENTRY_POINTS(DYNLAB_GL_LOOK_UP)
  DYNLAB_OSMESA_ENTRY_POINTS(DYNLAB_OSMESA_LOOK_UP)
#undef DYNLAB_OSMESA_LOOK_UP
#undef DYNLAB_GL_LOOK_UP
#undef DYNLAB_LOOK_UP
  if (!missing.empty()) {
    ::dlclose(handle);
    return fmt::format("render3d: {} (libOSMesa) lacks the entry points {}", soname, missing);
  }
  // The library stays loaded for the life of the process (its llvmpipe threads, its contexts).
#define DYNLAB_GL_SET(name) gl::name = e.gl_##name;
#define DYNLAB_OSMESA_SET(name) osmesa::name = e.OSMesa_##name;
  DYNLAB_GL_ENTRY_POINTS(DYNLAB_GL_SET)
  DYNLAB_OSMESA_ENTRY_POINTS(DYNLAB_OSMESA_SET)
#undef DYNLAB_OSMESA_SET
#undef DYNLAB_GL_SET
  return "";
}

}  // namespace

void load_gl() {
  // The outcome is kept: a library that could not be loaded is not tried again at every picture.
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] { failure = load_from(DYNLAB_OSMESA_SONAME); });
  if (!failure.empty()) throw RenderError(failure);
}

}  // namespace dynlab::render3d
