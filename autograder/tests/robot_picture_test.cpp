// The labelled robot picture in report.html (issue 17): the first wrong link and its frame are
// named, and the key lists the expected and the student's vectors with their values, in the 3D
// rendering and in the 2D side view alike.
#include <cairo.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/robot_picture.hpp"
#include "dynlab/grader/wrong_vector.hpp"
#include "fresh_process.hpp"

using namespace dynlab;
using namespace dynlab::grader;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// An rne case at a Puma pose whose trace is right except v̇ of link 2 (gravity's sign flipped).
CaseResult rne_case_wrong_at_link_2() {
  CaseResult c;
  c.id = "puma560-test";
  c.function = "rne";
  c.inputs = {{"robot", "puma560"}, {"q", {0, 0.7853981633974483, 3.141592653589793, 0, 0.7853981633974483, 0}}};
  json expected = json::array(), actual = json::array();
  for (int i = 0; i < 6; ++i) {
    expected.push_back({0.5 * i, -1.25, 9.81});
    actual.push_back({0.5 * i, -1.25, i == 1 ? -9.81 : 9.81});
  }
  c.expected = {{"trace.v_dot", expected}};
  c.actual = {{"trace.v_dot", actual}};
  c.tags = {"first-wrong:tau", "first-wrong:trace.v_dot:link-2"};
  return c;
}

void labelled(const std::string& html) {
  CHECK_THAT(html, Catch::Contains("frame {2} of link 2 marked: v̇ of link 2, the first wrong value"));  // alt text
  CHECK_THAT(html, Catch::Contains("Marked: link 2 and its frame {2}"));
  CHECK_THAT(html, Catch::Contains("<span class=\"swatch expected\"></span>expected v̇ of link 2: (0.5, -1.25, 9.81) "
                                   "m/s² in frame {2}"));
  CHECK_THAT(html, Catch::Contains("<span class=\"swatch yours\"></span>yours v̇ of link 2: (0.5, -1.25, -9.81) "
                                   "m/s² in frame {2}"));
}

}  // namespace

TEST_CASE("the first wrong vector is read from the diagnosis", "[report][picture]") {
  const auto w = first_wrong_vector(rne_case_wrong_at_link_2());
  REQUIRE(w);
  CHECK(w->link == 2);
  CHECK(w->quantity == "v_dot");
  CHECK(w->symbol == "v̇");
  CHECK(w->actual.z() == -9.81);

  // outward_pass reports v_dot for all links at once: the link is the first one out of tolerance.
  CaseResult outward = rne_case_wrong_at_link_2();
  outward.function = "outward_pass";
  outward.expected = {{"v_dot", outward.expected["trace.v_dot"]}};
  outward.actual = {{"v_dot", outward.actual["trace.v_dot"]}};
  outward.tags = {"first-wrong:v_dot"};
  const auto o = first_wrong_vector(outward);
  REQUIRE(o);
  CHECK(o->link == 2);

  CaseResult passed = rne_case_wrong_at_link_2();
  passed.passed = true;
  CHECK_FALSE(first_wrong_vector(passed));
  CaseResult no_trace = rne_case_wrong_at_link_2();
  no_trace.tags = {"first-wrong:tau"};
  CHECK_FALSE(first_wrong_vector(no_trace));
}

TEST_CASE("the robot picture marks the first wrong link and keys both vectors", "[report][picture]") {
  const CaseResult c = rne_case_wrong_at_link_2();
  SECTION("in 3D where render3d is there, else the side view") { labelled(robot_picture(c)); }
  SECTION("in the 2D side view") {
    ::setenv("DYNLAB_RENDER3D", "off", 1);
    const std::string html = robot_picture(c);
    ::unsetenv("DYNLAB_RENDER3D");
    labelled(html);
    CHECK_THAT(html, Catch::Contains("projected on the x–z plane") && Catch::Contains("OSMesa"));
  }
  SECTION("without a trace diagnosis, the plain picture") {
    CaseResult plain = c;
    plain.tags.clear();
    const std::string html = robot_picture(plain);
    CHECK_THAT(html, Catch::Contains("alt=\"the robot at this case&apos;s configuration\""));
    CHECK_THAT(html, !Catch::Contains("class=\"key\""));
  }
}

#ifdef DYNLAB_OSMESA_SONAME  // the grader draws in 3D with render3d, which dlopens libOSMesa
TEST_CASE("where libOSMesa cannot be loaded, the picture is the side view, with the sentence why", "[report][picture]") {
  // render3d's RenderError (figures/render3d/tests/gl_loading_test.cpp) is caught: a grader whose
  // libOSMesa is missing or broken still draws the robot. The loader reads LD_LIBRARY_PATH at
  // process start only: this test runs itself again in a fresh copy of this program, where a file
  // by libOSMesa's soname that is no library comes first.
  if (test::in_fresh_process()) {
    const std::string html = robot_picture(rne_case_wrong_at_link_2());
    labelled(html);
    CHECK_THAT(html, Catch::Contains("projected on the x–z plane"));
    CHECK_THAT(html, Catch::Contains("the 3D renderer (OSMesa) is not available where this was graded"));
    std::cout << "the side view: " << (html.find("projected on the x–z plane") != std::string::npos ? "yes" : "no") << "\n";
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("dynlab-broken-osmesa-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / DYNLAB_OSMESA_SONAME) << "not a library\n";
  int status = -1;
  const std::string out = test::run_in_fresh_process("LD_LIBRARY_PATH=" + test::shell_quoted(dir.string()), &status);
  fs::remove_all(dir);
  INFO(out);
  CHECK(status == 0);
  CHECK_THAT(out, Catch::Contains("the side view: yes\n") && Catch::Contains("in 1 test case"));
}
#endif

TEST_CASE("the picture's first wrong link is the feedback's, with the assignment's units", "[report][picture]") {
  // One source: the picture finds the link with the grader's own tolerance test and takes the
  // symbol, unit and kind from the assignment's OutputSpec, so it cannot drift from the feedback.
  const FunctionSpec& outward = find_assignment("newton-euler").function("outward_pass");
  const auto per_link = [](double link1_z, double link2_z) {
    return json::array({{0.1, 0.2, link1_z}, {0.3, 0.4, link2_z}});
  };
  json expected = json::object(), actual = json::object();
  for (const OutputSpec& o : outward.outputs) expected[o.name] = actual[o.name] = per_link(0.1, 0.2);
  for (const auto& [link1, link2, wrong_link] : {std::tuple{0.1 + 0.9e-6, 0.2 + 1e-3, 2},    // inside at link 1
                                                  std::tuple{0.1 + 1.5e-6, 0.2 + 1e-3, 1}}) {  // just outside
    INFO("link 1 off by " << link1 - 0.1);
    actual["v_dot"] = per_link(link1, link2);
    CaseResult c;
    c.function = "outward_pass";
    c.expected = expected;
    c.actual = actual;
    compare_outputs(outward, expected, actual, c);
    REQUIRE_FALSE(c.passed);
    CHECK_THAT(c.details, Catch::Contains("v̇ of link " + std::to_string(wrong_link) + ", z (v_dot)"));
    const auto w = first_wrong_vector(c);
    REQUIRE(w);
    CHECK(w->link == wrong_link);
    const OutputSpec* spec = trace_output("v_dot");
    REQUIRE(spec);
    CHECK(w->unit == spec->unit);
    CHECK(w->symbol == spec->symbol);
  }
  // Every quantity the picture can mark has a unit and the lecture's kind of arrow.
  for (const char* q : {"omega", "omega_dot", "v_dot", "v_dot_c", "F", "N", "f", "n"}) {
    INFO(q);
    const OutputSpec* spec = trace_output(q);
    REQUIRE(spec);
    CHECK_FALSE(spec->unit.empty());
    const std::set<std::string> turning = {"omega", "omega_dot", "N", "n"};  // double-headed arrows
    CHECK(spec->angular == (turning.count(q) == 1));
  }
}

namespace {

/// The bytes of the first PNG data URI in html (empty when there is none).
std::vector<unsigned char> first_png(const std::string& html) {
  const std::string start = "data:image/png;base64,";
  const auto at = html.find(start);
  if (at == std::string::npos) return {};
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned bits = 0;
  int count = 0;
  for (std::size_t k = at + start.size(); k < html.size() && digits.find(html[k]) != std::string::npos; ++k) {
    bits = (bits << 6) | static_cast<unsigned>(digits.find(html[k]));
    if ((count += 6) >= 8) out.push_back(static_cast<unsigned char>((bits >> (count -= 8)) & 0xFF));
  }
  return out;
}

struct Reader {
  const std::vector<unsigned char>& bytes;
  std::size_t at = 0;
};

cairo_status_t read_png_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<Reader*>(closure);
  if (r->at + length > r->bytes.size()) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes.data() + r->at, length);
  r->at += length;
  return CAIRO_STATUS_SUCCESS;
}

/// How far the expected vector's arrow (Okabe–Ito blue, however lit) reaches across the picture:
/// the larger of its pixels' extent in x and in y, as a fraction of that side.
double blue_extent(const std::vector<unsigned char>& png) {
  Reader reader{png};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_png_bytes, &reader);
  REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  int x0 = w, x1 = -1, y0 = h, y1 = -1;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint32_t argb;
      std::memcpy(&argb, data + y * stride + x * 4, 4);
      const int r = (argb >> 16) & 0xFF, g = (argb >> 8) & 0xFF, b = argb & 0xFF;
      if (b - r > 60 && b - g > 20) x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  cairo_surface_destroy(s);
  if (x1 < 0) return 0;
  return std::max(double(x1 - x0 + 1) / w, double(y1 - y0 + 1) / h);
}

}  // namespace

TEST_CASE("the 3D picture is framed on the arm and its arrows, not on all the arm could reach", "[report][picture]") {
  if (!render3d_available()) return;  // the side view is framed by plot2d (tested above)
  // typical-mistakes' first failed case: outward_pass at qn, v̇ of link 1 is (0, 0, -9.81), not +9.81.
  CaseResult c = rne_case_wrong_at_link_2();
  c.function = "outward_pass";
  json expected = json::array(), actual = json::array();
  for (int i = 0; i < 6; ++i) {
    expected.push_back({0, 0, 9.81});
    actual.push_back({0, 0, i == 0 ? -9.81 : 9.81});
  }
  c.expected = {{"v_dot", expected}};
  c.actual = {{"v_dot", actual}};
  c.tags = {"first-wrong:v_dot"};
  const std::string html = robot_picture(c);
  REQUIRE_THAT(html, Catch::Contains("frame {1} of link 1 marked"));
  REQUIRE_THAT(html, Catch::Contains("x red, y green, z blue"));  // the 3D rendering, not the side view
  const std::vector<unsigned char> png = first_png(html);
  REQUIRE(png.size() > 1000);
  // The arrow is half the arm's reach long. Framed on the reach envelope (render3d's default,
  // before), the blue pixels of a report's labelled picture (typical-mistakes, v̇ of link 1)
  // spanned 0.12 of it; framed on what is drawn, 0.26.
  const double extent = blue_extent(png);
  INFO("the expected vector's arrow spans " << extent << " of the picture");
  CHECK(extent >= 0.2);
}
