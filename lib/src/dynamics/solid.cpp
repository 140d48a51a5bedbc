// Lecture: "Mass Distribution": one solid, three models (closed form, voxels, mesh), and the
// composite numeric body of uniform density ρ = m / V.
#include "dynlab/dynamics/solid.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "dynlab/dynamics/inertia_solids.hpp"

namespace dynlab {
namespace {

struct ShapeInfo {
  SolidShape shape;
  const char* name;
  const char* formula;
};

const std::array<ShapeInfo, 6>& shape_table() {
  static const std::array<ShapeInfo, 6> table = {{
      {SolidShape::box, "box", "Ixx = m(b² + c²)/12,  Iyy = m(a² + c²)/12,  Izz = m(a² + b²)/12"},
      {SolidShape::cylinder, "cylinder", "Ixx = Iyy = m(3r² + h²)/12,  Izz = m r²/2"},
      {SolidShape::hollow_cylinder, "hollow-cylinder",
       "Ixx = Iyy = m(3(r₁² + r₂²) + h²)/12,  Izz = m(r₁² + r₂²)/2"},
      {SolidShape::sphere, "sphere", "Ixx = Iyy = Izz = (2/5) m r²"},
      {SolidShape::rod, "rod", "Ixx = Iyy = m L²/12,  Izz = 0"},
      {SolidShape::prism, "mesh", ""},
  }};
  return table;
}

const ShapeInfo& info(SolidShape shape) {
  for (const ShapeInfo& i : shape_table())
    if (i.shape == shape) return i;
  throw std::invalid_argument("solid: unknown shape");
}

void positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(fmt::format("solid: {} must be a positive, finite number", what));
}

/// The composite body: ρ = m / Σ sign·V, then Σ sign·∭ over the parts (the integrals add up).
template <class Shape, class Integrate>
std::optional<VolumeIntegrals> composite(const std::vector<SolidPart<Shape>>& parts, double mass,
                                         const Integrate& integrate) {
  if (parts.empty()) return std::nullopt;
  const auto total = [&](double density) {
    VolumeIntegrals sum;
    Mat3 I = Mat3::Zero();
    for (const SolidPart<Shape>& p : parts) {
      const VolumeIntegrals v = integrate(p.shape, p.sign * density);
      sum.mass += v.mass;
      sum.first_moment += v.first_moment;
      I += inertia_tensor(v.about_origin);
    }
    sum.about_origin = inertia_products(I);
    return sum;
  };
  const double volume = total(1).mass;     // Σ sign·V at ρ = 1
  if (!(volume > 0)) return std::nullopt;  // no voxel centre inside the body
  return total(mass / volume);             // ρ = m / V
}

}  // namespace

const std::vector<SolidShape>& solid_shapes() {
  static const std::vector<SolidShape> shapes = [] {
    std::vector<SolidShape> s;
    for (const ShapeInfo& i : shape_table()) s.push_back(i.shape);
    return s;
  }();
  return shapes;
}

const char* solid_shape_name(SolidShape shape) { return info(shape).name; }

std::optional<SolidShape> solid_shape_from_name(std::string_view name) {
  for (const ShapeInfo& i : shape_table())
    if (name == i.name) return i.shape;
  return std::nullopt;
}

const char* closed_form_formula(SolidShape shape) { return info(shape).formula; }

void check_solid(const Solid& s) {
  positive(s.mass, "the mass");
  switch (s.shape) {
    case SolidShape::box:
      for (int i = 0; i < 3; ++i) positive(s.size(i), "every side of the box");
      return;
    case SolidShape::hollow_cylinder:
      positive(s.inner_radius, "the inner radius");
      if (!(s.inner_radius < s.radius))
        throw std::invalid_argument("solid: the inner radius must be smaller than the radius");
      [[fallthrough]];
    case SolidShape::cylinder:
      positive(s.radius, "the radius");
      positive(s.height, "the height");
      return;
    case SolidShape::sphere:
      positive(s.radius, "the radius");
      return;
    case SolidShape::rod:
      positive(s.length, "the length");
      return;
    case SolidShape::prism:
      positive(s.radius, "the radius");
      positive(s.height, "the height");
      if (s.facets < solid_min_facets || s.facets > solid_max_facets)
        throw std::invalid_argument(
            fmt::format("solid: a prism has {} to {} facets", solid_min_facets, solid_max_facets));
      return;
  }
}

MassProperties solid_mass_properties(const Solid& s) {
  switch (s.shape) {
    case SolidShape::box: return solid_box(s.mass, s.size.x(), s.size.y(), s.size.z());
    case SolidShape::cylinder: return solid_cylinder(s.mass, s.radius, s.height);
    case SolidShape::hollow_cylinder: return hollow_cylinder(s.mass, s.inner_radius, s.radius, s.height);
    case SolidShape::sphere: return solid_sphere(s.mass, s.radius);
    case SolidShape::rod: return thin_rod(s.mass, s.length, Axis::z);
    case SolidShape::prism: break;
  }
  return to_mass_properties(*solid_mesh_integrals(s, s.facets));  // exact for the polyhedron
}

std::vector<SolidPart<VoxelGrid>> solid_voxels(const Solid& s, int n) {
  switch (s.shape) {
    case SolidShape::box: return {{voxelize_box(s.size.x(), s.size.y(), s.size.z(), n)}};
    case SolidShape::cylinder: return {{voxelize_cylinder(s.radius, s.height, n)}};
    case SolidShape::hollow_cylinder:
      return {{voxelize_cylinder(s.radius, s.height, n)}, {voxelize_cylinder(s.inner_radius, s.height, n), -1}};
    case SolidShape::sphere: return {{voxelize_sphere(s.radius, n)}};
    case SolidShape::rod: return {{voxelize_box(s.length / n, s.length / n, s.length, n)}};
    case SolidShape::prism: break;
  }
  return {};
}

std::vector<SolidPart<TriangleMesh>> solid_meshes(const Solid& s, int n) {
  switch (s.shape) {
    case SolidShape::box: return {{box_mesh(s.size.x(), s.size.y(), s.size.z())}};
    case SolidShape::cylinder: return {{cylinder_mesh(s.radius, s.height, n)}};
    case SolidShape::hollow_cylinder:
      return {{cylinder_mesh(s.radius, s.height, n)}, {cylinder_mesh(s.inner_radius, s.height, n), -1}};
    case SolidShape::rod: return {{box_mesh(s.length / n, s.length / n, s.length)}};
    case SolidShape::prism: return {{cylinder_mesh(s.radius, s.height, s.facets)}};
    case SolidShape::sphere: break;
  }
  return {};
}

std::optional<VolumeIntegrals> solid_voxel_integrals(const Solid& s, int n, VoxelRule rule, const Vec3& shift) {
  return composite(solid_voxels(s, n), s.mass, [&](VoxelGrid grid, double density) {
    grid.origin += shift;
    return integrate_voxels(grid, density, rule);
  });
}

std::optional<VolumeIntegrals> solid_mesh_integrals(const Solid& s, int n, const Transform& move) {
  return composite(solid_meshes(s, n), s.mass, [&](const TriangleMesh& mesh, double density) {
    return integrate_mesh(transform_mesh(move, mesh), density);
  });
}

long solid_voxel_count(const std::vector<SolidPart<VoxelGrid>>& parts) {
  long count = 0;
  for (const SolidPart<VoxelGrid>& p : parts)
    count += static_cast<long>(p.sign) * static_cast<long>(p.shape.count());
  return count;
}

}  // namespace dynlab
