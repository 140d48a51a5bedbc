#include "dynlab/grader/robot_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "dynlab/grader/render_cache.hpp"
#include "dynlab/grader/wrong_vector.hpp"
#include "dynlab/html/page.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/diagram.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/escape.hpp"
#if DYNLAB_GRADER_HAVE_RENDER3D
#include "dynlab/render3d/render3d.hpp"
#endif
#include "report_renderer.hpp"

namespace dynlab::grader {

namespace {

constexpr const char* fallback_note =
    "A 2D side view (x–z plane) of the joint origins: the 3D renderer (OSMesa) is not available where "
    "this was graded.";

// The key's colours, Okabe–Ito, the same in both views and in the stylesheet's .swatch classes.
constexpr plot2d::Color expected_colour = plot2d::okabe_ito::blue;
constexpr plot2d::Color actual_colour = plot2d::okabe_ito::reddish_purple;

/// The chain's points, base to tool.
std::vector<Vec3> chain_points(const ChainFrames& f) {
  std::vector<Vec3> p = {f.base.p};
  for (int i = 0; i < f.n; ++i) p.push_back(f.body[static_cast<std::size_t>(i)].p);
  p.push_back(f.tool.p);
  return p;
}

/// The farthest chain point from the base: the size arrows and frames are drawn to.
double reach(const ChainFrames& f) {
  double r = 0.1;
  for (const Vec3& p : chain_points(f)) r = std::max(r, (p - f.base.p).norm());
  return r;
}

/// Metres of arrow per unit of the vectors: the longer of the two is 0.5 x the reach.
double arrow_scale(const WrongVector& w, double r) {
  const double longest = std::max(w.expected.norm(), w.actual.norm());
  return longest > 0 ? 0.5 * r / longest : 1;
}

std::string alt_text(const std::optional<WrongVector>& w) {
  if (!w) return "the robot at this case's configuration";
  return fmt::format("the robot at this case's configuration, frame {{{}}} of link {} marked: {}, the first wrong "
                     "value, as two arrows from its origin, expected and yours",
                     w->link, w->link, wrong_vector_name(*w));
}

/// The caption and key under a labelled picture: what is marked, and both vectors with values.
std::string key(const WrongVector& w, bool side_view) {
  const std::string name = wrong_vector_name(w);
  std::string h = "<div class=\"meta\">" +
                  escape_markup(fmt::format("Marked: link {} and its frame {{{}}} ({}), where the first wrong value is {}. "
                                            "Both arrows start at the origin of {{{}}} and are drawn to one scale{}.",
                                            w.link, w.link, side_view ? "its x̂ and ẑ axes" : "x red, y green, z blue",
                                            name, w.link, side_view ? ", projected on the x–z plane" : "")) +
                  "</div>\n<ul class=\"key\">";
  const auto item = [&](const char* css, const std::string& who, const Vec3& v) {
    h += "<li><span class=\"swatch " + std::string(css) + "\"></span>" +
         escape_markup(fmt::format("{} {}: {} in frame {{{}}}", who, name, vector_text(v, w), w.link)) + "</li>";
  };
  item("expected", "expected", w.expected);
  item("yours", "yours", w.actual);
  return h + "</ul>\n";
}

Eigen::Vector2d side(const Vec3& p) { return {p.x(), p.z()}; }

/// The frame's x and z axes, the origin's label and both vectors, projected on x–z.
void mark_side_view(plot2d::Diagram& d, const ChainFrames& f, const WrongVector& w) {
  const Transform& T = f.body[static_cast<std::size_t>(w.link - 1)];
  const double r = reach(f), scale = arrow_scale(w, r);
  const Eigen::Vector2d o = side(T.p);
  const auto arrow = [&](const Vec3& v, std::string label, plot2d::Color colour, double width) {
    if (side(v).norm() < 1e-3 * r) return;  // along y: nothing to see from the side
    plot2d::ArrowStyle style;
    style.color = colour;
    style.width = width;
    d.arrow(o, o + side(v), std::move(label), style);
  };
  arrow(0.15 * r * T.R.col(0), fmt::format("x̂<sub>{}</sub>", w.link), plot2d::okabe_ito::vermillion, 1);
  arrow(0.15 * r * T.R.col(2), fmt::format("ẑ<sub>{}</sub>", w.link), plot2d::okabe_ito::sky_blue, 1);
  arrow(scale * (T.R * w.expected), "expected", expected_colour, 2.4);
  arrow(scale * (T.R * w.actual), "yours", actual_colour, 2.4);
  d.text(o, fmt::format("{{{}}}", w.link), plot2d::Anchor::top_right, 0);
}

/// The chain's origins, base to tool, seen from the side (x, z), with the wrong link marked.
std::string side_view(const Model& model, const VecX& q, const std::optional<WrongVector>& w) {
  const ChainFrames f = chain_frames(model, q);
  const std::vector<Vec3> p = chain_points(f);
  plot2d::Diagram d;
  d.title = "The robot at this case's configuration (side view, x–z)";
  for (std::size_t k = 0; k + 1 < p.size(); ++k)
    if ((p[k] - p[k + 1]).norm() > 1e-9) d.link(side(p[k]), side(p[k + 1]));
  for (std::size_t k = 1; k + 1 < p.size(); ++k) d.joint(side(p[k]));
  d.pivot(side(p.front()));
  if (w) mark_side_view(d, f, *w);
  const std::string image = html::image(plot2d::render_figure(d, plot2d::Format::png, {320, 320}), alt_text(w));
  return image + (w ? key(*w, true) : "") + "<div class=\"meta\">" + fallback_note + "</div>";
}

#if DYNLAB_GRADER_HAVE_RENDER3D
render3d::Colour colour_3d(const plot2d::Color& c) {
  return {static_cast<float>(c.r), static_cast<float>(c.g), static_cast<float>(c.b)};
}

/// Frame {link} as a triad, a marker at its origin, and both vectors as arrows from it.
void mark_3d(render3d::Scene& scene, const ChainFrames& f, const WrongVector& w) {
  const Transform& T = f.body[static_cast<std::size_t>(w.link - 1)];
  const double r = reach(f), scale = arrow_scale(w, r);
  scene.add_frame(T, 0.14 * r);
  scene.add_marker(T.p, 0.02 * r, render3d::Colour(0.1f, 0.1f, 0.1f), true);
  for (const auto& [v, c] : {std::pair{w.expected, expected_colour}, std::pair{w.actual, actual_colour}}) {
    if (v.norm() * scale < 1e-3 * r) continue;
    render3d::Arrow a;
    a.point = T.p;
    a.vector = T.R * v;
    a.scale = scale;
    a.colour = colour_3d(c);
    a.double_head = w.angular;
    a.radius = 0.016 * r;
    scene.add_arrow(a);
  }
}

/// Everything the 3D picture is drawn from: the model, q, the marked vectors and the size.
std::string picture_key(const Model& model, const VecX& q, const std::optional<WrongVector>& w,
                        const render3d::RenderOptions& options) {
  std::string k = "pose|" + robot_to_xml(model.robot()) + "|q " + exact_key({q.data(), q.data() + q.size()});
  if (w)
    k += fmt::format("|link {} angular {} ", w->link, w->angular) +
         exact_key({w->expected.x(), w->expected.y(), w->expected.z(), w->actual.x(), w->actual.y(), w->actual.z()});
  return k + fmt::format("|{}x{}", options.width, options.height);
}

std::string rendered(const Model& model, const VecX& q, const std::optional<WrongVector>& w) {
  render3d::Scene scene;
  render3d::RobotStyle style;
  if (w) style.alpha = 0.45f;  // translucent, so arrows inside the links and housings show
  scene.add_robot(model, q, style);
  if (w) mark_3d(scene, chain_frames(model, q), *w);
  render3d::RenderOptions options;
  options.width = 480;
  options.height = 360;
  // Framed on what is drawn (render3d's FitTo::scene framing points: the arm, its frame and the
  // arrows), not on everything the arm could reach: the arm fills the picture.
  options.fit = render3d::FitTo::scene;
  // Rendered once per content (render_cache.hpp): most students of a batch failing a case share
  // its pose, and those with the same mistake its marks too.
  const std::vector<unsigned char> png = cached_render(picture_key(model, q, w, options), [&] {
    return report_renderer().render(scene, options).png();
  });
  return html::image(png, alt_text(w)) + (w ? key(*w, false) : "");
}
#endif

}  // namespace

#if DYNLAB_GRADER_HAVE_RENDER3D
render3d::Renderer& report_renderer() {
  static render3d::Renderer renderer;
  return renderer;
}
#endif

bool render3d_available() {
  const char* setting = std::getenv("DYNLAB_RENDER3D");
  if (setting && std::strcmp(setting, "off") == 0) return false;
  return DYNLAB_GRADER_HAVE_RENDER3D != 0;
}

std::string robot_picture(const CaseResult& c) {
  if (!c.inputs.contains("robot") || !c.inputs.contains("q")) return "";
  try {
    const Model model(load_robot(c.inputs["robot"].get<std::string>()).robot);
    const VecX q = vector_from_json<VecX>(c.inputs["q"], "q");
    if (q.size() != model.n()) return "";
    std::optional<WrongVector> w = first_wrong_vector(c);
    if (w && w->link > model.n()) w.reset();
#if DYNLAB_GRADER_HAVE_RENDER3D
    if (render3d_available()) {
      try {
        return rendered(model, q, w);
      } catch (const std::exception&) {  // no offscreen context here: the side view instead
      }
    }
#endif
    return side_view(model, q, w);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace dynlab::grader
