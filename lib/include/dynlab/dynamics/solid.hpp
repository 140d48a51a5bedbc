// A solid of uniform density as ONE descriptor with its three models (lecture: "Mass
// Distribution"): the closed form (inertia_solids.hpp), the six volume integrals over voxels
// (voxel_inertia.hpp) and over a triangle mesh (mesh_inertia.hpp). A composite body is a list of
// parts, a bore taken out with density −ρ; the numeric body is given the solid's mass, so its
// density is ρ = m / its own volume:
//
//   ρ = m / Σ sign·V_part,     ∭_body f ρ dV = Σ sign · ∭_part f ρ dV
//
// Example (the lesson's tube, modelled three ways):
//   Solid tube;  tube.shape = SolidShape::hollow_cylinder;
//   tube.mass = 2;  tube.radius = 0.07;  tube.inner_radius = 0.02;  tube.height = 0.4;
//   solid_mass_properties(tube).I_com;                                   // the closed form
//   solid_voxel_integrals(tube, 64, VoxelRule::exact_cells);             // cylinder minus bore
//   solid_mesh_integrals(tube, 64);                                      // two 64-sided prisms
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dynlab/dynamics/inertia_tensor.hpp"
#include "dynlab/dynamics/mesh_inertia.hpp"
#include "dynlab/dynamics/voxel_inertia.hpp"

namespace dynlab {

enum class SolidShape {
  box,              ///< sides size = (a, b, c) along x, y, z
  cylinder,         ///< radius, height; axis z
  hollow_cylinder,  ///< a tube: inner_radius < radius, height; axis z
  sphere,           ///< radius
  rod,              ///< a thin rod of length along z
  prism,            ///< a bar given only as a triangle mesh: a facets-sided prism, circumradius
                    ///< radius, height along z; it has no closed form
};

/// Every shape, in the order above.
const std::vector<SolidShape>& solid_shapes();
/// The shape's name on a command line: "box", "cylinder", "hollow-cylinder", "sphere", "rod",
/// "mesh" (the prism is the solid known only as a mesh).
const char* solid_shape_name(SolidShape shape);
/// The shape of a name, or std::nullopt.
std::optional<SolidShape> solid_shape_from_name(std::string_view name);

/// The fewest and the most sides a prism may have.
constexpr int solid_min_facets = 3, solid_max_facets = 1000;

/// A uniform solid centred on its own frame {C} (its centre of mass), axes as each shape says.
struct Solid {
  SolidShape shape = SolidShape::box;
  double mass = 0;           ///< m (kg)
  Vec3 size = Vec3::Zero();  ///< box: sides a, b, c (m)
  double radius = 0;         ///< cylinder, sphere, tube (outer), prism (circumradius) (m)
  double inner_radius = 0;   ///< tube (m)
  double height = 0;         ///< cylinder, tube, prism (m)
  double length = 0;         ///< rod (m)
  int facets = 0;            ///< prism: sides of its polygon (solid_min_facets to _max_)
};

/// Throws std::invalid_argument naming the first size the shape needs that is not positive and
/// finite (or an inner radius not below the outer one, or facets outside 3..1000).
void check_solid(const Solid& solid);

/// The closed form's formula in the lecture's symbols, e.g. "Ixx = Iyy = Izz = (2/5) m r²"; for the
/// prism: "" (it has none).
const char* closed_form_formula(SolidShape shape);

/// The tensor about the centre of mass: the closed form; for the prism, its mesh's exact integral.
/// Cost: O(1), the prism O(facets).
MassProperties solid_mass_properties(const Solid& solid);

/// One piece of a numeric body; sign −1 is a bore taken out of the pieces before it.
template <class Shape>
struct SolidPart {
  Shape shape;
  double sign = 1;
};

/// The voxel model on n³ voxels: box, cylinder and sphere as voxelize_*; the tube as the cylinder
/// and its bore; the rod as a bar of section (L/n)², one voxel thick. Empty for the prism (lib has
/// no point-in-mesh test to voxelize it with).
std::vector<SolidPart<VoxelGrid>> solid_voxels(const Solid& solid, int n);

/// The mesh model: the box's 12 triangles; cylinder and tube as n-sided prisms (the tube minus its
/// bore); the rod as a bar of section (L/n)²; the prism as its own `facets` sides (n unused).
/// Empty for the sphere (lib has no sphere mesh).
std::vector<SolidPart<TriangleMesh>> solid_meshes(const Solid& solid, int n);

/// Mass, first moment and the six integrals about {A}'s origin of the voxel model with the solid's
/// mass, the body shifted by `shift` (in {A}, m). std::nullopt when there is no voxel model or no
/// voxel centre falls inside the body (a wall thinner than a voxel). Cost: O(n³).
std::optional<VolumeIntegrals> solid_voxel_integrals(const Solid& solid, int n, VoxelRule rule,
                                                     const Vec3& shift = Vec3::Zero());

/// The same for the mesh model, every vertex moved by `move` ({A} <- {C}). std::nullopt when there
/// is no mesh model. Cost: O(n).
std::optional<VolumeIntegrals> solid_mesh_integrals(const Solid& solid, int n,
                                                    const Transform& move = Transform());

/// The count of voxels of the body: the parts' counts, a bore's taken away.
long solid_voxel_count(const std::vector<SolidPart<VoxelGrid>>& parts);

}  // namespace dynlab
