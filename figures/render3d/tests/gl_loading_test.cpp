// render3d loads libOSMesa the first time it draws, not at process start (src/gl.hpp): a process
// that has not drawn maps neither libOSMesa nor the libLLVM it pulls in (~70 ms of CPU at every
// start of the grader, the lessons, the test programs); once a Renderer has rendered, both are
// mapped. Where libOSMesa cannot be loaded, making a context is a RenderError that names the
// library and gives dlerror()'s reason, every time, and loads nothing.
//
// Each check needs a process that has drawn nothing yet, whatever ran before it: the test runs
// itself again in a fresh copy of this program (tests/fresh_process.hpp), which checks and prints
// what it found in its own /proc/self/maps; the test reads those lines.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "dynlab/render3d/render3d.hpp"
#include "fresh_process.hpp"

using namespace dynlab;
using namespace dynlab::render3d;
namespace fs = std::filesystem;

namespace {

/// Whether a file whose name starts with `stem` is mapped into this process.
bool mapped(const std::string& stem) {
  std::ifstream maps("/proc/self/maps");
  REQUIRE(maps);
  for (std::string line; std::getline(maps, line);) {
    const std::size_t slash = line.rfind('/');
    if (slash != std::string::npos && line.compare(slash + 1, stem.size(), stem) == 0) return true;
  }
  return false;
}

std::string libraries_mapped() {
  return std::string("libOSMesa ") + (mapped("libOSMesa") ? "yes" : "no") + ", libLLVM " +
         (mapped("libLLVM") ? "yes" : "no");
}

Image tiny_picture(Renderer& renderer) {
  Scene scene;
  scene.add_marker(Vec3(0, 0, 0.5), 0.1);
  RenderOptions o;
  o.width = o.height = 32;
  o.samples = 1;
  o.shadows = o.ground = false;
  return renderer.render(scene, o);
}

}  // namespace

TEST_CASE("libOSMesa and its libLLVM are mapped only once a Renderer has rendered",
          "[render3d][loading]") {
  if (test::in_fresh_process()) {
    const std::string at_start = libraries_mapped();
    std::cout << "at start: " << at_start << "\n";
    Renderer renderer;
    const Image img = tiny_picture(renderer);
    const std::string after = libraries_mapped();
    std::cout << "after a render: " << after << " (" << img.width() << "x" << img.height() << ")\n";
    CHECK(at_start == "libOSMesa no, libLLVM no");
    CHECK(after == "libOSMesa yes, libLLVM yes");
    return;
  }
  int status = -1;
  const std::string out = test::run_in_fresh_process("", &status);
  INFO(out);
  REQUIRE(status == 0);
  CHECK_THAT(out, Catch::Contains("at start: libOSMesa no, libLLVM no\n"));
  CHECK_THAT(out, Catch::Contains("after a render: libOSMesa yes, libLLVM yes (32x32)\n"));
}

TEST_CASE("without a loadable libOSMesa a context is a RenderError naming it and dlerror's reason",
          "[render3d][loading]") {
  if (test::in_fresh_process()) {
    for (int attempt = 1; attempt <= 2; ++attempt) {  // the failure is kept, not forgotten
      try {
        Renderer renderer;
        std::cout << "attempt " << attempt << ": a renderer\n";
      } catch (const RenderError& e) {
        std::cout << "attempt " << attempt << ": RenderError: " << e.what() << "\n";
      }
    }
    std::cout << "then: " << libraries_mapped() << "\n";
    CHECK_THROWS_AS(OffscreenContext(), RenderError);
    return;
  }
  // A file by libOSMesa's soname that is no library, first on the loader's search path.
  const fs::path dir =
      fs::temp_directory_path() / ("dynlab-no-osmesa-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fake = dir / DYNLAB_OSMESA_SONAME;
  std::ofstream(fake) << "not a library\n";
  int status = -1;
  const std::string out =
      test::run_in_fresh_process("LD_LIBRARY_PATH=" + test::shell_quoted(dir.string()), &status);
  fs::remove_all(dir);
  INFO(out);
  REQUIRE(status == 0);
  const std::string sentence =
      std::string(
          "RenderError: render3d: cannot load libOSMesa (Mesa's offscreen OpenGL, "
          "which the 3D pictures are drawn with) by its soname ") +
      DYNLAB_OSMESA_SONAME + ": " + fake.string() + ": ";  // then dlerror's reason
  CHECK_THAT(out, Catch::Contains("attempt 1: " + sentence));
  CHECK_THAT(out, Catch::Contains("attempt 2: " + sentence));
  CHECK_THAT(out, Catch::Contains("then: libOSMesa no, libLLVM no\n"));
}
