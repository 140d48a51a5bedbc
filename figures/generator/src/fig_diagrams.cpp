// The planar sketches: a point on a rotating body, the Newton-Euler data flow on a 3-link arm, and
// the two-link arm holding 10 kg.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "common.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/kinematics/planar_2r.hpp"

namespace dynlab::figures::detail {

using namespace plot2d;
using V2 = Eigen::Vector2d;

namespace {
V2 xy(const Vec3& v) { return {v.x(), v.y()}; }

ArrowStyle arrow_style(const Color& color, double width = 1.6) {
  ArrowStyle s;
  s.color = color;
  s.width = width;
  return s;
}

std::string vec2(const Vec3& v, const char* format = "%.2f") {
  return "(" + num(v.x(), format) + ", " + num(v.y(), format) + ")";
}
}  // namespace

FigurePtr fig_rigid_body(Context& ctx) {
  // The state drawn: the worked example (dynlab/examples), or what a lesson computed. The sketch
  // is the plane of {A}'s x and y axes; a motion out of it is shown projected.
  const examples::RotatingBody& e = ctx.state().rotating_body;
  const FrameMotion& body = e.body;
  const PointMotion& q = e.point;
  const PointVelocityTerms v = point_velocity(body, q);
  const PointAccelerationTerms a = point_acceleration(body, q);
  const Vec3 r = body.R * q.position;  // Q from O, along {A}'s axes
  const bool planar = body.omega.head<2>().isZero(0) && body.omegadot.head<2>().isZero(0) &&
                      r.z() == 0 && body.vdot.z() == 0 && v.total.z() == 0;

  Diagram d;
  d.title = fmt::format("Point Q on a body rotating about O: ω = {} rad/s, ω̇ = {} rad/s²{}",
                        num(planar ? body.omega.z() : body.omega.norm(), "%g"),
                        num(planar ? body.omegadot.z() : body.omegadot.norm(), "%g"),
                        planar ? "" : " (projected on x–y)");
  // The body: an outline around O and Q, drawn for Q at (0.6, 0.35) and carried to where Q is.
  const std::vector<V2> outline0{{-0.25, -0.2}, {0.45, -0.15}, {0.85, 0.3},
                                 {0.7, 0.6},    {0.1, 0.5},    {-0.3, 0.15}};
  const V2 q0(0.6, 0.35), pq = xy(r);
  const double length = pq.norm() > 1e-9 ? pq.norm() : 1.0;  // Q on the axis: a sketch of unit size
  const V2 u0 = q0.normalized(), n0(-u0.y(), u0.x());
  const V2 u = pq.norm() > 1e-9 ? V2(pq / pq.norm()) : V2(1, 0), n(-u.y(), u.x());
  std::vector<V2> outline;
  for (const V2& p : outline0)
    outline.push_back(length / q0.norm() * (p.dot(u0) * u + p.dot(n0) * n));
  for (std::size_t i = 0; i < outline.size(); ++i)
    d.line(outline[i], outline[(i + 1) % outline.size()], Stroke{Color::hex(0x2B2B2B), 1.2});
  const V2 o(0, 0);
  d.pivot(o);
  d.line(o, pq, Stroke{Color::hex(0x777777), 0.8, Dash::dashed});
  d.center_of_mass(pq, 3.5);
  ArcStyle arc;
  arc.radius = 16;
  d.angle_arc(o, 1.7, 3.3, "ω, ω̇", arc);
  d.frame(V2(-0.6, -0.35) * length / q0.norm(), 0, "x̂<sub>A</sub>", "ŷ<sub>A</sub>");
  // Arrows scaled to the sketch: the longest acceleration term reaches half of |r_Q|.
  double largest = 0;
  for (const Vec3* t :
       {&a.origin, &a.tangential, &a.centripetal, &a.coriolis, &a.relative, &a.total})
    largest = std::max(largest, xy(*t).norm());
  const double sa = largest > 0 ? 0.5 * length / largest : 0;
  const double sv = xy(v.total).norm() > 0 ? 0.6 * length / xy(v.total).norm() : 0;
  // The arrows all start at Q, so their heads crowd; they carry no labels of their own but a
  // colour key beside the body names each (a label at each head would overlap the others).
  struct Term {
    V2 vector;
    std::string label;
    Color color;
    double width;
  };
  std::vector<Term> terms{{sv * xy(v.total), fmt::format("v<sub>Q</sub> = {} m/s", num(v.total.norm())),
                           okabe_ito::bluish_green, 1.6}};
  if (!a.origin.isZero(0))
    terms.push_back({sa * xy(a.origin), fmt::format("V̇<sub>BORG</sub> = {} m/s²", num(a.origin.norm())),
                     okabe_ito::sky_blue, 1.6});
  terms.push_back({sa * xy(a.tangential), fmt::format("ω̇ × r = {} m/s²", num(a.tangential.norm())),
                   okabe_ito::orange, 1.6});
  terms.push_back({sa * xy(a.centripetal),
                   fmt::format("ω × (ω × r) = {} m/s²", num(a.centripetal.norm())),
                   okabe_ito::vermillion, 1.6});
  if (!a.coriolis.isZero(0))
    terms.push_back({sa * xy(a.coriolis), fmt::format("2 ω × V = {} m/s²", num(a.coriolis.norm())),
                     okabe_ito::reddish_purple, 1.6});
  if (!a.relative.isZero(0))
    terms.push_back({sa * xy(a.relative), fmt::format("R V̇<sub>Q</sub> = {} m/s²", num(a.relative.norm())),
                     okabe_ito::black, 1.6});
  terms.push_back({sa * xy(a.total), fmt::format("v̇<sub>Q</sub> = {} m/s²", num(a.total.norm())),
                   okabe_ito::blue, 2.2});
  for (const Term& t : terms) d.arrow(pq, pq + t.vector, "", arrow_style(t.color, t.width));
  d.line(pq + sa * xy(a.tangential), pq + sa * xy(a.total), Stroke{Color::hex(0x999999), 0.6, Dash::dotted});
  d.line(pq + sa * xy(a.centripetal), pq + sa * xy(a.total), Stroke{Color::hex(0x999999), 0.6, Dash::dotted});
  // "Q" where no arrow leaves Q: opposite the mean direction of the arrows.
  V2 mean = V2::Zero();
  for (const Term& t : terms)
    if (t.vector.norm() > 0) mean += t.vector.normalized();
  const V2 away = mean.norm() > 1e-9 ? V2(-mean.normalized()) : V2(-u);
  d.text(pq + 0.07 * length * away, "Q", anchor_facing({away.x(), -away.y()}));
  // r_Q a quarter of the way out from O, clear of the arrows at Q's end of the line.
  d.text(0.3 * pq + 0.05 * length * n, "r<sub>Q</sub>", anchor_facing({n.x(), -n.y()}));
  // The key: right of everything drawn, one coloured line per arrow.
  double right = 0, top = -1e300;
  for (const V2& p : outline) {
    right = std::max(right, p.x());
    top = std::max(top, p.y());
  }
  for (const Term& t : terms) right = std::max(right, (pq + t.vector).x());
  std::string key;
  for (const Term& t : terms) {
    auto byte = [](double c) { return static_cast<int>(std::lround(c * 255)); };
    key += fmt::format("{}<span foreground='#{:02X}{:02X}{:02X}'>━━</span>  {}", key.empty() ? "" : "\n",
                       byte(t.color.r), byte(t.color.g), byte(t.color.b), t.label);
  }
  d.text(V2(right + 0.12 * length, top), key, Anchor::top_left);
  return std::make_shared<Diagram>(std::move(d));
}

FigurePtr fig_newton_euler_flow(Context&) {
  const examples::NewtonEulerArm& arm = examples::newton_euler_arm();
  const Model model(arm.robot());
  const VecX q = arm.q, qd = arm.qd, qdd = arm.qdd;
  NewtonEulerData data;
  rne(model, q, qd, qdd, {}, data);

  // Designed for the text block it is printed in (registry: 440 pt wide): four boxes of one
  // quantity a line, and arrow labels that fit their gaps, so nothing crowds at 7 pt.
  Diagram d;
  d.title = fmt::format("Planar 3R arm at q = {}, q̇ = {}, q̈ = {}", bracket(q), bracket(qd), bracket(qdd));
  const double bw = 3.2, bh = 3.9, gap = 2.5;
  auto box = [&](double x0, const std::string& head, const std::string& body) {
    const V2 a(x0, 0), b(x0 + bw, 0), c(x0 + bw, bh), e(x0, bh);
    const Stroke s{Color::hex(0x2B2B2B), 1};
    d.line(a, b, s).line(b, c, s).line(c, e, s).line(e, a, s);
    d.text(V2(x0 + bw / 2, bh - 0.25), "<b>" + head + "</b>", Anchor::top, 0);
    d.text(V2(x0 + bw / 2, bh / 2 - 0.35), body, Anchor::center, 7);
  };
  box(0, "base", fmt::format("ω<sub>0</sub> = 0\nv̇<sub>0</sub> = {}\n(cancels\ngravity)",
                             vec2(model.robot().gravity, "%g")));
  for (int i = 0; i < 3; ++i) {
    const double x0 = (i + 1) * (bw + gap);
    const int k = i + 1;
    box(x0, fmt::format("link {}", k),
        fmt::format("ω<sub>{k}</sub> = {}\nω̇<sub>{k}</sub> = {}\nv̇<sub>{k}</sub> = {}\n"
                    "f<sub>{k}</sub> = {}\nn<sub>{k}</sub> = {}\nτ<sub>{k}</sub> = {} N·m",
                    num(data.omega[i].z()), num(data.omega_dot[i].z()), vec2(data.v_dot[i], "%.1f"),
                    vec2(data.f[i], "%.1f"), num(data.n[i].z()), num(data.tau(i)),
                    fmt::arg("k", k)));
  }
  // Outward arrows (upper half) and inward arrows (lower half) between neighbouring boxes,
  // each labelled with what it carries.
  for (int i = 0; i < 3; ++i) {
    const double x_left = i * (bw + gap) + bw, x_right = x_left + gap;
    const int k = i + 1;
    ArrowStyle out = arrow_style(okabe_ito::blue);
    out.label_place = LabelPlace::middle;
    out.label_size = 8;
    d.arrow(V2(x_left + 0.15, bh * 0.62), V2(x_right - 0.15, bh * 0.62),
            fmt::format("ω<sub>{0}</sub>, ω̇<sub>{0}</sub>, v̇<sub>{0}</sub>", k), out);
    ArrowStyle in = arrow_style(okabe_ito::vermillion);
    in.label_place = LabelPlace::middle;
    in.label_size = 8;
    d.arrow(V2(x_right - 0.15, bh * 0.2), V2(x_left + 0.15, bh * 0.2),
            fmt::format("f<sub>{0}</sub>, n<sub>{0}</sub>", k), in);
  }
  const double width = 4 * bw + 3 * gap;
  d.text(V2(width / 2, bh + 0.5), "outward, i = 1 → 3: ω<sub>i</sub>, ω̇<sub>i</sub>, v̇<sub>i</sub>, each in frame {i}",
         Anchor::bottom, 0);
  d.text(V2(width / 2, -0.5),
         "inward, i = 3 → 1: f<sub>i</sub>, n<sub>i</sub> exerted on link i by link i−1; "
         "τ<sub>i</sub> = n<sub>i</sub>·Ẑ<sub>i</sub>",
         Anchor::top, 0);
  return std::make_shared<Diagram>(std::move(d));
}

namespace {

/// Where the base frame's axes stand clear of a planar arm (its joints and tip, from the base):
/// the first of a few spots beside the base whose axes keep a distance from every link and its
/// dimension line, else the clearest. `scale` is half the arm's reach.
V2 clear_of_arm(const std::vector<V2>& points, double scale) {
  const auto distance_to_segment = [](const V2& x, const V2& a, const V2& b) {
    const double t = std::clamp((x - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-12), 0.0, 1.0);
    return (x - (a + t * (b - a))).norm();
  };
  const auto clearance = [&](const V2& origin) {
    double nearest = 1e300;  // from the frame's middle and its two arrows' ends
    for (const V2& x : {V2(origin + V2(0.15, 0.15) * scale), V2(origin + V2(0.3, 0) * scale),
                        V2(origin + V2(0, 0.3) * scale)})
      for (std::size_t i = 0; i + 1 < points.size(); ++i)
        nearest = std::min(nearest, distance_to_segment(x, points[i], points[i + 1]));
    return nearest / scale;
  };
  V2 best = V2(-0.45, 0.25) * scale;
  for (const V2& spot : {V2(-0.45, 0.25), V2(-0.55, -0.5), V2(0.25, -0.5), V2(-0.9, 0.6), V2(0.6, 0.25)}) {
    const V2 origin = points.front() + spot * scale;
    if (clearance(origin) > 0.45) return origin;
    if (clearance(origin) > clearance(best)) best = origin;
  }
  return best;
}

}  // namespace

FigurePtr fig_two_link_statics(Context& ctx) {
  // The state drawn: the worked example (dynlab/examples), or the lesson's arm, load and pose.
  const examples::StaticsArm& arm = ctx.state().statics;
  const double l1 = arm.l1, l2 = arm.l2, t1 = arm.theta(0), t2 = arm.theta(1);
  const V2 force = arm.tip_force();
  const Eigen::Vector2d tau = arm.torques();
  const Planar2rPoints joints = planar_2r_fkine(l1, l2, arm.theta);
  const V2 p0 = joints.base, p1 = joints.elbow, p2 = joints.tip;
  // The angles in degrees to a tenth, as the workbook's text gives them (the lesson takes radians).
  const auto degrees = [](double rad) { return num(std::round(rad * 1800 / M_PI) / 10, "%g") + "°"; };
  Diagram d;
  d.title = fmt::format(
      "Two-link arm holding {} kg at θ<sub>1</sub> = {}, θ<sub>2</sub> = {}: τ = J<sup>T</sup>F",
      num(arm.load_mass, "%g"), degrees(t1), degrees(t2));
  d.pivot(p0).link(p0, p1).link(p1, p2).joint(p1);
  d.center_of_mass(p2, 4);
  // The load's arrow hangs from the tip; its label stands beside the head, on the side away from
  // link 2 (which comes into the tip from the elbow), so that neither crosses the other.
  const V2 head = p2 + V2(0, -0.6) * (l1 + l2) / 2;
  ArrowStyle load = arrow_style(okabe_ito::vermillion, 2);
  d.arrow(p2, head, "", load);
  const bool elbow_left = p1.x() <= p2.x();
  d.text(head + V2(elbow_left ? 0.04 : -0.04, 0) * (l1 + l2) / 2,
         fmt::format("F = {} N\n({} kg · g, g = {} m/s²)", num(force.norm(), "%.1f"), num(arm.load_mass, "%g"),
                     num(arm.g, "%g")),
         elbow_left ? Anchor::left : Anchor::right);
  ArcStyle arc;
  arc.radius = 22;
  arc.color = okabe_ito::blue;
  // Each torque's arc, its label at its middle, centred in the wedge below the joint that no link
  // enters: at the base between the ground (straight down) and link 1, at the elbow between link 1
  // (back to the base) and link 2, below.
  auto arc_for = [&](const V2& at, double centre, double value, const std::string& label) {
    // Counter-clockwise for a positive torque, clockwise for a negative one.
    if (value >= 0)
      d.angle_arc(at, centre - 1.55, centre + 1.55, label, arc);
    else
      d.angle_arc(at, centre + 1.55, centre - 1.55, label, arc);
  };
  // The arcs carry the names only (short enough for any wedge); the values stand below the arm.
  arc_for(p0, (t1 - M_PI / 2) / 2, tau(0), "τ<sub>1</sub>");
  arc_for(p1, t1 + (t2 - M_PI) / 2, tau(1), "τ<sub>2</sub>");
  const double lowest = std::min({p0.y(), p1.y(), p2.y(), head.y()});
  const double leftmost = std::min({p0.x(), p1.x(), p2.x()});
  d.text(V2(leftmost, lowest - 0.3 * (l1 + l2) / 2),
         fmt::format("τ<sub>1</sub> = {} N·m,  τ<sub>2</sub> = {} N·m", num(tau(0), "%.1f"), num(tau(1), "%.1f")),
         Anchor::top_left);
  DimensionStyle dim;
  dim.offset = 30;
  d.dimension(p0, p1, fmt::format("l<sub>1</sub> = {} m", num(l1, "%g")), dim);
  // l₂'s dimension stands to the left of elbow → tip; where link 2 is nearly upright that is the
  // side the load's label may take, and then the dimension goes to the other side.
  const V2 along = (p2 - p1).normalized();
  const bool dimension_left = -along.y() < 0, label_left = !elbow_left;
  DimensionStyle dim2 = dim;
  if (std::abs(along.y()) > 0.7 && dimension_left == label_left) dim2.offset = -dim.offset;
  d.dimension(p1, p2, fmt::format("l<sub>2</sub> = {} m", num(l2, "%g")), dim2);
  d.frame(clear_of_arm({p0, p1, p2}, (l1 + l2) / 2), 0, "x̂<sub>0</sub>", "ŷ<sub>0</sub>");
  return std::make_shared<Diagram>(std::move(d));
}

}  // namespace dynlab::figures::detail
