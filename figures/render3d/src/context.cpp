// OffscreenContext: an OSMesa OpenGL 3.3 core context on a tiny buffer (the renderer draws into
// framebuffer objects of whatever size the image needs). The first one made loads libOSMesa
// (gl.hpp: load_gl).
#include <fmt/format.h>

#include "dynlab/render3d/renderer.hpp"
#include "gl.hpp"
#include "shader_cache.hpp"

namespace dynlab::render3d {
namespace {
constexpr int buffer_side = 16;
}

OffscreenContext::OffscreenContext() {
  settle_shader_cache();  // before Mesa is loaded and reads its environment
  load_gl();  // throws RenderError when libOSMesa cannot be loaded
  const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA,         OSMESA_DEPTH_BITS,   24,
                            OSMESA_STENCIL_BITS,   0,                   OSMESA_ACCUM_BITS,   0,
                            OSMESA_PROFILE,        OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                            3,                     OSMESA_CONTEXT_MINOR_VERSION, 3,          0};
  OSMesaContext ctx = osmesa::CreateContextAttribs(attributes, nullptr);
  if (!ctx) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
  context_ = ctx;
  buffer_ = std::make_unique<unsigned char[]>(buffer_side * buffer_side * 4);
  make_current();
  const GLubyte* version = gl::GetString(GL_VERSION);
  if (!version) {
    osmesa::DestroyContext(ctx);
    context_ = nullptr;
    throw RenderError(
        "OSMesa context gives no GL_VERSION: GL must come from libOSMesa only (gl.hpp), never "
        "libGL");
  }
}

OffscreenContext::~OffscreenContext() {
  if (context_) osmesa::DestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::make_current() {
  if (!osmesa::MakeCurrent(static_cast<OSMesaContext>(context_), buffer_.get(), GL_UNSIGNED_BYTE,
                           buffer_side, buffer_side))
    throw RenderError("OSMesaMakeCurrent failed");
}

std::string OffscreenContext::renderer() const {
  const GLubyte* s = gl::GetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string OffscreenContext::version() const {
  const GLubyte* s = gl::GetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace dynlab::render3d
