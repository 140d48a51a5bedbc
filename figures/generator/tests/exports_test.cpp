// Publication exports: --dpi and --width set the raster size of 2D and 3D figures; SVG and PDF
// keep their text as text (pdftotext finds it; the SVG has <text> elements); a 3D figure's
// SVG/PDF page is its print size with the render embedded at the requested resolution; bad
// values are a clear error with exit code 2.
#include <cairo.h>
#include <sys/wait.h>

#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include "dynlab/figures/figures.hpp"
#include "own_folder.hpp"
#include "shell_output.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

using dynlab::test::shell_output;

namespace {

figures::Context& export_context() {
  static figures::Context* ctx = new figures::Context(0.3);
  return *ctx;
}

/// The test's own folder for what it writes, removed when the test exits.
fs::path export_dir() {
  static const test::OwnFolder dir("dynlab-exports-test");
  return dir.path;
}

std::pair<int, int> png_size(const fs::path& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  std::pair<int, int> size{cairo_image_surface_get_width(s), cairo_image_surface_get_height(s)};
  cairo_surface_destroy(s);
  return size;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool have(const char* tool) {
  return std::system((std::string("command -v ") + tool + " >/dev/null 2>&1").c_str()) == 0;
}

}  // namespace

TEST_CASE("figures --dpi and --width set the PNG size of 2D and 3D figures", "[figures][exports]") {
  figures::Context& ctx = export_context();
  const figures::FigureSpec& plot = figures::find("jtraj");
  figures::ExportOptions at300;
  at300.dpi = 300;
  auto [w, h] = png_size(figures::generate(ctx, "jtraj", export_dir(), plot2d::Format::png, at300));
  CHECK(w == static_cast<int>(std::ceil(plot.size.width * 300 / 72 - 1e-6)));
  CHECK(h == static_cast<int>(std::ceil(plot.size.height * 300 / 72 - 1e-6)));
  // A 3D figure at 300 dpi: its print width in inches times 300 pixels.
  auto [rw, rh] = png_size(figures::generate(ctx, "puma-qn", export_dir(), plot2d::Format::png, at300));
  CHECK(rw == static_cast<int>(std::lround(figures::render_print_width_pt / 72 * 300)));
  CHECK(rh == static_cast<int>(std::lround(rw * 768.0 / 1024)));
  CHECK(ctx.scale_3d() == Approx(0.3));  // the context's own scale is restored

  figures::ExportOptions wide;
  wide.width_px = figures::parse_width("120mm", 300);
  CHECK(*wide.width_px == Approx(120 / 25.4 * 300).epsilon(1e-12));
  auto [mw, mh] = png_size(figures::generate(ctx, "friction-joint1", export_dir(), plot2d::Format::png, wide));
  CHECK(std::abs(mw - *wide.width_px) <= 1);
  wide.width_px = figures::parse_width("640px", 144);
  CHECK(png_size(figures::generate(ctx, "puma-qz", export_dir(), plot2d::Format::png, wide)).first == 640);
  CHECK(figures::parse_width("640", 144) == 640);
  CHECK(figures::parse_dpi("600") == 600);
}

TEST_CASE("bad --dpi and --width values are refused, naming the value", "[figures][exports]") {
  for (const char* bad : {"0", "-72", "abc", "72dpi", "1e6", ""})
    CHECK_THROWS_WITH(figures::parse_dpi(bad), Catch::Matchers::Contains(std::string("'") + bad + "'"));
  for (const char* bad : {"12cm", "-5px", "0", "px", "99999", "1mm", "wide"})
    CHECK_THROWS_WITH(figures::parse_width(bad, 144), Catch::Matchers::Contains(std::string("'") + bad + "'"));
  const fs::path exe = fs::path(DYNLAB_BINARY_DIR) / "bin" / "figures";
  REQUIRE(fs::exists(exe));
  auto run = [&](const std::string& args) {
    const int status = std::system((exe.string() + " --out " + export_dir().string() +
                                    " --only jtraj " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  CHECK(run("--dpi 0") == 2);
  CHECK(run("--width 12cm") == 2);
  CHECK(run("--dpi 200 --width 50mm") == 0);
}

TEST_CASE("SVG and PDF keep their text as text, a 3D page is its print size", "[figures][exports]") {
  figures::Context& ctx = export_context();
  const std::string svg = read_all(figures::generate(ctx, "friction-joint1", export_dir(), plot2d::Format::svg));
  CHECK(svg.find("<text") != std::string::npos);
  CHECK(svg.find(">viscous</text>") != std::string::npos);
  const std::string svg3d = read_all(figures::generate(ctx, "puma-qn", export_dir(), plot2d::Format::svg));
  CHECK(svg3d.find("Puma 560 at q") != std::string::npos);
  CHECK(svg3d.find("<image") != std::string::npos);

  if (!have("pdftotext") || !have("pdfinfo") || !have("pdfimages")) {
    WARN("poppler-utils missing: the PDF half of this test is skipped");
    return;
  }
  const fs::path pdf = figures::generate(ctx, "friction-joint1", export_dir(), plot2d::Format::pdf);
  CHECK(shell_output("pdftotext '" + pdf.string() + "' -").find("viscous") != std::string::npos);
  figures::ExportOptions at200;
  at200.dpi = 200;
  const fs::path wrench = figures::generate(ctx, "base-wrench", export_dir(), plot2d::Format::pdf, at200);
  const std::string wrench_text = shell_output("pdftotext '" + wrench.string() + "' -");
  CHECK(wrench_text.find("Base wrench") != std::string::npos);
  // Wb's digits as the lecture prints them (Wb' = -0.0000 0.0000 253.6866 -51.9499 -48.1620 -0.0000).
  for (const char* digits : {"253.6866", "51.9499", "48.1620"}) {
    INFO(digits << " in: " << wrench_text);
    CHECK(wrench_text.find(digits) != std::string::npos);
  }
  const std::string info = shell_output("pdfinfo '" + wrench.string() + "'");
  const std::string page = "Page size:       " + std::to_string(static_cast<int>(figures::render_print_width_pt)) + " x 324 pts";
  CHECK(info.find(page) != std::string::npos);
  // The embedded render's resolution on that page: 200 pixels per inch.
  const std::string images = shell_output("pdfimages -list '" + wrench.string() + "' | tail -n +3");
  std::istringstream row(images);
  std::string field;
  std::vector<std::string> fields;
  while (row >> field) fields.push_back(field);
  REQUIRE(fields.size() >= 14);
  CHECK(std::stoi(fields[12]) == Approx(200).margin(2));  // x-ppi
}
