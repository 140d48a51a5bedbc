// Tessellation of a Scene: its robots (skeleton.cpp) and overlays (arrows, moments, ellipsoids,
// markers, frames, paths; meshes.cpp) into groups of world-space triangles, the ground and the
// points the camera frames.
#include "geometry.hpp"

#include <algorithm>
#include <cmath>

#include "meshes.hpp"
#include "skeleton.hpp"

namespace dynlab::render3d::detail {
namespace {

Group& new_group(BuiltScene& out, bool translucent, bool casts_shadow) {
  out.groups.emplace_back();
  out.groups.back().translucent = translucent;
  out.groups.back().casts_shadow = casts_shadow;
  return out.groups.back();
}

double nice_step(double target) {
  const double e = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * e >= target) return m * e;
  return 10 * e;
}

}  // namespace

BuiltScene build_scene(const Scene& scene) {
  BuiltScene out;
  new_group(out, false, true);   // [0] opaque
  new_group(out, false, false);  // [1] on top
  out.groups[1].on_top = true;
  new_group(out, false, true);   // [2] overlays
  out.groups[2].xray = true;

  // The scene's size and ground come from the robots.
  double scale = 0;
  const RobotItem* first = nullptr;
  for (const Item& item : scene.items())
    if (const auto* r = std::get_if<RobotItem>(&item)) {
      scale = std::max(scale, r->reach);
      if (!first) first = r;
    }
  if (scale <= 0) {
    Bounds b;
    for (const Item& item : scene.items()) {
      if (const auto* a = std::get_if<ArrowItem>(&item)) {
        b.add(a->arrow.point);
        b.add(a->arrow.point + a->arrow.vector * a->arrow.scale);
      } else if (const auto* m = std::get_if<MomentItem>(&item)) {
        b.add(m->point, m->moment.norm() * m->scale);
      } else if (const auto* e = std::get_if<EllipsoidItem>(&item)) {
        b.add(e->centre, e->semi_axes.maxCoeff());
      } else if (const auto* k = std::get_if<MarkerItem>(&item)) {
        b.add(k->centre, k->radius);
      } else if (const auto* f = std::get_if<FrameItem>(&item)) {
        b.add(f->pose.p, f->length);
      } else if (const auto* p = std::get_if<PathItem>(&item)) {
        for (const Vec3& x : p->points) b.add(x);
      }
    }
    scale = std::max(b.radius(), 0.05);
  }
  out.scale = scale;

  if (scene.ground_height()) {
    out.has_ground = true;
    out.ground_z = *scene.ground_height();
  } else if (first) {
    out.has_ground = true;
    const double r = first->reach > 1e-6 ? first->reach : 0.5;
    const bool vertical = first->n > 0 && std::abs(first->body[0].R(2, 2)) > 0.9;
    if (vertical) {
      out.ground_z = first->base.p.z() - 0.75 * r;
    } else {
      double zmin = first->base.p.z() - 0.3 * r;
      for (const Vec3& p : first->envelope) zmin = std::min(zmin, p.z());
      out.ground_z = zmin - 0.12 * r;
    }
  }
  if (first) out.ground_centre = first->base.p;

  const double auto_r = 0.014 * scale;
  for (const Item& item : scene.items()) {
    if (const auto* r = std::get_if<RobotItem>(&item)) {
      const bool ghost = r->style.alpha < 1;
      if (ghost) new_group(out, true, false);
      Group& g = ghost ? out.groups.back() : out.groups[0];
      build_robot(*r, out, g, out.groups[2], out.has_ground, out.ground_z);
    } else if (const auto* a = std::get_if<ArrowItem>(&item)) {
      const Arrow& A = a->arrow;
      const bool clear = A.colour.a < 1;
      Mesh mesh(clear ? new_group(out, true, false) : out.groups[2]);
      mesh.colour(A.colour);
      const Vec3 v = A.vector * A.scale;
      const Vec3 tail = A.anchor == ArrowAnchor::tail ? A.point : Vec3(A.point - v);
      arrow(mesh, tail, v, A.radius > 0 ? A.radius : auto_r, A.double_head);
    } else if (const auto* m = std::get_if<MomentItem>(&item)) {
      Mesh mesh(m->colour.a < 1 ? new_group(out, true, false) : out.groups[2]);
      mesh.colour(m->colour);
      moment_arrow(mesh, *m, m->radius > 0 ? m->radius : auto_r);
    } else if (const auto* e = std::get_if<EllipsoidItem>(&item)) {
      Mesh mesh(e->colour.a < 1 ? new_group(out, true, false) : out.groups[0]);
      mesh.colour(e->colour);
      mesh.ellipsoid(e->centre, e->axes, e->semi_axes);
    } else if (const auto* k = std::get_if<MarkerItem>(&item)) {
      Group& g = k->on_top                ? out.groups[1]
                 : k->colour.a < 1        ? new_group(out, true, false)
                                          : out.groups[2];
      Mesh mesh(g);
      mesh.colour(k->colour);
      mesh.sphere(k->centre, k->radius, 32, 16);
    } else if (const auto* f = std::get_if<FrameItem>(&item)) {
      Mesh mesh(out.groups[2]);
      triad(mesh, f->pose, f->length > 0 ? f->length : 0.16 * scale);
    } else if (const auto* p = std::get_if<PathItem>(&item)) {
      Mesh mesh(p->colour.a < 1 ? new_group(out, true, false) : out.groups[2]);
      mesh.colour(p->colour);
      const double pr = p->radius > 0 ? p->radius : 0.005 * scale;
      for (std::size_t i = 0; i + 1 < p->points.size(); ++i) {
        mesh.tube(p->points[i], p->points[i + 1], pr, 12, false);
        mesh.sphere(p->points[i + 1], pr, 12, 6);
      }
      if (!p->points.empty()) mesh.sphere(p->points.front(), pr, 12, 6);
    }
  }

  for (const Group& g : out.groups)
    for (std::size_t i = 0; i < g.vertices.size(); ++i) {
      const Vertex& v = g.vertices[i];
      const Vec3 p(v.p[0], v.p[1], v.p[2]);
      out.bounds.add(p);
      if (i % 3 == 0) out.fit_scene.push_back(p);
    }
  out.fit_reach.insert(out.fit_reach.end(), out.fit_scene.begin(), out.fit_scene.end());
  for (const Vec3& p : out.fit_reach) out.bounds.add(p);

  out.ground_radius = 3.2 * scale;
  out.grid_step = nice_step(scale / 6);
  if (!first && !out.bounds.empty()) {
    out.ground_centre = out.bounds.centre();
    if (!scene.ground_height()) {
      out.has_ground = true;
      out.ground_z = out.bounds.lo.z() - 0.02 * scale;
    }
  }
  if (out.has_ground) {
    // What the arm could reach below the ground is never seen: it must not widen the framing.
    out.fit_reach.erase(std::remove_if(out.fit_reach.begin(), out.fit_reach.end(),
                                       [&](const Vec3& p) { return p.z() < out.ground_z; }),
                        out.fit_reach.end());
  }
  return out;
}

}  // namespace dynlab::render3d::detail
