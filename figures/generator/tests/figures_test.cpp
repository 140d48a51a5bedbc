// The figure generator: every figure is produced without error, is not blank and has the expected
// size; a few in SVG/PDF; the 3D projection agrees with fkine; bad input gives a clear error.
#include <cairo.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "dynlab/figures/figures.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "own_folder.hpp"
#include "shell_output.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

namespace {

figures::Context& context() {
  static figures::Context* ctx = new figures::Context(0.3);  // small 3D renders: the test stays fast
  return *ctx;
}

/// The test's own folder for what it writes, removed when the test exits.
fs::path out_dir() {
  static const test::OwnFolder dir("dynlab-figures-test");
  return dir.path;
}

struct PixelStats {
  int width = 0, height = 0;
  std::size_t colours = 0;
  double ink = 0;  ///< fraction of pixels that differ clearly from their row's background
};

PixelStats png_stats(const fs::path& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  PixelStats st;
  st.width = cairo_image_surface_get_width(s);
  st.height = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  std::set<std::uint32_t> colours;
  std::size_t ink = 0;
  for (int y = 0; y < st.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    const std::uint32_t bg = row[0];
    for (int x = 0; x < st.width; ++x) {
      const std::uint32_t p = row[x];
      if (colours.size() < 4096) colours.insert(p);
      int diff = 0;
      for (int shift : {0, 8, 16})
        diff = std::max(diff, std::abs(int((p >> shift) & 0xFF) - int((bg >> shift) & 0xFF)));
      if (diff > 40) ++ink;
    }
  }
  cairo_surface_destroy(s);
  st.colours = colours.size();
  st.ink = double(ink) / (double(st.width) * st.height);
  return st;
}

std::string head(const fs::path& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

}  // namespace

TEST_CASE("every figure is drawn as a PNG of the expected size, not blank") {
  auto& ctx = context();
  REQUIRE(figures::registry().size() >= 19);
  for (const auto& spec : figures::registry()) {
    INFO(spec.name);
    const fs::path path = figures::generate(ctx, spec.name, out_dir(), plot2d::Format::png);
    REQUIRE(fs::exists(path));
    const PixelStats st = png_stats(path);
    const auto [w, h] = figures::png_pixel_size(spec, ctx);
    CHECK(st.width == w);
    CHECK(st.height == h);
    CHECK(st.colours >= 8);
    CHECK(st.ink > 0.005);
    CHECK(st.ink < 0.9);
  }
}

TEST_CASE("figures in SVG and PDF, 3D as an image inside a PDF page") {
  auto& ctx = context();
  for (const char* name : {"rigid-body", "jtraj", "inertia-qn", "two-link-statics"}) {
    INFO(name);
    const fs::path svg = figures::generate(ctx, name, out_dir(), plot2d::Format::svg);
    CHECK(head(svg, 200).find("<svg") != std::string::npos);
    CHECK(fs::file_size(svg) > 2000);
    const fs::path pdf = figures::generate(ctx, name, out_dir(), plot2d::Format::pdf);
    CHECK(head(pdf, 5) == "%PDF-");
    CHECK(fs::file_size(pdf) > 2000);
  }
  const fs::path pdf = figures::generate(ctx, "puma-qn", out_dir(), plot2d::Format::pdf);
  CHECK(head(pdf, 5) == "%PDF-");
  CHECK(fs::file_size(pdf) > 10000);
}

TEST_CASE("the tool marker lands where fkine puts the tool point") {
  auto& ctx = context();
  for (const char* config : {"qn", "qr"}) {
    INFO(config);
    const render3d::Image image = figures::render_puma_pose(ctx, config, 320, 240);
    const VecX q = *ctx.puma().robot().configuration(config);
    const render3d::PixelPoint p = image.project(fkine(ctx.puma(), q).p);
    REQUIRE(p.inside(image.width(), image.height()));
    bool magenta = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const auto c = image.pixel(int(p.x) + dx, int(p.y) + dy);
        magenta = magenta || (c.r > 170 && c.g < 110 && c.b > 170);
      }
    CHECK(magenta);
  }
}

TEST_CASE("bad input gives a clear error") {
  auto& ctx = context();
  CHECK_THROWS_WITH(figures::find("puma-qx"), Catch::Contains("unknown figure 'puma-qx'"));
  CHECK_THROWS_AS(figures::generate(ctx, "nope", out_dir(), plot2d::Format::png),
                  figures::FigureError);
  CHECK_THROWS_WITH(figures::parse_format("gif"), Catch::Contains("unknown format 'gif'"));
  CHECK(figures::parse_format("PDF") == plot2d::Format::pdf);
  // A folder that cannot be created: below a regular file.
  const fs::path file = out_dir() / "a-file";
  std::ofstream(file) << "x";
  CHECK_THROWS_WITH(figures::generate(ctx, "rigid-body", file / "sub", plot2d::Format::png),
                    Catch::Contains("cannot create output folder"));
  if (::geteuid() != 0) {
    const fs::path ro = out_dir() / "read-only";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    CHECK_THROWS_WITH(figures::generate(ctx, "rigid-body", ro, plot2d::Format::png),
                      Catch::Contains("not writable"));
    fs::permissions(ro, fs::perms::owner_all);
  }
}

TEST_CASE("the figures executable: --list, exit code 2 on bad input") {
  const fs::path exe = fs::path(DYNLAB_BINARY_DIR) / "bin" / "figures";
  REQUIRE(fs::exists(exe));
  auto run = [&](const std::string& args) {
    const std::string cmd = exe.string() + " " + args + " >/dev/null 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run("--list") == 0);
  CHECK(run("--help") == 0);
  CHECK(run("--out " + out_dir().string() + " --only nope") == 2);
  CHECK(run("--out " + out_dir().string() + " --format gif") == 2);
  std::ofstream(out_dir() / "not-a-folder") << "x";  // each ctest entry is its own process
  CHECK(run("--out " + (out_dir() / "not-a-folder" / "x").string()) == 2);
  // --only takes a list, drawn in one run; one unknown name in it refuses the run before any is
  // drawn.
  const fs::path listed = out_dir() / "only-list";  // a folder no other test writes into
  CHECK(run("--out " + listed.string() + " --only friction-joint1,nope --format svg") == 2);
  CHECK_FALSE(fs::exists(listed / "friction-joint1.svg"));
  CHECK(run("--out " + listed.string() + " --only friction-joint1,jtraj --format svg") == 0);
  CHECK(fs::exists(listed / "friction-joint1.svg"));
  CHECK(fs::exists(listed / "jtraj.svg"));
}

TEST_CASE("figures --list --json names every figure of the registry, in order") {
  const fs::path exe = fs::path(DYNLAB_BINARY_DIR) / "bin" / "figures";
  REQUIRE(fs::exists(exe));
  int status = -1;
  const std::string out = dynlab::test::shell_output(exe.string() + " --list --json", &status);
  CHECK(status == 0);
  const nlohmann::json list = nlohmann::json::parse(out).at("figures");
  const auto& registry = figures::registry();
  REQUIRE(list.size() == registry.size());
  for (std::size_t i = 0; i < registry.size(); ++i) {
    CHECK(list[i].at("name").get<std::string>() == registry[i].name);
    CHECK(list[i].at("caption").get<std::string>() == registry[i].caption);
    CHECK(list[i].at("kind").get<std::string>() == (registry[i].kind == figures::Kind::plot ? "plot" : "render"));
  }
  // --json belongs to --list: alone it is a usage error (exit 2), and --list alone stays text.
  CHECK(WEXITSTATUS(std::system((exe.string() + " --json >/dev/null 2>&1").c_str())) == 2);
  CHECK(WEXITSTATUS(std::system((exe.string() + " --list | grep -q '^{' ").c_str())) == 1);
}

TEST_CASE("a 3D figure leaves no shader cache in the user's cache folder, and fills the one it is given") {
  // render3d switches Mesa's shader cache off unless the environment names it: a lecturer's
  // cache folder stays clean, and the suite's MESA_SHADER_CACHE_DIR is really used. Mesa puts its
  // cache under $XDG_CACHE_HOME when set (else the passwd entry's home, not $HOME).
  const fs::path exe = fs::path(DYNLAB_BINARY_DIR) / "bin" / "figures";
  REQUIRE(fs::exists(exe));
  const fs::path root = out_dir() / "shader-cache";
  fs::remove_all(root);
  fs::create_directories(root / "user-cache");
  const std::string figure = " --only box-inertia --format png >/dev/null 2>&1";
  const std::string clean = "env -u MESA_SHADER_CACHE_DIR -u MESA_SHADER_CACHE_DISABLE XDG_CACHE_HOME=" +
                            (root / "user-cache").string() + " ";
  CHECK(std::system((clean + exe.string() + " --out " + (root / "a").string() + figure).c_str()) == 0);
  CHECK(fs::exists(root / "a" / "box-inertia.png"));
  CHECK(fs::is_empty(root / "user-cache"));
  // What the check above guards against: Mesa left to itself writes there.
  CHECK(std::system(("env -u MESA_SHADER_CACHE_DIR MESA_SHADER_CACHE_DISABLE=false XDG_CACHE_HOME=" +
                     (root / "user-cache").string() + " " + exe.string() + " --out " + (root / "b").string() + figure)
                        .c_str()) == 0);
  CHECK_FALSE(fs::is_empty(root / "user-cache"));
  const fs::path cache = root / "suite-cache";
  CHECK(std::system((clean + "MESA_SHADER_CACHE_DIR=" + cache.string() + " " + exe.string() + " --out " +
                     (root / "c").string() + figure).c_str()) == 0);
  std::size_t files = 0;
  if (fs::exists(cache))
    for (const auto& e : fs::recursive_directory_iterator(cache)) files += e.is_regular_file();
  CHECK(files > 0);
}
