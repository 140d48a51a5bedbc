#include "arm_figure.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/kinematics/fkine.hpp"
#include "dynlab/plot2d/ticks.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::ethics::detail {

namespace {

/// The region's limits from the data, for the title: the force threshold and, where the exercise
/// gives a contact area, the pressure limit's force p_max · A; the lower one governs.
std::string limits_line(const SafetyReference& ref, const SafetyExercise& exercise) {
  const auto n = [](double v) { return format_number(v, NumberStyle::shortest()); };
  if (!(ref.pressure_force > 0)) return fmt::format("limit: {} N force threshold", n(ref.threshold.force));
  const bool pressure_governs = ref.pressure_force < ref.threshold.force;
  return fmt::format("limits: {} N force threshold{};\n{} N pressure limit: {} N/cm² on {} cm²{}",
                     n(ref.threshold.force), pressure_governs ? "" : " (governs)", n(ref.pressure_force),
                     n(ref.threshold.pressure), n(exercise.contact_area), pressure_governs ? " (governs)" : "");
}

}  // namespace

plot2d::Diagram arm_diagram(const Catalogue& catalogue, const SafetyExercise& exercise,
                            const std::string& stated_force) {
  using Eigen::Vector2d;
  const Model model = exercise_model(exercise);
  const ChainFrames frames = chain_frames(model, exercise.q);
  const int a = exercise.view[0], b = exercise.view[1];
  const auto project = [&](const Vec3& p) { return Vector2d(p(a), p(b)); };

  // The joint chain as seen from the side: base, each link frame's origin, the tool point.
  std::vector<Vector2d> points{project(frames.base.p)};
  for (int i = 0; i < frames.n; ++i)
    points.push_back(project(frames.link[static_cast<std::size_t>(i)].p));
  points.push_back(project(frames.tool.p));
  double reach = 0;
  for (std::size_t i = 1; i < points.size(); ++i) reach += (points[i] - points[i - 1]).norm();
  if (reach <= 0) reach = 1;
  std::vector<Vector2d> chain{points.front()};
  for (std::size_t i = 1; i < points.size(); ++i)
    if ((points[i] - chain.back()).norm() > 0.04 * reach) chain.push_back(points[i]);
  if ((chain.back() - points.back()).norm() > 1e-12) chain.back() = points.back();

  plot2d::Diagram d;
  const char* axes = "xyz";
  VecX degrees = exercise.q * (180.0 / M_PI);
  std::string q;
  for (Eigen::Index i = 0; i < degrees.size(); ++i)
    q += (i ? ", " : "") + plot2d::format_number(degrees(i), "%.0f°");
  d.title = fmt::format("{} at q = ({})\nside view: {} to the right, {} up", escape_markup(exercise.robot),
                        q, axes[a], axes[b]);
  d.theme.base_size = 8.5;
  d.theme.title_size = 9;
  d.margin = 6;

  const plot2d::LinkStyle link;
  for (std::size_t i = 1; i < chain.size(); ++i) d.link(chain[i - 1], chain[i], link);
  d.pivot(chain.front());
  for (std::size_t i = 1; i + 1 < chain.size(); ++i) d.joint(chain[i]);
  plot2d::JointStyle tool;
  tool.radius = 3;
  tool.pin = false;
  tool.fill = plot2d::okabe_ito::black;
  d.joint(chain.back(), tool);

  // The force along u at the tool, pressing on the person's body region (a grey surface).
  const Vector2d tip = chain.back();
  const Vector2d u(exercise.direction(a), exercise.direction(b));
  const ForceThreshold* threshold = catalogue.thresholds.find(exercise.region);
  const SafetyReference ref = solve_safety(catalogue, exercise);
  const std::string region =
      threshold ? fmt::format("{}\n{} N limit", escape_markup(threshold->title),
                              format_number(ref.limit, NumberStyle::shortest()))
                : std::string();
  if (threshold) d.title += "\n" + limits_line(ref, exercise);
  const std::string label = trim(stated_force).empty()
                                ? std::string("<i>u</i>")
                                : fmt::format("F = {}", escape_markup(trim(stated_force)));
  plot2d::ArrowStyle arrow;
  arrow.color = plot2d::okabe_ito::vermillion;
  arrow.width = 2;
  arrow.label_place = plot2d::LabelPlace::middle;
  if (u.norm() > 0.2) {
    const Vector2d un = u.normalized();
    const Vector2d head = tip + 0.34 * reach * un;
    d.arrow(tip, head, label, arrow);
    const Vector2d centre = head + 0.02 * reach * un;
    Vector2d across(-un.y(), un.x());
    if (across.y() > 0 || (across.y() == 0 && across.x() < 0)) across = -across;  // points down
    d.line(centre - 0.14 * reach * across, centre + 0.14 * reach * across,
           plot2d::Stroke{plot2d::Color::hex(0xB8B8B8), 5});
    if (!region.empty()) {
      const Vector2d end = centre + 0.14 * reach * across;  // the lower end of the surface
      d.text(end + 0.02 * reach * across, region, plot2d::anchor_facing({across.x(), -across.y()}));
    }
  } else {
    d.text(tip, fmt::format("  {} ⊥ view ({})", label, region), plot2d::Anchor::left);
  }
  return d;
}

}  // namespace dynlab::ethics::detail
