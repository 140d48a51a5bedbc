// Private: the one place GL is included. render3d calls GL and OSMesa through pointers, one per
// entry point it uses: gl::DrawArrays(...) is glDrawArrays, osmesa::MakeCurrent(...) is
// OSMesaMakeCurrent. load_gl() (called by every OffscreenContext before anything else) fills them,
// once per process, from libOSMesa opened by its soname (dlopen): nothing links libOSMesa, so a
// process that never draws never maps it nor the libLLVM it pulls in (~70 ms of CPU per process
// start). GL comes from libOSMesa ONLY (see figures/render3d/CMakeLists.txt): the pointers are
// looked up in libOSMesa's own handle, never in the process's global scope.
//
// Each pointer's type is its prototype's (decltype), so the GL headers type them, not this file:
// GL_GLEXT_PROTOTYPES (set by CMake, and here for any other build) makes glext.h declare every gl*
// entry point. Those prototypes are never defined in the link: calling glDrawArrays instead of
// gl::DrawArrays fails to link (undefined reference), so no call can bypass the loader.
// A new GL call: add its name (without "gl") to DYNLAB_GL_ENTRY_POINTS, then call gl::Name.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

// clang-format off
#define DYNLAB_GL_ENTRY_POINTS(X)                                                                  \
  X(ActiveTexture) X(AttachShader) X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer)            \
  X(BindTexture) X(BindVertexArray) X(BlendFuncSeparate) X(BlitFramebuffer) X(BufferData)          \
  X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(ColorMask) X(CompileShader) X(CreateProgram)  \
  X(CreateShader) X(CullFace) X(DeleteBuffers) X(DeleteFramebuffers) X(DeleteProgram)             \
  X(DeleteRenderbuffers) X(DeleteShader) X(DeleteTextures) X(DeleteVertexArrays) X(DepthFunc)      \
  X(DepthMask) X(Disable) X(DrawArrays) X(DrawBuffer) X(Enable) X(EnableVertexAttribArray)         \
  X(FramebufferRenderbuffer) X(FramebufferTexture2D) X(FrontFace) X(GenBuffers)                    \
  X(GenFramebuffers) X(GenRenderbuffers) X(GenTextures) X(GenVertexArrays) X(GetError)             \
  X(GetIntegerv) X(GetProgramInfoLog) X(GetProgramiv) X(GetShaderInfoLog) X(GetShaderiv)           \
  X(GetString) X(GetUniformLocation) X(LinkProgram) X(PixelStorei) X(PolygonOffset) X(ReadBuffer)  \
  X(ReadPixels) X(RenderbufferStorage) X(RenderbufferStorageMultisample) X(ShaderSource)           \
  X(TexImage2D) X(TexParameteri) X(Uniform1f) X(Uniform1i) X(Uniform3f) X(UniformMatrix4fv)        \
  X(UseProgram) X(VertexAttribPointer) X(Viewport)
#define DYNLAB_OSMESA_ENTRY_POINTS(X) X(CreateContextAttribs) X(DestroyContext) X(MakeCurrent)
// clang-format on

namespace dynlab::render3d {

namespace gl {
#define DYNLAB_GL_DECLARE(name) extern decltype(&::gl##name) name;
DYNLAB_GL_ENTRY_POINTS(DYNLAB_GL_DECLARE)
#undef DYNLAB_GL_DECLARE
}  // namespace gl

namespace osmesa {
#define DYNLAB_OSMESA_DECLARE(name) extern decltype(&::OSMesa##name) name;
DYNLAB_OSMESA_ENTRY_POINTS(DYNLAB_OSMESA_DECLARE)
#undef DYNLAB_OSMESA_DECLARE
}  // namespace osmesa

/// Opens libOSMesa (DYNLAB_OSMESA_SONAME) and fills gl:: and osmesa::, the first time it is called
/// in the process (std::call_once; later calls, from any thread, wait for it and find them filled).
/// Throws RenderError naming the library and dlerror()'s reason when it cannot be loaded or lacks
/// an entry point; then every pointer stays null and every later call throws the same sentence.
void load_gl();

}  // namespace dynlab::render3d
