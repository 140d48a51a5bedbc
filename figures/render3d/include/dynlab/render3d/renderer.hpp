// The offscreen renderer: OSMesa (Mesa's llvmpipe, on the CPU; no display, no GPU) drawing a
// Scene into a 4x multisampled framebuffer, with hemispheric ambient + key + fill lighting, a
// soft shadow map, a fading ground grid and a slide / print background.
//
// Example:
//   Model puma(load_robot("puma560").robot);
//   Scene scene;
//   RobotStyle style;
//   style.frames = frames_tool;
//   scene.add_robot(puma, *puma.robot().configuration("qn"), style);
//   Renderer renderer;                               // one per thread; reuse it (shaders compile once)
//   Image image = renderer.render(scene, RenderOptions{});
//   image.write_png("/tmp/puma_qn.png");
//
// Mesa would keep a shader cache under ~/.cache: the first context switches it off unless the
// environment decides (MESA_SHADER_CACHE_DISABLE, or a folder in MESA_SHADER_CACHE_DIR, as the
// test suite gives), so that no tool leaves a trace there.
//
// Cost (2 shared cores, llvmpipe): the first frame compiles the shaders (a few hundred ms); each
// later 1024x768 4x MSAA frame of an arm takes well under a second (see tests/render_test.cpp).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "dynlab/render3d/camera.hpp"
#include "dynlab/render3d/image.hpp"
#include "dynlab/render3d/scene.hpp"

namespace dynlab::render3d {

/// Loading libOSMesa, context creation, GL or framebuffer failures.
class RenderError : public std::runtime_error {
 public:
  explicit RenderError(const std::string& message) : std::runtime_error(message) {}
};

/// An OSMesa OpenGL 3.3 core context, current on the creating thread while it lives (RAII).
/// Rendering goes to framebuffer objects, so the context's own buffer is tiny. The first context
/// of a process loads libOSMesa (dlopen; nothing links it, so a process that never draws never
/// maps it).
/// Example:
///   OffscreenContext gl;            // throws RenderError if libOSMesa cannot be loaded or make a context
///   std::string who = gl.renderer();  // "llvmpipe (LLVM 15.0.6, 256 bits)"
class OffscreenContext {
 public:
  OffscreenContext();
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Makes this context current on the calling thread again.
  /// Example: `gl.make_current();`
  void make_current();
  /// GL_RENDERER and GL_VERSION of the context.
  /// Example: `std::cout << gl.renderer() << ", " << gl.version();`
  std::string renderer() const;
  std::string version() const;

 private:
  void* context_ = nullptr;  // OSMesaContext
  std::unique_ptr<unsigned char[]> buffer_;
};

enum class Background {
  white,           ///< plain white: print
  light_gradient,  ///< white at the top to a light cool grey at the bottom: slides
};

/// What automatic framing fits.
enum class FitTo {
  reach,  ///< everything each robot can reach (the same framing at every configuration)
  scene,  ///< the drawn geometry only (tighter)
};

struct RenderOptions {
  int width = 1024, height = 768;
  ViewPreset view = ViewPreset::isometric;
  /// An explicit camera replaces the preset; render() throws ViewError when the robots' links
  /// do not all fit in its view.
  std::optional<Camera> camera;
  FitTo fit = FitTo::reach;
  bool orthographic = false;  ///< for presets: orthographic instead of a 30-degree perspective
  double margin = 0.04;       ///< fraction of the image kept free on each side (presets)
  Background background = Background::light_gradient;
  bool ground = true;   ///< the ground plane (fading out), receiving shadows
  bool grid = true;     ///< grid lines on the ground
  bool shadows = true;
  int samples = 4;      ///< multisampling (1 = none)
};

/// The camera render() uses for this scene and these options: the explicit camera (checked:
/// throws ViewError "the model's links would not fit the view: ..." when some link lies outside
/// the image or behind the eye), or the preset framed to fit.
/// Example: `Camera cam = camera_for(scene, options); PixelPoint p = project(cam, 1024, 768, x);`
Camera camera_for(const Scene& scene, const RenderOptions& options);

class Renderer {
 public:
  /// Creates the offscreen context and compiles the shaders. Throws RenderError.
  /// Example: `Renderer renderer;  // keep it: every render() after the first is fast`
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders the scene. Deterministic: the same scene and options give the same pixels.
  /// Throws ViewError (camera) or RenderError (sizes beyond the GL limits, GL failures).
  /// Example: `RenderOptions o; o.width = 1600; o.height = 1200; Image img = r.render(scene, o);`
  Image render(const Scene& scene, const RenderOptions& options = {});

  /// The context it draws with. Example: `renderer.context().renderer()` is "llvmpipe (...)".
  const OffscreenContext& context() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dynlab::render3d
