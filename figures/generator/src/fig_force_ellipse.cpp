// The two-link arm's force ellipse Fᵀ J Jᵀ F ≤ 1 at its tip (lib's planar_2r_force_ellipse).
#include "fig_force_ellipse.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dynlab/dynamics/force_ellipsoid.hpp"
#include "dynlab/examples/force_ellipse.hpp"
#include "dynlab/kinematics/planar_2r.hpp"

namespace dynlab::figures::detail {

using namespace plot2d;

FigurePtr fig_force_ellipse(Context&) {
  using V2 = Eigen::Vector2d;
  const examples::ForceEllipseArm& arm = examples::force_ellipse_arm();
  const ForceEllipse2 e = planar_2r_force_ellipse(arm.l1, arm.l2, arm.theta);
  const Planar2rPoints p = planar_2r_fkine(arm.l1, arm.l2, arm.theta);
  // Drawn at the tip in metres: the largest semi-axis as long as half the arm's reach.
  const double scale = 0.5 * (arm.l1 + arm.l2) / 2 / e.semi_axes(0);
  Diagram d;
  d.title = fmt::format(
      "Force ellipse at θ<sub>1</sub> = {}°, θ<sub>2</sub> = {}°: the tip forces that "
      "‖τ‖ ≤ 1 N·m balances",
      num(arm.theta(0) * 180 / M_PI, "%g"), num(arm.theta(1) * 180 / M_PI, "%g"));
  d.pivot(p.base).link(p.base, p.elbow).link(p.elbow, p.tip).joint(p.elbow);
  const Stroke outline{okabe_ito::blue, 1.6};
  const int segments = 96;
  for (int k = 0; k < segments; ++k) {
    auto at = [&](int i) {
      const double a = 2 * M_PI * i / segments;
      return V2(p.tip + scale * e.axes * V2(std::cos(a), std::sin(a)).cwiseProduct(e.semi_axes));
    };
    d.line(at(k), at(k + 1), outline);
  }
  // Each semi-axis is named just outside the ellipse, past its arrow's head: on the head the
  // label would sit on the outline it names.
  const char* names[2] = {"strongest", "weakest"};
  for (int i = 0; i < 2; ++i) {
    const V2 head = p.tip + scale * e.semi_axes(i) * e.axes.col(i);
    d.arrow(p.tip, head, "", ArrowStyle{i ? okabe_ito::vermillion : okabe_ito::bluish_green});
    const V2 u = e.axes.col(i);
    // The label's corner nearest the head, so it leans away from the arm as the axis does.
    const bool left = u.x() < 0;
    const Anchor anchor = std::abs(u.y()) > std::abs(u.x())
                              ? (u.y() < 0 ? (left ? Anchor::top_right : Anchor::top_left)
                                           : (left ? Anchor::bottom_right : Anchor::bottom_left))
                              : (left ? Anchor::right : Anchor::left);
    d.text(head + 0.04 * (arm.l1 + arm.l2) * u, fmt::format("{}: {} N", names[i], num(e.semi_axes(i), "%.2f")),
           anchor);
  }
  d.frame(V2(-0.45, 0.25) * (arm.l1 + arm.l2) / 2, 0, "x̂<sub>0</sub>", "ŷ<sub>0</sub>");
  return std::make_shared<Diagram>(std::move(d));
}

}  // namespace dynlab::figures::detail
