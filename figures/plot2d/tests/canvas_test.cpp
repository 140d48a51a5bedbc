// Canvas: formats, sizes, atomic files, errors, borrowed cairo_t.
#include "dynlab/plot2d/canvas.hpp"

#include <cairo-pdf.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "dynlab/plot2d/figure.hpp"
#include "image_checks.hpp"

using namespace dynlab::plot2d;
using namespace plot2d_test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {
void scribble(Canvas& c) {
  c.rectangle({10, 10, 50, 30}, okabe_ito::blue, Stroke{okabe_ito::black, 1});
  c.line({0, 0}, {100, 60}, Stroke{okabe_ito::vermillion, 2, Dash::dashed});
  c.draw_text("τ<sub>2</sub> [N·m]", {50, 50}, Anchor::center, TextStyle{10});
}
}  // namespace

TEST_CASE("the format follows the file extension", "[canvas]") {
  CHECK(format_from_path("a/b/tau.png") == Format::png);
  CHECK(format_from_path("tau.SVG") == Format::svg);
  CHECK(format_from_path("book/fig.pdf") == Format::pdf);
  CHECK_THROWS_WITH(format_from_path("fig.bmp"),
                    Contains("unknown figure format '.bmp'") && Contains(".png, .svg or .pdf"));
  CHECK_THROWS_WITH(format_from_path("fig"), Contains("no file extension"));
}

TEST_CASE("one drawing code path gives PNG, SVG and PDF files", "[canvas]") {
  for (Format f : {Format::png, Format::svg, Format::pdf}) {
    Canvas c(f, {100, 60});
    scribble(c);
    const std::vector<unsigned char>& bytes = c.bytes();
    switch (f) {
      case Format::png:
        CHECK(starts_with(bytes, "\x89PNG"));
        break;
      case Format::svg: {
        std::string text(bytes.begin(), bytes.end());
        CHECK(text.find("<svg") != std::string::npos);
        CHECK(text.find("width=\"100pt\"") != std::string::npos);
        break;
      }
      case Format::pdf:
        CHECK(starts_with(bytes, "%PDF-"));
        break;
    }
    CHECK(c.bytes().size() == bytes.size());  // asking again is harmless
  }
}

TEST_CASE("PNG size is points × dpi / 72, drawing is in points", "[canvas]") {
  Canvas c(Format::png, {200, 100});
  CHECK(c.pixel_size() == std::pair<int, int>{400, 200});  // default 144 dpi
  Canvas hi(Format::png, {100, 50}, CanvasOptions{216});
  CHECK(hi.pixel_size() == std::pair<int, int>{300, 150});
  // A rectangle at 10..20 pt lands at pixels 30..60 at 216 dpi.
  hi.rectangle({10, 10, 10, 10}, okabe_ito::black, {});
  const auto& png = hi.bytes();
  ImageStats st = image_stats(png);
  CHECK(st.width == 300);
  CHECK(st.height == 150);
  CHECK(pixel(png, 45, 45) == 0x000000);
  CHECK(pixel(png, 25, 45) == 0xFFFFFF);
  CHECK(pixel(png, 62, 45) == 0xFFFFFF);
  CHECK_THROWS_AS(Canvas(Format::png, {0, 10}), std::invalid_argument);
  CHECK_THROWS_AS(Canvas(Format::png, {10, 10}, CanvasOptions{0}), std::invalid_argument);
}

TEST_CASE("a transparent background stays transparent", "[canvas]") {
  CanvasOptions o;
  o.background.reset();
  Canvas c(Format::png, {20, 20}, o);
  cairo_surface_t* s = decode_png(c.bytes());
  unsigned v = *reinterpret_cast<const unsigned*>(cairo_image_surface_get_data(s));
  CHECK((v >> 24) == 0);
  cairo_surface_destroy(s);
}

TEST_CASE("files are written atomically and leave no temporary file", "[canvas][files]") {
  fs::path dir = scratch_dir();
  Canvas c(Format::png, {40, 30});
  scribble(c);
  c.save(dir / "out.png");
  c.save(dir / "out.png");  // replacing an existing file
  std::vector<fs::path> entries(fs::directory_iterator(dir), fs::directory_iterator{});
  REQUIRE(entries.size() == 1);
  CHECK(entries[0].filename() == "out.png");
  CHECK(fs::file_size(dir / "out.png") == c.bytes().size());
  CHECK((fs::status(dir / "out.png").permissions() & fs::perms::others_read) != fs::perms::none);

  write_file_atomically(dir / "raw.bin", {1, 2, 3});
  CHECK(fs::file_size(dir / "raw.bin") == 3);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 2);
  fs::remove_all(dir);
}

TEST_CASE("an unwritable or missing folder gives a clear exception", "[canvas][files]") {
  fs::path dir = scratch_dir();
  Canvas c(Format::png, {10, 10});
  CHECK_THROWS_WITH(c.save(dir / "missing" / "x.png"), Contains("cannot write") &&
                                                           Contains("missing/x.png") &&
                                                           Contains("No such file or directory"));
  // A regular file where a folder should be: fails even for root.
  std::ofstream(dir / "file") << "x";
  CHECK_THROWS_WITH(c.save(dir / "file" / "x.png"), Contains("Not a directory"));
  if (::geteuid() != 0) {  // permissions do not stop root
    fs::create_directory(dir / "locked");
    fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec);
    CHECK_THROWS_WITH(c.save(dir / "locked" / "x.png"), Contains("Permission denied"));
    fs::permissions(dir / "locked", fs::perms::owner_all);
  }
  // Writing over a folder is refused before anything is written, and leaves nothing.
  fs::create_directory(dir / "taken.png");
  CHECK_THROWS_WITH(c.save(dir / "taken.png"), Contains("it is a folder"));
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 2);
  fs::remove_all(dir);
}

TEST_CASE("saving checks the extension against the canvas's format", "[canvas][files]") {
  Canvas c(Format::png, {10, 10});
  CHECK_THROWS_WITH(c.save("/tmp/x.pdf"), Contains("cannot save a PNG canvas") && Contains("PDF"));
  CHECK_THROWS_WITH(c.save("/tmp/x.gif"), Contains("unknown figure format"));
}

TEST_CASE("a caller's cairo_t can be wrapped and is left as found", "[canvas]") {
  cairo_surface_t* surface = cairo_pdf_surface_create_for_stream(nullptr, nullptr, 595, 842);
  cairo_t* cr = cairo_create(surface);
  cairo_translate(cr, 30, 40);
  cairo_set_line_width(cr, 7);
  {
    Canvas page = Canvas::wrap(cr, {595, 842});
    CHECK_FALSE(page.format().has_value());
    CHECK(page.size().width == 595);
    scribble(page);
    CHECK_THROWS_AS(page.bytes(), std::logic_error);
    CHECK_THROWS_AS(page.save("/tmp/x.pdf"), std::logic_error);
  }
  double x = 0, y = 0;
  cairo_user_to_device(cr, &x, &y);
  CHECK(x == 30);
  CHECK(y == 40);
  CHECK(cairo_get_line_width(cr) == 7);
  CHECK(cairo_status(cr) == CAIRO_STATUS_SUCCESS);
  cairo_destroy(cr);  // the canvas held a reference of its own, already released
  cairo_surface_destroy(surface);
  CHECK_THROWS_AS(Canvas::wrap(nullptr), std::invalid_argument);
}

TEST_CASE("canvases move", "[canvas]") {
  Canvas a(Format::pdf, {50, 50});
  scribble(a);
  Canvas b = std::move(a);
  scribble(b);
  CHECK(starts_with(b.bytes(), "%PDF-"));
}

TEST_CASE("with SOURCE_DATE_EPOCH, PDF output is reproducible", "[canvas]") {
  ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
  auto render = [] {
    Canvas c(Format::pdf, {100, 60}, CanvasOptions{144, white, "test"});
    scribble(c);
    return c.bytes();
  };
  std::vector<unsigned char> a = render(), b = render();
  ::unsetenv("SOURCE_DATE_EPOCH");
  CHECK(a == b);
  std::string text(a.begin(), a.end());
  CHECK(text.find("20231114221320") != std::string::npos);  // 2023-11-14T22:13:20Z
}
