// The robot skeleton of a Scene: links, joint housings, pedestal and flange from the joint axes.
//
// A robot's skeleton follows its kinematics, whatever the convention: between consecutive joint
// axes z_i and z_{i+1} the link runs along axis i to the foot of their common normal (the DH
// offset d), along the common normal (the DH length a), then along axis i+1 to the next joint.
// Short runs along an axis are covered by that joint's housing; long ones become tubes. Radii
// taper from the base to the tool and scale with the robot's reach and its longest segment.
#include "skeleton.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "dynlab/kinematics/common_normal.hpp"
#include "meshes.hpp"

namespace dynlab::render3d::detail {
namespace {

/// The route of a link from the line (a0, za) to the line (b0, zb) (zb may be null: then b0 is an
/// end point): A = a0, B on axis a, C on axis b, D = b0. B and C are the feet of lib's common
/// normal, unless the axes are parallel or the feet lie far beyond the two points (nearly
/// parallel axes): then the link runs along axis a to the foot of the perpendicular from b0.
struct Route {
  Vec3 A, B, C, D;
};
Route route(const Vec3& a0, const Vec3& za, const Vec3& b0, const Vec3* zb) {
  const double span = (a0 - b0).norm();
  const auto near = [span](double u) { return std::abs(u) <= 2 * span + 1e-9; };
  if (zb) {
    if (const std::optional<CommonNormal> n = common_normal(a0, za, b0, *zb);
        n && near(n->s) && near(n->t))
      return {a0, n->on_a, n->on_b, b0};
  }
  return {a0, a0 + foot_on_line(a0, za, b0) * za, b0, b0};
}

struct Housing {
  double lo = 0, hi = 0;  // extent along the joint axis from its origin
  double r = 0;           // housing radius
  double link_r = 0;      // the tube radius at this joint
  bool roll = false;      // the next link leaves along this joint's axis: drawn as a collar
  double drum_lo = 0, drum_hi = 0;  // what is actually drawn along the axis
};

}  // namespace

void build_robot(const RobotItem& R, BuiltScene& out, Group& g, Group& overlay, bool has_ground,
                 double ground_z) {
  const RobotStyle& st = R.style;
  const int n = R.n;
  const double S = R.reach > 1e-6 ? R.reach : 0.5;
  Mesh mesh(g);
  auto col = [&](const Colour& c) { mesh.colour(c.with_alpha(c.a * st.alpha)); };

  std::vector<Vec3> o(n), z(n), fixed(n);
  for (int i = 0; i < n; ++i) {
    o[i] = R.body[i].p;
    z[i] = R.body[i].R.col(2);
    fixed[i] = R.type[i] == JointType::prismatic ? Vec3(o[i] - R.motion[i] * z[i]) : o[i];
  }
  // Route k runs from joint k-1 (the base for k = 0) to joint k's fixed point (the tool, k = n).
  std::vector<Route> routes(n + 1);
  for (int k = 0; k <= n; ++k) {
    const Vec3 a0 = k == 0 ? R.base.p : o[k - 1];
    const Vec3 za = k == 0 ? Vec3(R.base.R.col(2)) : z[k - 1];
    const Vec3 b0 = k < n ? fixed[k] : R.tool.p;
    routes[k] = route(a0, za, b0, k < n ? &z[k] : nullptr);
  }
  // Arc length along the chain and the radius taper.
  std::vector<double> s_at(n + 1, 0);  // arc length at joint k (k = n: the tool)
  double total = 0, longest = 0;
  for (int k = 1; k <= n; ++k) {
    const Route& r = routes[k];
    const double l1 = (r.B - r.A).norm(), l2 = (r.C - r.B).norm(), l3 = (r.D - r.C).norm();
    longest = std::max({longest, l1, l2, l3});
    if (R.type[k - 1] == JointType::prismatic)
      longest = std::max(longest, std::abs(R.motion[k - 1]));
    total += l1 + l2 + l3;
    s_at[k] = total;
  }
  double R0 = 0.085 * S;
  if (longest > 1e-9) R0 = std::min(R0, 0.2 * longest);
  R0 = st.thickness * std::max(R0, 0.02 * S);
  auto radius_at = [&](double s) { return R0 * (1 - 0.45 * (total > 0 ? s / total : 0)); };

  std::vector<Housing> hs(n);
  for (int k = 0; k < n; ++k) {
    hs[k].link_r = radius_at(s_at[k]);
    hs[k].r = 1.3 * hs[k].link_r;
    const double h = 1.05 * hs[k].r;
    hs[k].lo = -h;
    hs[k].hi = h;
  }
  // Tube radius of route k (k >= 1): the taper at its middle.
  auto route_r = [&](int k) { return radius_at(0.5 * (s_at[k - 1] + s_at[k])); };
  // Which axial runs the housings absorb.
  std::vector<bool> draw_ab(n + 1, true), draw_cd(n + 1, true);
  for (int k = 1; k <= n; ++k) {
    const Route& r = routes[k];
    const int j = k - 1;  // joint at the start of route k
    // Past the foot of the common normal only as far as a tube continues from there (else the
    // run would poke out through the neighbouring joint sitting at that foot).
    const double pad = (r.C - r.B).norm() > 1e-9 ? 1.1 * route_r(k) : 0.0;
    const double s_out = (r.B - r.A).dot(z[j]);
    if (std::abs(s_out) <= 3 * hs[j].r) {
      draw_ab[k] = false;
      hs[j].lo = std::min(hs[j].lo, s_out - pad);
      hs[j].hi = std::max(hs[j].hi, s_out + pad);
    }
    if (k < n) {
      const double t_in = (r.C - r.D).dot(z[k]);
      if (std::abs(t_in) <= 3 * hs[k].r) {
        draw_cd[k] = false;
        hs[k].lo = std::min(hs[k].lo, t_in - pad);
        hs[k].hi = std::max(hs[k].hi, t_in + pad);
      }
    }
  }

  // Roll joints (the next link runs along the axis, like a Puma's wrist roll): a collar on the
  // outgoing tube, just clear of whatever the joint sits on. Others: a drum across the axis.
  for (int k = 0; k < n; ++k) {
    Housing& h = hs[k];
    h.drum_lo = h.lo;
    h.drum_hi = h.hi;
    const Route& out_route = routes[k + 1];
    const double s_out = (out_route.B - out_route.A).dot(z[k]);
    h.roll = R.type[k] == JointType::revolute && draw_ab[k + 1] && s_out > 0;
    if (!h.roll) continue;
    double c0 = -0.3 * h.r;  // on the base: sit on the pedestal
    if (k > 0) {
      const Housing& p = hs[k - 1];
      const double c = z[k - 1].dot(z[k]);
      const double reach_prev = (fixed[k - 1] - fixed[k]).dot(z[k]) +
                                std::max(p.drum_lo * c, p.drum_hi * c) +
                                p.r * std::sqrt(std::max(0.0, 1 - c * c));
      c0 = std::max(reach_prev, route_r(k)) + 0.08 * h.r;
    }
    const double len = std::min(0.9 * h.r, 0.45 * s_out);
    if (c0 + len > s_out) c0 = std::max(0.0, s_out - len);
    h.drum_lo = c0;
    h.drum_hi = c0 + len;
  }

  // Where the tool flange goes: on the last housing's face when the tool point is inside it
  // (a Puma's wrist centre), else with its face on the tool point, across the last segment.
  bool flange_outside = false;
  Vec3 flange_centre = R.tool.p, flange_normal = R.tool.R.col(2);
  if (n > 0) {
    const int j = n - 1;
    const Route& r = routes[n];
    for (const Vec3& seg : {Vec3(r.D - r.C), Vec3(r.C - r.B), Vec3(r.B - r.A)})
      if (seg.norm() > 1e-9) {
        flange_normal = seg.normalized();
        break;
      }
    const Vec3 rel = R.tool.p - fixed[j];
    const double axial = rel.dot(z[j]);
    const double radial = (rel - axial * z[j]).norm();
    const Housing& h = hs[j];
    const bool inside = radial < h.r && axial >= h.drum_lo && axial <= h.drum_hi;
    if (inside) {
      const double along =
          flange_normal.dot(z[j]) != 0 ? flange_normal.dot(z[j]) : R.tool.R.col(2).dot(z[j]);
      const double side = along >= 0 ? 1 : -1;
      flange_normal = side * z[j];
      flange_centre = fixed[j] + flange_normal * (side > 0 ? h.drum_hi : -h.drum_lo) +
                      flange_normal * 0.06 * h.r;
    } else {
      flange_outside = st.flange_disc;
      flange_centre = R.tool.p - flange_normal * 0.3 * h.r;
    }
  }

  // Links.
  col(st.link);
  for (int k = 1; k <= n; ++k) {
    const Route& r = routes[k];
    const double tr = route_r(k);
    std::vector<std::pair<Vec3, Vec3>> segs;
    if (draw_ab[k] && (r.B - r.A).norm() > 1e-9) segs.emplace_back(r.A, r.B);
    if ((r.C - r.B).norm() > 1e-9) segs.emplace_back(r.B, r.C);
    if (draw_cd[k] && (r.D - r.C).norm() > 1e-9) segs.emplace_back(r.C, r.D);
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const bool under_flange = k == n && flange_outside && i + 1 == segs.size();
      mesh.tube(segs[i].first, under_flange ? flange_centre : segs[i].second, tr, 40, true,
                !under_flange);
    }
  }
  // Joints.
  for (int k = 0; k < n; ++k) {
    const Housing& h = hs[k];
    const Transform f = frame_along(fixed[k], z[k]);
    if (h.roll) {
      const double tr = 1.2 * route_r(k + 1);
      col(st.joint);
      mesh.cylinder(f, tr, h.drum_lo, h.drum_hi, 0.15 * tr, 48);
      col(st.flange);
      const double mid = 0.5 * (h.drum_lo + h.drum_hi), w = 0.06 * (h.drum_hi - h.drum_lo);
      mesh.cylinder(f, 1.04 * tr, mid - w, mid + w, 0.01 * tr, 48);
    } else if (R.type[k] == JointType::revolute) {
      // The joint itself: a dark drum of its own length; any offset run it absorbs along the
      // axis belongs to the link and is drawn in link colour, a little slimmer.
      const double core = 1.05 * h.r;
      col(st.joint);
      mesh.cylinder(f, h.r, -core, core, 0.12 * h.r, 48);
      col(st.link);
      if (h.hi > core + 1e-9) mesh.cylinder(f, 0.9 * h.r, core - 0.1 * h.r, h.hi, 0.1 * h.r, 48);
      if (h.lo < -core - 1e-9) mesh.cylinder(f, 0.9 * h.r, h.lo, -core + 0.1 * h.r, 0.1 * h.r, 48);
      col(st.joint);
      // A lighter end ring on each face so the axis direction reads.
      col(st.flange);
      if (h.hi <= core + 1e-9)
        mesh.cylinder(f, 0.55 * h.r, core - 0.01 * h.r, core + 0.06 * h.r, 0.02 * h.r, 40);
      if (h.lo >= -core - 1e-9)
        mesh.cylinder(f, 0.55 * h.r, -core - 0.06 * h.r, -core + 0.01 * h.r, 0.02 * h.r, 40);
    } else {
      // Sleeve around the fixed point, ram out to the moving origin.
      const double d = R.motion[k];
      const double ram_len = std::max({std::abs(d), R.travel[k], 2 * (h.hi - h.lo)});
      col(st.joint);
      Transform sleeve = f;
      sleeve.p = f * Vec3(0, 0, 0.5 * (h.lo + h.hi));
      mesh.box(sleeve, Vec3(1.25 * h.link_r, 1.25 * h.link_r, 0.5 * (h.hi - h.lo)));
      col(st.flange);
      const double back = std::min(h.lo, d - ram_len);
      mesh.beam(f * Vec3(0, 0, back), o[k] + 0.4 * h.r * z[k], 0.8 * h.link_r);
      col(st.joint);
      Transform cap = frame_along(o[k], z[k]);
      mesh.box(cap, Vec3(1.05 * h.link_r, 1.05 * h.link_r, 0.6 * h.r));
    }
  }
  // Base: the run from the base frame to joint 1, and the pedestal.
  const double base_r = n > 0 ? 1.15 * hs[0].r : 0.05 * S;
  col(st.base);
  {
    const Route& r = routes[0];
    if ((r.D - r.A).norm() > 1e-9) {
      mesh.tube(r.A, r.B, 0.85 * base_r);
      mesh.tube(r.B, r.C, 0.85 * base_r);
      mesh.tube(r.C, r.D, 0.85 * base_r);
    }
  }
  if (st.pedestal && has_ground && n > 0) {
    const Vec3 P = R.base.p;
    const double plinth_t = 0.32 * base_r;
    const Vec3 z0 = z[0];
    Vec3 column_xy = P;
    double top = P.z();
    const bool coaxial = (fixed[0] - P).norm() < 1e-9 || (routes[0].D - routes[0].A).norm() < 1e-9;
    if (std::abs(z0.z()) > 0.9) {
      // A vertical first axis: the column stands under it.
      const double ends[2] = {fixed[0].z() + hs[0].drum_lo * z0.z(),
                              fixed[0].z() + hs[0].drum_hi * z0.z()};
      top = coaxial ? std::min(ends[0], ends[1]) + 0.05 * base_r : P.z();
      column_xy = coaxial ? fixed[0] : P;
    } else {
      // Horizontal first axis: the column stands behind the first housing, with a mount.
      const Vec3 zh = Vec3(z0.x(), z0.y(), 0).normalized();
      const double behind = -hs[0].drum_lo * std::abs(z0.dot(zh));
      column_xy = fixed[0] - zh * (behind + 0.9 * base_r);
      top = fixed[0].z() + 0.8 * hs[0].r;
      const Transform mf = frame_along(fixed[0], z0);
      mesh.cylinder(mf, 0.8 * hs[0].r, hs[0].drum_lo - 1.0 * base_r, hs[0].drum_lo + 0.01 * base_r,
                    0.05 * hs[0].r, 48);
    }
    const Vec3 foot(column_xy.x(), column_xy.y(), ground_z);
    if (top > ground_z + plinth_t) {
      mesh.cylinder(frame_along(foot, Vec3::UnitZ()), base_r, plinth_t * 0.5, top - ground_z,
                    0.08 * base_r, 64);
    }
    // The plinth: a square slab, its sides along the base frame's x (projected).
    Vec3 bx = R.base.R.col(0);
    bx.z() = 0;
    if (bx.norm() < 1e-6) bx = Vec3::UnitX();
    bx.normalize();
    Transform slab;
    slab.R.col(0) = bx;
    slab.R.col(1) = Vec3::UnitZ().cross(bx);
    slab.R.col(2) = Vec3::UnitZ();
    slab.p = foot + Vec3(0, 0, 0.5 * plinth_t);
    col(st.base.with_alpha(st.base.a));
    mesh.box(slab, Vec3(2.0 * base_r, 2.0 * base_r, 0.5 * plinth_t));
    for (double sx : {-1.0, 1.0})
      for (double sy : {-1.0, 1.0}) {
        col(st.joint);
        const Vec3 bolt = slab * Vec3(sx * 1.55 * base_r, sy * 1.55 * base_r, 0.5 * plinth_t);
        mesh.cylinder(frame_along(bolt, Vec3::UnitZ()), 0.13 * base_r, 0, 0.12 * base_r,
                      0.03 * base_r, 20);
      }
    out.fit_reach.push_back(foot + slab.R * Vec3(2 * base_r, 2 * base_r, 0));
    out.fit_reach.push_back(foot + slab.R * Vec3(-2 * base_r, 2 * base_r, 0));
    out.fit_reach.push_back(foot + slab.R * Vec3(2 * base_r, -2 * base_r, 0));
    out.fit_reach.push_back(foot + slab.R * Vec3(-2 * base_r, -2 * base_r, 0));
  }
  // Tool flange.
  if (st.flange_disc && n > 0) {
    const Housing& h = hs[n - 1];
    const double fr = std::max(0.85 * h.r, 1.3 * route_r(n)), ft = 0.3 * h.r;
    col(st.flange);
    const Transform ff = frame_along(flange_centre, flange_normal);
    mesh.cylinder(ff, fr, 0, ft, 0.08 * fr, 48);
    col(st.joint);
    mesh.cylinder(ff, 0.45 * fr, ft - 0.01 * fr, ft + 0.12 * fr, 0.04 * fr, 32);
  }
  // Frame triads (overlays on a solid robot: they sit inside housings and show through).
  const double fl = st.frame_length > 0 ? st.frame_length : 0.16 * S;
  Mesh frames_mesh(st.alpha < 1 ? g : overlay);
  if (st.frames & frames_base) triad(frames_mesh, R.base, fl);
  if (st.frames & frames_tool) triad(frames_mesh, R.tool, fl);
  for (int k = 0; k < n; ++k) {
    if (st.frames & frames_body) triad(frames_mesh, R.body[k], fl);
    if (st.frames & frames_link) triad(frames_mesh, R.link[k], fl);
  }
  // Points that must be in view, and the framing envelope.
  for (int k = 0; k <= n; ++k) {
    const Route& r = routes[k];
    const std::string who = k == 0  ? "the base"
                            : k < n ? "link " + std::to_string(k)
                                    : "the tool link";
    out.link_points.push_back({who + " (start)", r.A});
    out.link_points.push_back({who + " (offset)", r.B});
    out.link_points.push_back({who + " (normal)", r.C});
    out.link_points.push_back({k < n ? "joint " + std::to_string(k + 1) : "the tool", r.D});
  }
  const double pad = 1.5 * R0;
  for (const Vec3& p : R.envelope) {
    const Vec3 d = p - R.base.p;
    const double len = d.norm();
    out.fit_reach.push_back(len > 1e-9 ? Vec3(p + d / len * pad) : p);
  }
}

}  // namespace dynlab::render3d::detail
