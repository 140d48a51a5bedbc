// OffscreenContext: an OSMesa OpenGL 3.3 core context on a tiny buffer (the renderer draws into
// framebuffer objects of whatever size the image needs).
#include <fmt/format.h>

#include "dynlab/render3d/renderer.hpp"
#include "gl.hpp"
#include "shader_cache.hpp"

namespace dynlab::render3d {
namespace {
constexpr int buffer_side = 16;
}

OffscreenContext::OffscreenContext() {
  settle_shader_cache();
  const int attributes[] = {OSMESA_FORMAT,         OSMESA_RGBA,         OSMESA_DEPTH_BITS,   24,
                            OSMESA_STENCIL_BITS,   0,                   OSMESA_ACCUM_BITS,   0,
                            OSMESA_PROFILE,        OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION,
                            3,                     OSMESA_CONTEXT_MINOR_VERSION, 3,          0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!ctx) throw RenderError("OSMesa could not create an OpenGL 3.3 core context");
  context_ = ctx;
  buffer_ = std::make_unique<unsigned char[]>(buffer_side * buffer_side * 4);
  make_current();
  const GLubyte* version = glGetString(GL_VERSION);
  if (!version) {
    OSMesaDestroyContext(ctx);
    context_ = nullptr;
    throw RenderError(
        "OSMesa context gives no GL_VERSION: is libGL linked as well as libOSMesa? (link "
        "PkgConfig::OSMESA only)");
  }
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::make_current() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.get(), GL_UNSIGNED_BYTE,
                         buffer_side, buffer_side))
    throw RenderError("OSMesaMakeCurrent failed");
}

std::string OffscreenContext::renderer() const {
  const GLubyte* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "";
}

std::string OffscreenContext::version() const {
  const GLubyte* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "";
}

}  // namespace dynlab::render3d
