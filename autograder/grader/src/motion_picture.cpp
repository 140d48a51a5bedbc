// The report's motion (motion_picture.hpp): lib's jtraj gives the configurations at the case's
// times; render3d draws the sampled ones with one camera framed on the whole motion, and its
// ApngWriter encodes them with the time steps as delays. The APNG is cached by its content.
#include "dynlab/grader/motion_picture.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <map>

#include "dynlab/grader/render_cache.hpp"
#include "dynlab/grader/robot_picture.hpp"
#include "dynlab/html/page.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/kinematics/jtraj.hpp"
#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/plot2d/diagram.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/number_format.hpp"
#if DYNLAB_GRADER_HAVE_RENDER3D
#include "dynlab/render3d/apng.hpp"
#include "dynlab/render3d/render3d.hpp"
#endif
#include "report_renderer.hpp"

namespace dynlab::grader {

namespace {

constexpr const char* fallback_note =
    "A 2D side view (x–z plane) of the motion: the start pose, thin lines for the poses drawn along "
    "the way, the end pose and the tool's path. It is not animated: the 3D renderer (OSMesa) is not "
    "available where this was graded.";

struct Motion {
  Model model;
  VecX t;
  MatX q;  ///< samples × n, jtraj(q0, q1, t)
  std::string key;  ///< everything the animation is drawn from
};

Motion motion_of(const CaseResult& c) {
  Model model(load_robot(c.inputs["robot"].get<std::string>()).robot);
  const VecX q0 = vector_from_json<VecX>(c.inputs["q0"], "q0"), q1 = vector_from_json<VecX>(c.inputs["q1"], "q1");
  const VecX t = vector_from_json<VecX>(c.inputs["t"], "t");
  std::string key = "motion|" + robot_to_xml(model.robot()) + "|q0 " + exact_key({q0.data(), q0.data() + q0.size()}) +
                    "|q1 " + exact_key({q1.data(), q1.data() + q1.size()}) + "|t " +
                    exact_key({t.data(), t.data() + t.size()}) +
                    fmt::format("|{}x{} frames {} hold ", motion_width, motion_height, motion_max_frames) +
                    exact_key({motion_hold_s});
  MatX q = jtraj(q0, q1, t).q;
  return {std::move(model), t, std::move(q), std::move(key)};
}

/// What the picture shows: the motion's duration and the samples drawn (played in real time when animated).
std::string caption(const Motion& m, bool animated) {
  const NumberStyle style = NumberStyle::significant(3);
  return fmt::format("The robot along jtraj(q₀, q₁, t) of this case: {} s, {} of its {} samples drawn{}.",
                     format_number(m.t(m.t.size() - 1) - m.t(0), style), motion_samples(m.q.rows()).size(),
                     m.t.size(), animated ? ", played in real time" : "");
}

Eigen::Vector2d side(const Vec3& p) { return {p.x(), p.z()}; }

/// The chain's joint origins, base to tool, at q.
std::vector<Eigen::Vector2d> chain_at(const Model& model, const VecX& q) {
  const ChainFrames f = chain_frames(model, q);
  std::vector<Eigen::Vector2d> p = {side(f.base.p)};
  for (int i = 0; i < f.n; ++i) p.push_back(side(f.body[static_cast<std::size_t>(i)].p));
  p.push_back(side(f.tool.p));
  return p;
}

std::string side_view(const Motion& m) {
  const std::vector<Eigen::Index> rows = motion_samples(m.q.rows());
  plot2d::Diagram d;
  d.title = "The motion of this case (side view, x–z)";
  const plot2d::Stroke ghost{plot2d::Color::hex(0x9AA5B1), 0.8};
  const plot2d::Stroke path{plot2d::okabe_ito::reddish_purple, 1.4, plot2d::Dash::dashed};
  std::vector<Eigen::Vector2d> tool;
  for (const Eigen::Index r : rows) {
    const std::vector<Eigen::Vector2d> p = chain_at(m.model, m.q.row(r).transpose());
    tool.push_back(p.back());
    const bool end = r == rows.front() || r == rows.back();
    for (std::size_t k = 0; k + 1 < p.size(); ++k) {
      if ((p[k] - p[k + 1]).norm() < 1e-9) continue;
      if (end)
        d.link(p[k], p[k + 1]);
      else
        d.line(p[k], p[k + 1], ghost);
    }
  }
  for (std::size_t k = 0; k + 1 < tool.size(); ++k) d.line(tool[k], tool[k + 1], path);
  d.pivot(chain_at(m.model, m.q.row(0).transpose()).front());
  const std::vector<unsigned char> png = plot2d::render_figure(d, plot2d::Format::png, {motion_width, motion_width});
  return html::image(png, "the robot's motion in this case, seen from the side") + "<div class=\"meta\">" +
         caption(m, false) + " " + fallback_note + "</div>";
}

#if DYNLAB_GRADER_HAVE_RENDER3D
namespace r3 = render3d;

/// One camera for every frame, framed on the drawn poses as ghosts and the first solid.
r3::RenderOptions framed(const Motion& m, const std::vector<Eigen::Index>& rows) {
  std::vector<VecX> poses;
  for (const Eigen::Index r : rows) poses.push_back(m.q.row(r).transpose());
  r3::Scene extent;
  extent.add_ghosts(m.model, poses, 0.25f);
  extent.add_robot(m.model, poses.front());  // ghosts have no pedestal: the solid one frames it
  r3::RenderOptions o;
  o.width = motion_width;
  o.height = motion_height;
  o.fit = r3::FitTo::scene;
  o.margin = 0.05;
  o.camera = r3::camera_for(extent, o);
  return o;
}

/// The frames of the drawn poses, rendered once per sequence of poses in this process: motions
/// that differ only in duration (the lecture's path over 0.5 s and over 2 s, jtraj's quintic in
/// t/T) share their frames and differ only in the delays.
const std::vector<r3::Image>& frames_of(const Motion& m, const std::vector<Eigen::Index>& rows) {
  constexpr std::size_t kept = 8;  // sequences kept (a report has a few motions)
  static std::map<std::string, std::vector<r3::Image>> sequences;
  std::string key = robot_to_xml(m.model.robot()) + "|poses";
  for (const Eigen::Index r : rows) {
    const VecX q = m.q.row(r).transpose();  // a row of the column-major q is not contiguous
    key += " " + exact_key({q.data(), q.data() + q.size()});
  }
  if (const auto it = sequences.find(key); it != sequences.end()) return it->second;
  const r3::RenderOptions view = framed(m, rows);
  std::vector<r3::Image> frames;
  for (const Eigen::Index r : rows) {
    const VecX q = m.q.row(r).transpose();
    r3::Scene scene;
    scene.add_robot(m.model, q);
    scene.add_marker(fkine(m.model, q).p, 0.025, r3::palette::marker, true);  // the tool's point
    frames.push_back(report_renderer().render(scene, view));
  }
  if (sequences.size() >= kept) sequences.clear();
  return sequences[key] = std::move(frames);
}

std::vector<unsigned char> animation(const Motion& m) {
  const std::vector<Eigen::Index> rows = motion_samples(m.q.rows());
  const std::vector<r3::Image>& frames = frames_of(m, rows);
  r3::ApngWriter apng(motion_width, motion_height, static_cast<int>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k)
    apng.add(frames[k], k + 1 < rows.size() ? m.t(rows[k + 1]) - m.t(rows[k]) : motion_hold_s);  // until the next drawn sample
  return apng.finish();
}
#endif

}  // namespace

std::vector<Eigen::Index> motion_samples(Eigen::Index samples, int max_frames) {
  if (samples < 1) return {};
  const Eigen::Index gaps = samples - 1, most = std::max(1, max_frames - 1);
  const Eigen::Index stride = std::max<Eigen::Index>(1, (gaps + most - 1) / most);
  std::vector<Eigen::Index> rows;
  for (Eigen::Index r = 0; r < gaps; r += stride) rows.push_back(r);
  rows.push_back(gaps);
  return rows;
}

bool has_motion(const CaseResult& c) {
  for (const char* name : {"robot", "q0", "q1", "t"})
    if (!c.inputs.contains(name)) return false;
  return c.inputs["robot"].is_string() && c.inputs["t"].is_array() && c.inputs["t"].size() >= 2;
}

std::string motion_picture(const CaseResult& c) {
  if (!has_motion(c)) return "";
  try {
    const Motion m = motion_of(c);
    if (m.q.cols() != m.model.n() || !m.t.allFinite() || !m.q.allFinite()) return "";
    for (Eigen::Index i = 1; i < m.t.size(); ++i)
      if (!(m.t(i) > m.t(i - 1))) return "";
#if DYNLAB_GRADER_HAVE_RENDER3D
    if (render3d_available()) {
      try {
        const std::vector<unsigned char> png = cached_render(m.key, [&] { return animation(m); });
        return html::image(png, "the robot moving along this case's trajectory (animated)") +
               "<div class=\"meta\">" + caption(m, true) + "</div>";
      } catch (const std::exception&) {  // no offscreen context here: the side view instead
      }
    }
#endif
    return side_view(m);
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace dynlab::grader
