// render3d: robots render (Puma 560 at qz / qr / qn, the two-link arm), images are not blank,
// deterministic, the projection agrees with fkine, explicit cameras that miss the robot are
// refused, the Cairo / PNG output keeps orientation and bytes.
//
// Frame time (not tested: timing on shared CI cores is noise). Measured on the 2 shared cores of
// the development machine (load average 9-11 from other builds), steady state after a warm-up:
//   context + shaders 0.2 s; first Puma frame 0.7 s (llvmpipe compiles shader variants);
//   Puma at qn, 1024x768, 4x MSAA, shadows + ground: 0.15 s wall (0.15 s CPU);
//   the same without MSAA 0.12 s, without shadows 0.09 s, without ground 0.06 s;
//   1920x1080 4x MSAA 0.22 s; a trajectory of 7 robots (6 ghosts) 0.5 s.
// The lecture's 3D figures, to look at: build/bin/figures --out DIR (figures/generator).

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>

#include <unistd.h>

#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/render3d/render3d.hpp"

using namespace dynlab;
using namespace dynlab::render3d;

namespace {

Renderer& shared_renderer() {
  static Renderer* renderer = new Renderer();
  return *renderer;
}

const Model& puma() {
  static const Model m(load_robot("puma560").robot);
  return m;
}
const Model& twolink() {
  static const Model m(load_robot("twolink").robot);
  return m;
}
VecX config(const Model& m, const char* name) {
  const VecX* q = m.robot().configuration(name);
  REQUIRE(q);
  return *q;
}

struct Stats {
  double foreground = 0;  // fraction of pixels that are not pure white
  std::size_t colours = 0;  // distinct colours, quantised to 5 bits per channel
};
Stats stats(const Image& img) {
  std::size_t fg = 0;
  std::set<unsigned> colours;
  const auto& p = img.rgba();
  for (std::size_t i = 0; i < p.size(); i += 4) {
    if (p[i] != 255 || p[i + 1] != 255 || p[i + 2] != 255) ++fg;
    colours.insert((unsigned(p[i]) >> 3) << 10 | (unsigned(p[i + 1]) >> 3) << 5 | (unsigned(p[i + 2]) >> 3));
  }
  return {static_cast<double>(fg) / (p.size() / 4), colours.size()};
}

/// Plain white, no ground: every non-white pixel is the robot (or an overlay).
RenderOptions plain() {
  RenderOptions o;
  o.background = Background::white;
  o.ground = false;
  return o;
}

bool is_magenta(const Rgba& c) { return c.r > 150 && c.b > 150 && c.g < 90; }

/// The marker's centroid in pixels (and how many magenta pixels there are).
Eigen::Vector3d magenta_centroid(const Image& img) {
  double sx = 0, sy = 0, n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
      if (is_magenta(img.pixel(x, y))) {
        sx += x + 0.5;
        sy += y + 0.5;
        n += 1;
      }
  return {n > 0 ? sx / n : -1, n > 0 ? sy / n : -1, n};
}

/// A marker of 2.5 % of the arm's length, drawn on top (the Puma's tool point is the wrist
/// centre, inside the wrist housing).
void check_marker_at_tool(const Model& model, const VecX& q, RenderOptions options) {
  const Vec3 tool = chain_frames(model, q).tool.p;
  double arm = 0;
  for (int i = 0; i < model.n(); ++i) arm += model.body(i).X_tree.p.norm();
  arm += model.tool_from_last_body().p.norm();
  Scene scene;
  scene.add_robot(model, q).add_marker(tool, 0.025 * arm, palette::marker, true);
  const Image img = shared_renderer().render(scene, options);
  const PixelPoint p = project(img.camera(), img.width(), img.height(), tool);
  REQUIRE(p.inside(img.width(), img.height()));
  INFO("tool projects to (" << p.x << ", " << p.y << ")");
  const Rgba c = img.pixel(static_cast<int>(p.x), static_cast<int>(p.y));
  INFO("pixel there: " << int(c.r) << " " << int(c.g) << " " << int(c.b));
  CHECK(is_magenta(c));
  const Eigen::Vector3d centroid = magenta_centroid(img);
  CHECK(centroid.z() > 20);
  CHECK(std::abs(centroid.x() - p.x) < 2.0);
  CHECK(std::abs(centroid.y() - p.y) < 2.0);
  // Image::project is the same projection.
  CHECK(img.project(tool).x == p.x);
  CHECK(img.project(tool).y == p.y);
}

}  // namespace

TEST_CASE("an OSMesa llvmpipe context with GL 3.3 core", "[render3d][context]") {
  Renderer& r = shared_renderer();
  CHECK(r.context().renderer().find("llvmpipe") != std::string::npos);
  CHECK(!r.context().version().empty());
}

TEST_CASE("the Puma 560 renders at qz, qr and qn and the two-link arm at qz and qn", "[render3d]") {
  struct Case {
    const Model* model;
    const char* q;
  };
  for (const Case& c : {Case{&puma(), "qz"}, Case{&puma(), "qr"}, Case{&puma(), "qn"},
                        Case{&twolink(), "qz"}, Case{&twolink(), "qn"}}) {
    INFO(c.model->robot().name << " at " << c.q);
    Scene scene;
    scene.add_robot(*c.model, config(*c.model, c.q));
    const Image img = shared_renderer().render(scene, plain());
    CHECK(img.width() == 1024);
    CHECK(img.height() == 768);
    CHECK(img.rgba().size() == 1024u * 768u * 4u);
    const Stats s = stats(img);
    INFO("foreground " << s.foreground << ", colours " << s.colours);
    CHECK(s.foreground > 0.03);
    CHECK(s.foreground < 0.7);
    CHECK(s.colours > 40);
  }
}

TEST_CASE("the slide look: gradient, ground, grid and shadows", "[render3d]") {
  Scene scene;
  scene.add_robot(puma(), config(puma(), "qn"));
  const Image img = shared_renderer().render(scene);  // defaults: light gradient, ground, shadows
  const Stats s = stats(img);
  CHECK(s.colours > 200);
  // Background: white at the top, a light grey-blue towards the bottom.
  const Rgba top = img.pixel(5, 0);
  CHECK(int(top.r) + top.g + top.b > 3 * 250);
  CHECK(top.a == 255);
  const Rgba bottom = img.pixel(5, img.height() - 1);
  CHECK(int(bottom.r) + bottom.g + bottom.b < int(top.r) + top.g + top.b - 30);
  // The shadow: with it, a good part of the ground gets clearly darker.
  RenderOptions no_shadow;
  no_shadow.shadows = false;
  const Image flat = shared_renderer().render(scene, no_shadow);
  std::size_t darker = 0;
  for (std::size_t i = 0; i < img.rgba().size(); i += 4)
    if (int(flat.rgba()[i + 1]) - int(img.rgba()[i + 1]) > 25) ++darker;
  CHECK(darker > img.rgba().size() / 4 / 200);
}

TEST_CASE("rendering is deterministic, PNG bytes included", "[render3d]") {
  Scene scene;
  scene.add_robot(puma(), config(puma(), "qn"));
  scene.add_force(chain_frames(puma(), config(puma(), "qn")).tool.p, Vec3(0, 0, -50), 0.004);
  const Image a = shared_renderer().render(scene);
  const Image b = shared_renderer().render(scene);
  CHECK(a.rgba() == b.rgba());
  const auto dir = std::filesystem::temp_directory_path() / ("render3d_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  a.write_png((dir / "a.png").string());
  b.write_png((dir / "b.png").string());
  auto read = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string pa = read(dir / "a.png"), pb = read(dir / "b.png");
  CHECK(pa.size() > 1000);
  CHECK(pa.substr(1, 3) == "PNG");
  CHECK(pa == pb);
  const std::vector<unsigned char> in_memory = a.png();  // the bytes an HTML report embeds
  CHECK(std::string(in_memory.begin(), in_memory.end()) == pa);
  // Atomic write: no temporary files left behind.
  for (const auto& e : std::filesystem::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST_CASE("project() agrees with fkine: a marker at the tool lands where it says", "[render3d][project]") {
  SECTION("Puma at qn, isometric") { check_marker_at_tool(puma(), config(puma(), "qn"), plain()); }
  SECTION("Puma at qr, front, orthographic") {
    RenderOptions o = plain();
    o.view = ViewPreset::front;
    o.orthographic = true;
    check_marker_at_tool(puma(), config(puma(), "qr"), o);
  }
  SECTION("two-link arm at qn, front") {
    RenderOptions o = plain();
    o.view = ViewPreset::front;
    check_marker_at_tool(twolink(), config(twolink(), "qn"), o);
  }
  SECTION("Puma at qz, an explicit camera, a non-square image") {
    RenderOptions o = plain();
    o.width = 1100;
    o.height = 800;
    o.camera = Camera::look_at(Vec3(2.2, -2.6, 1.4), Vec3(0.2, 0, 0), Vec3::UnitZ(), 40);
    check_marker_at_tool(puma(), config(puma(), "qz"), o);
  }
}

TEST_CASE("presets frame the robot inside the image", "[render3d][camera]") {
  Scene scene;
  scene.add_robot(puma(), config(puma(), "qr"));
  const ChainFrames f = chain_frames(puma(), config(puma(), "qr"));
  for (ViewPreset v : {ViewPreset::isometric, ViewPreset::front, ViewPreset::side, ViewPreset::top}) {
    RenderOptions o;
    o.view = v;
    const Camera cam = camera_for(scene, o);
    for (int i = 0; i < f.n; ++i) {
      INFO(to_string(v) << " joint " << i + 1);
      CHECK(project(cam, o.width, o.height, f.body[static_cast<std::size_t>(i)].p).inside(o.width, o.height));
    }
    CHECK(project(cam, o.width, o.height, f.tool.p).inside(o.width, o.height));
  }
}

TEST_CASE("an explicit camera that misses the robot is refused", "[render3d][camera]") {
  Scene scene;
  scene.add_robot(puma(), config(puma(), "qn"));
  RenderOptions o;
  o.camera = Camera::look_at(Vec3(3, 0, 0.5), Vec3(6, 0, 0.5));  // looking away
  CHECK_THROWS_WITH(shared_renderer().render(scene, o),
                    Catch::Contains("the model's links would not fit the view"));
  CHECK_THROWS_AS(camera_for(scene, o), ViewError);
  o.camera = Camera::look_at(Vec3(0.3, -0.4, 0.2), Vec3(0, 0, 0));  // far too close
  CHECK_THROWS_AS(shared_renderer().render(scene, o), ViewError);
  o.camera = Camera::look_at(Vec3(0, 0, 5), Vec3(0, 0, 0), Vec3::UnitZ());  // up along the view
  CHECK_THROWS_AS(shared_renderer().render(scene, o), ViewError);
}

TEST_CASE("the Cairo surface is premultiplied ARGB32, top row first", "[render3d][cairo]") {
  std::vector<std::uint8_t> rgba = {255, 0, 0, 255, 0, 0, 255, 128,  // row 0: red, half blue
                                    0, 255, 0, 255, 0, 0, 0, 0};     // row 1: green, clear
  const Image img(2, 2, rgba, Camera{});
  CairoSurface s = img.to_cairo();
  REQUIRE(cairo_image_surface_get_format(s.get()) == CAIRO_FORMAT_ARGB32);
  const unsigned char* d = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  auto word = [&](int x, int y) { return reinterpret_cast<const std::uint32_t*>(d + y * stride)[x]; };
  CHECK(word(0, 0) == 0xFFFF0000u);
  CHECK(word(1, 0) == 0x80000080u);
  CHECK(word(0, 1) == 0xFF00FF00u);
  CHECK(word(1, 1) == 0x00000000u);
  CHECK(img.pixel(1, 0) == Rgba{0, 0, 255, 128});
  CHECK_THROWS_AS(img.pixel(2, 0), std::out_of_range);
}

TEST_CASE("overlays: wrench, velocity, inertia ellipsoids, ghosted trajectory", "[render3d][overlays]") {
  const VecX qn = config(puma(), "qn");
  const ChainFrames f = chain_frames(puma(), qn);
  Scene bare;
  bare.add_robot(puma(), qn);
  const Image plain_img = shared_renderer().render(bare, plain());
  const Stats s0 = stats(plain_img);

  Scene scene;
  scene.add_robot(puma(), qn);
  scene.add_wrench(Vec3::Zero(), Vec3(0, 0, 230.0445), Vec3(-48.4024, -31.6399, 0), WrenchStyle{});
  scene.add_velocity(f.tool.p, Vec3(0.3, 0.2, 0), 1.0);
  scene.add_link_inertia_ellipsoids(puma(), qn);
  const Image img = shared_renderer().render(scene, plain());
  const Stats s1 = stats(img);
  CHECK(s1.foreground > s0.foreground);

  // A ghost is blended: its pixels are lighter than the solid robot's and not background.
  const VecX qz = config(puma(), "qz");
  Scene ghosts;
  ghosts.add_ghosts(puma(), {qz}, 0.3f);
  const Image gimg = shared_renderer().render(ghosts, plain());
  Scene solid;
  solid.add_robot(puma(), qz);
  const Image simg = shared_renderer().render(solid, plain());
  CHECK(stats(gimg).foreground > 0.02);
  double ghost_sum = 0, solid_sum = 0;
  for (std::size_t i = 0; i < gimg.rgba().size(); i += 4) {
    ghost_sum += gimg.rgba()[i] + gimg.rgba()[i + 1] + gimg.rgba()[i + 2];
    solid_sum += simg.rgba()[i] + simg.rgba()[i + 1] + simg.rgba()[i + 2];
  }
  CHECK(ghost_sum > solid_sum);

  const Trajectory traj = jtraj(qz, config(puma(), "qr"), 30);
  Scene t;
  t.add_trajectory(puma(), traj.q);
  CHECK(t.items().size() == 1 + 6 + 1);  // final robot, 6 ghosts, the path
  const Image timg = shared_renderer().render(t);
  CHECK(stats(timg).colours > 200);
}

TEST_CASE("wrong sizes are refused", "[render3d]") {
  Scene scene;
  CHECK_THROWS_AS(scene.add_robot(puma(), VecX::Zero(5)), std::invalid_argument);
  scene.add_robot(puma(), config(puma(), "qz"));
  RenderOptions o;
  o.width = 0;
  CHECK_THROWS_AS(shared_renderer().render(scene, o), RenderError);
}
