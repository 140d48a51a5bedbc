// The triangle primitives of render3d's tessellation: surfaces of revolution, boxes, ellipsoids,
// torus arcs, and the arrows and triads made of them.
#include "meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dynlab::render3d::detail {
namespace {

constexpr double pi = 3.14159265358979323846;

std::uint8_t to_byte(float v) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

Vec3 perpendicular(const Vec3& a) {
  const Vec3 ref = std::abs(a.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  return a.cross(ref).normalized();
}

/// A frame at `origin` whose z is the unit vector `axis`.
Transform frame_along(const Vec3& origin, const Vec3& axis) {
  Transform T;
  const Vec3 x = perpendicular(axis);
  T.R.col(0) = x;
  T.R.col(1) = axis.cross(x);
  T.R.col(2) = axis;
  T.p = origin;
  return T;
}

void Mesh::colour(const Colour& c) {
  rgba_[0] = to_byte(c.r);
  rgba_[1] = to_byte(c.g);
  rgba_[2] = to_byte(c.b);
  rgba_[3] = to_byte(c.a);
}

void Mesh::vertex(const Vec3& p, const Vec3& n) {
  Vertex v{};
  for (int k = 0; k < 3; ++k) {
    v.p[k] = static_cast<float>(p[k]);
    v.n[k] = static_cast<float>(n[k]);
  }
  for (int k = 0; k < 4; ++k) v.c[k] = rgba_[k];
  group_->vertices.push_back(v);
}

void Mesh::triangle(const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1, const Vec3& p2,
                    const Vec3& n2) {
  vertex(p0, n0);
  vertex(p1, n1);
  vertex(p2, n2);
}

void Mesh::lathe(const Transform& frame, const std::vector<std::pair<Ring, Ring>>& bands,
                 int segments) {
  for (const auto& [a, b] : bands) {
    for (int j = 0; j < segments; ++j) {
      const double t0 = 2 * pi * j / segments, t1 = 2 * pi * (j + 1) / segments;
      const Vec3 e0(std::cos(t0), std::sin(t0), 0), e1(std::cos(t1), std::sin(t1), 0);
      auto P = [&](const Ring& r, const Vec3& e) {
        return frame * Vec3(r.r * e.x(), r.r * e.y(), r.z);
      };
      auto N = [&](const Ring& r, const Vec3& e) {
        return (frame.R * Vec3(r.nr * e.x(), r.nr * e.y(), r.nz)).normalized();
      };
      triangle(P(a, e0), N(a, e0), P(b, e1), N(b, e1), P(b, e0), N(b, e0));
      triangle(P(a, e0), N(a, e0), P(a, e1), N(a, e1), P(b, e1), N(b, e1));
    }
  }
}

void Mesh::cylinder(const Transform& frame, double r, double z0, double z1, double c, int segments,
                    bool caps) {
  if (z1 < z0) std::swap(z0, z1);
  c = std::min({c, 0.45 * (z1 - z0), 0.45 * r});
  const double s = std::sqrt(0.5);
  std::vector<std::pair<Ring, Ring>> bands;
  if (caps) bands.push_back({{0, z0, 0, -1}, {r - c, z0, 0, -1}});
  if (c > 0) bands.push_back({{r - c, z0, s, -s}, {r, z0 + c, s, -s}});
  bands.push_back({{r, z0 + c, 1, 0}, {r, z1 - c, 1, 0}});
  if (c > 0) bands.push_back({{r, z1 - c, s, s}, {r - c, z1, s, s}});
  if (caps) bands.push_back({{r - c, z1, 0, 1}, {0, z1, 0, 1}});
  lathe(frame, bands, segments);
}

void Mesh::cone(const Transform& frame, double r, double z0, double length, int segments) {
  const Vec3 n = Vec3(length, 0, r).normalized();
  lathe(frame,
        {{{0, z0, 0, -1}, {r, z0, 0, -1}}, {{r, z0, n.x(), n.z()}, {0, z0 + length, n.x(), n.z()}}},
        segments);
}

void Mesh::sphere(const Vec3& centre, double r, int slices, int stacks) {
  const Transform frame = translation(centre);
  std::vector<std::pair<Ring, Ring>> bands;
  for (int k = 0; k < stacks; ++k) {
    const double f0 = -pi / 2 + pi * k / stacks, f1 = -pi / 2 + pi * (k + 1) / stacks;
    bands.push_back({{r * std::cos(f0), r * std::sin(f0), std::cos(f0), std::sin(f0)},
                     {r * std::cos(f1), r * std::sin(f1), std::cos(f1), std::sin(f1)}});
  }
  lathe(frame, bands, slices);
}

void Mesh::ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semi, int slices,
                     int stacks) {
  auto point = [&](double f, double t) {
    return Vec3(std::cos(f) * std::cos(t), std::cos(f) * std::sin(t), std::sin(f));
  };
  for (int k = 0; k < stacks; ++k) {
    for (int j = 0; j < slices; ++j) {
      const double f0 = -pi / 2 + pi * k / stacks, f1 = -pi / 2 + pi * (k + 1) / stacks;
      const double t0 = 2 * pi * j / slices, t1 = 2 * pi * (j + 1) / slices;
      const Vec3 u[4] = {point(f0, t0), point(f1, t0), point(f1, t1), point(f0, t1)};
      Vec3 p[4], n[4];
      for (int m = 0; m < 4; ++m) {
        p[m] = centre + axes * u[m].cwiseProduct(semi);
        n[m] = (axes * u[m].cwiseQuotient(semi)).normalized();
      }
      triangle(p[0], n[0], p[2], n[2], p[1], n[1]);
      triangle(p[0], n[0], p[3], n[3], p[2], n[2]);
    }
  }
}

void Mesh::box(const Transform& pose, const Vec3& half) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 n = Vec3::Zero();
      n[axis] = sign;
      auto corner = [&](double a, double b) {
        Vec3 c = Vec3::Zero();
        c[axis] = sign * half[axis];
        c[u] = a * half[u];
        c[v] = b * half[v];
        return pose * c;
      };
      const Vec3 nw = pose.R * n;
      if (sign > 0) {
        triangle(corner(-1, -1), nw, corner(1, -1), nw, corner(1, 1), nw);
        triangle(corner(-1, -1), nw, corner(1, 1), nw, corner(-1, 1), nw);
      } else {
        triangle(corner(-1, -1), nw, corner(1, 1), nw, corner(1, -1), nw);
        triangle(corner(-1, -1), nw, corner(-1, 1), nw, corner(1, 1), nw);
      }
    }
  }
}

void Mesh::beam(const Vec3& a, const Vec3& b, double h) {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len < 1e-12) return;
  Transform pose = frame_along(0.5 * (a + b), d / len);
  box(pose, Vec3(h, h, 0.5 * len));
}

void Mesh::dome(const Transform& frame, double r, int slices, int stacks) {
  std::vector<std::pair<Ring, Ring>> bands;
  for (int k = 0; k < stacks; ++k) {
    const double f0 = pi / 2 * k / stacks, f1 = pi / 2 * (k + 1) / stacks;
    bands.push_back({{r * std::cos(f0), r * std::sin(f0), std::cos(f0), std::sin(f0)},
                     {r * std::cos(f1), r * std::sin(f1), std::cos(f1), std::sin(f1)}});
  }
  lathe(frame, bands, slices);
}

void Mesh::tube(const Vec3& a, const Vec3& b, double r, int segments, bool round_ends,
                bool round_b) {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len < 1e-12) {
    if (round_ends) sphere(a, r, segments, segments / 2);
    return;
  }
  const Vec3 u = d / len;
  cylinder(frame_along(a, u), r, 0, len, 0, segments, !round_ends || !round_b);
  if (round_ends) {
    const int stacks = std::max(3, segments / 5);
    dome(frame_along(a, -u), r, segments, stacks);
    if (round_b) dome(frame_along(b, u), r, segments, stacks);
  }
}

void Mesh::torus_arc(const Transform& frame, double R, double r, double t0, double t1, int steps,
                     int sides) {
  auto at = [&](double t, double f, Vec3& p, Vec3& n) {
    const Vec3 radial(std::cos(t), std::sin(t), 0);
    const Vec3 local_n = std::cos(f) * radial + std::sin(f) * Vec3::UnitZ();
    p = frame * (R * radial + r * local_n);
    n = frame.R * local_n;
  };
  for (int i = 0; i < steps; ++i) {
    const double ta = t0 + (t1 - t0) * i / steps, tb = t0 + (t1 - t0) * (i + 1) / steps;
    for (int j = 0; j < sides; ++j) {
      const double fa = 2 * pi * j / sides, fb = 2 * pi * (j + 1) / sides;
      Vec3 p[4], n[4];
      at(ta, fa, p[0], n[0]);
      at(tb, fa, p[1], n[1]);
      at(tb, fb, p[2], n[2]);
      at(ta, fb, p[3], n[3]);
      triangle(p[0], n[0], p[1], n[1], p[2], n[2]);
      triangle(p[0], n[0], p[2], n[2], p[3], n[3]);
    }
  }
  // Round off the start.
  sphere(frame * Vec3(R * std::cos(t0), R * std::sin(t0), 0), r, sides, sides / 2);
}

/// A straight arrow from `tail` along `v` (its full length), shaft radius r.
void arrow(Mesh& mesh, const Vec3& tail, const Vec3& v, double r, bool double_head) {
  const double len = v.norm();
  if (len < 1e-9) return;
  const Vec3 d = v / len;
  const int heads = double_head ? 2 : 1;
  const double head_len = std::min(6.0 * r, 0.5 * len / heads);
  const double head_r = 2.4 * r;
  const double shaft = len - heads * head_len;
  const Transform f = frame_along(tail, d);
  if (shaft > 0) mesh.cylinder(f, r, 0, shaft + 0.2 * head_len, 0, 32, true);
  for (int h = 0; h < heads; ++h) mesh.cone(f, head_r, shaft + h * head_len, head_len, 40);
}

void triad(Mesh& mesh, const Transform& pose, double length) {
  const double r = 0.035 * length;
  const Colour colours[3] = {palette::axis_x, palette::axis_y, palette::axis_z};
  for (int k = 0; k < 3; ++k) {
    mesh.colour(colours[k]);
    const Vec3 d = pose.R.col(k);
    const double head = 0.22 * length;
    const Transform f = frame_along(pose.p, d);
    mesh.cylinder(f, r, 0, length - head + 0.1 * head, 0, 20, true);
    mesh.cone(f, 2.4 * r, length - head, head, 24);
  }
  mesh.colour(Colour(0.35f, 0.35f, 0.38f));
  mesh.sphere(pose.p, 1.6 * r, 20, 10);
}

void moment_arrow(Mesh& mesh, const MomentItem& m, double r) {
  const double mag = m.moment.norm();
  if (mag < 1e-12) return;
  const Vec3 a = m.moment / mag;
  const double len = mag * m.scale;
  if (m.style == MomentStyle::double_head) {
    arrow(mesh, m.point, a * len, r, true);
    return;
  }
  // Curl: radius len / 2 about the axis, counter-clockwise seen from the tip of a.
  const double R = 0.5 * len;
  const double tr = 0.8 * r;
  const Transform f = frame_along(m.point, a);
  const double head_len = std::min(6.0 * tr, 0.9 * R);
  const double sweep = 1.5 * pi;
  const double head_angle = head_len / R;
  mesh.torus_arc(f, R, tr, 0, sweep - head_angle, 72, 16);
  const double te = sweep - head_angle;
  const Vec3 start = f * Vec3(R * std::cos(te), R * std::sin(te), 0);
  const Vec3 tangent = f.R * Vec3(-std::sin(te), std::cos(te), 0);
  mesh.cone(frame_along(start, tangent), 2.4 * tr, 0, head_len, 40);
  // The axis, thin, through the centre.
  mesh.cylinder(f, 0.4 * tr, -0.6 * R, 0.6 * R, 0, 16, true);
}

}  // namespace dynlab::render3d::detail
