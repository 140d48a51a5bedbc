#include "dynlab/grader/robot_picture.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "dynlab/html/page.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/eigen_json.hpp"
#if DYNLAB_GRADER_HAVE_RENDER3D
#include "dynlab/render3d/render3d.hpp"
#endif

namespace dynlab::grader {

namespace {

constexpr const char* fallback_note =
    "A 2D side view (x–z plane) of the joint origins: the 3D renderer (OSMesa) is not available where "
    "this was graded.";

/// The chain's origins, base to tool, seen from the side (x, z), on equal axes.
std::string side_view(const Model& model, const VecX& q) {
  const ChainFrames f = chain_frames(model, q);
  std::vector<double> x = {f.base.p.x()}, z = {f.base.p.z()};
  for (int i = 0; i < f.n; ++i) {
    x.push_back(f.body[static_cast<std::size_t>(i)].p.x());
    z.push_back(f.body[static_cast<std::size_t>(i)].p.z());
  }
  x.push_back(f.tool.p.x());
  z.push_back(f.tool.p.z());
  const auto [x_lo, x_hi] = std::minmax_element(x.begin(), x.end());
  const auto [z_lo, z_hi] = std::minmax_element(z.begin(), z.end());
  const double half = 0.55 * std::max({*x_hi - *x_lo, *z_hi - *z_lo, 0.1});
  const double cx = 0.5 * (*x_lo + *x_hi), cz = 0.5 * (*z_lo + *z_hi);
  plot2d::LinePlot plot;
  plot.title = "The robot at this case's configuration (side view)";
  plot.x = {"x [m]", cx - half, cx + half};
  plot.y = {"z [m]", cz - half, cz + half};
  plot2d::SeriesStyle style;
  style.marker = plot2d::Marker::circle;
  plot.add("", x, z, style);
  const std::string image =
      html::image(plot2d::render_figure(plot, plot2d::Format::png, {300, 300}), "the robot at this case's configuration");
  return image + "<div class=\"meta\">" + fallback_note + "</div>";
}

#if DYNLAB_GRADER_HAVE_RENDER3D
std::string rendered(const Model& model, const VecX& q) {
  render3d::Scene scene;
  scene.add_robot(model, q, {});
  render3d::RenderOptions options;
  options.width = 480;
  options.height = 360;
  static render3d::Renderer renderer;
  return html::image(renderer.render(scene, options).png(), "the robot at this case's configuration");
}
#endif

}  // namespace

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
#if DYNLAB_GRADER_HAVE_RENDER3D
    if (render3d_available()) {
      try {
        return rendered(model, q);
      } catch (const std::exception&) {  // no offscreen context here: the side view instead
      }
    }
#endif
    return side_view(model, q);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace dynlab::grader
