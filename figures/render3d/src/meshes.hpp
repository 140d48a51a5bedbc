// Private: the triangle primitives a Scene is tessellated from (render3d's meshes): tubes,
// cylinders, cones, spheres, ellipsoids, boxes and torus arcs appended to a Group, and the arrows
// and frame triads built from them. Everything in world coordinates.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "geometry.hpp"

namespace dynlab::render3d::detail {

/// A deterministic unit vector perpendicular to a (unit).
Vec3 perpendicular(const Vec3& a);

/// A frame at `origin` whose z is the unit vector `axis`.
Transform frame_along(const Vec3& origin, const Vec3& axis);

struct Ring {
  double r, z, nr, nz;  // radius and height in the frame; the normal's radial and z parts
};

/// Appends coloured triangles to one group.
class Mesh {
 public:
  explicit Mesh(Group& group) : group_(&group) {}
  void colour(const Colour& c);
  void vertex(const Vec3& p, const Vec3& n);
  void triangle(const Vec3& p0, const Vec3& n0, const Vec3& p1, const Vec3& n1, const Vec3& p2,
                const Vec3& n2);

  /// A surface of revolution about the frame's z: each band joins two rings.
  void lathe(const Transform& frame, const std::vector<std::pair<Ring, Ring>>& bands, int segments);

  /// A cylinder on the frame's z from z = z0 to z = z1, radius r, edges chamfered by c.
  void cylinder(const Transform& frame, double r, double z0, double z1, double c = 0,
                int segments = 48, bool caps = true);

  /// A cone on the frame's z: base of radius r at z0, apex at z0 + length.
  void cone(const Transform& frame, double r, double z0, double length, int segments = 40);

  void sphere(const Vec3& centre, double r, int slices = 32, int stacks = 16);

  void ellipsoid(const Vec3& centre, const Mat3& axes, const Vec3& semi, int slices = 48,
                 int stacks = 24);

  /// A box: pose at its centre, half extents along the pose's axes.
  void box(const Transform& pose, const Vec3& half);

  /// A box from a to b (its axis), square section of half-width h.
  void beam(const Vec3& a, const Vec3& b, double h);

  /// A half sphere on the frame's z (equator at z = 0, pole at z = r).
  void dome(const Transform& frame, double r, int slices, int stacks);

  /// A tube from a to b with rounded ends (half spheres: the other halves are inside), or flat
  /// ends where asked.
  void tube(const Vec3& a, const Vec3& b, double r, int segments = 40, bool round_ends = true,
            bool round_b = true);

  /// An arc of a torus about the frame's z: centre-line radius R, tube radius r, angles t0..t1.
  void torus_arc(const Transform& frame, double R, double r, double t0, double t1, int steps = 64,
                 int sides = 20);

 private:
  Group* group_;
  std::uint8_t rgba_[4] = {0, 0, 0, 255};
};

/// A straight arrow from `tail` along `v` (its full length), shaft radius r.
void arrow(Mesh& mesh, const Vec3& tail, const Vec3& v, double r, bool double_head);

/// The x, y, z axes of pose as red, green, blue arrows of the given length.
void triad(Mesh& mesh, const Transform& pose, double length);

/// A moment: a curled arrow about its axis, or a double-headed arrow along it.
void moment_arrow(Mesh& mesh, const MomentItem& m, double r);

}  // namespace dynlab::render3d::detail
