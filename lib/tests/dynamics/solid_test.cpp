// One solid, three models: the numeric bodies carry the solid's mass, converge to the closed form
// at the rate each model promises, and a bore is taken out exactly.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/solid.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {
Solid make(SolidShape shape) {
  Solid s;
  s.shape = shape;
  s.mass = 2;
  s.size = Vec3(0.4, 0.2, 0.1);
  s.radius = 0.07;
  s.inner_radius = 0.02;
  s.height = 0.4;
  s.length = 0.4;
  s.facets = 6;
  return s;
}
double relative_error(const Mat3& I, const Mat3& reference) { return (I - reference).norm() / reference.norm(); }
}  // namespace

TEST_CASE("every shape has one name, and names map back", "[solid]") {
  REQUIRE(solid_shapes().size() == 6);
  for (SolidShape shape : solid_shapes()) {
    INFO(solid_shape_name(shape));
    REQUIRE(solid_shape_from_name(solid_shape_name(shape)));
    CHECK(*solid_shape_from_name(solid_shape_name(shape)) == shape);
    CHECK_NOTHROW(check_solid(make(shape)));
    // Only the prism has no closed form.
    CHECK((std::string(closed_form_formula(shape)).empty()) == (shape == SolidShape::prism));
  }
  CHECK_FALSE(solid_shape_from_name("cube"));
}

TEST_CASE("the numeric bodies carry the solid's mass, centred on its frame", "[solid]") {
  for (SolidShape shape : solid_shapes()) {
    INFO(solid_shape_name(shape));
    const Solid s = make(shape);
    for (const auto& v : {solid_voxel_integrals(s, 32, VoxelRule::exact_cells), solid_mesh_integrals(s, 32)}) {
      if (!v) continue;  // the sphere has no mesh, the prism no voxels
      CHECK(v->mass == Approx(s.mass).epsilon(1e-12));  // ρ = m / the numeric body's volume
      CHECK_CLOSE(v->first_moment, Vec3::Zero(), (test::Tolerance{1e-12, 0}));
    }
  }
  CHECK_FALSE(solid_voxel_integrals(make(SolidShape::prism), 8, VoxelRule::midpoint));
  CHECK_FALSE(solid_mesh_integrals(make(SolidShape::sphere), 8));
}

TEST_CASE("each model converges to the closed form at its own rate", "[solid]") {
  // The box's sides are multiples of h = 0.4 / 64, so exact cells are exact.
  const Solid box = make(SolidShape::box);
  const Mat3 I_box = solid_mass_properties(box).I_com;
  CHECK(relative_error(to_mass_properties(*solid_voxel_integrals(box, 64, VoxelRule::exact_cells)).I_com, I_box) < 1e-12);
  CHECK(relative_error(to_mass_properties(*solid_mesh_integrals(box, 64)).I_com, I_box) < 1e-12);
  // The tube as two prisms of n sides: the error falls as 1/n², about 4x per doubling.
  const Solid tube = make(SolidShape::hollow_cylinder);
  const Mat3 I_tube = solid_mass_properties(tube).I_com;
  const double e32 = relative_error(to_mass_properties(*solid_mesh_integrals(tube, 32)).I_com, I_tube);
  const double e64 = relative_error(to_mass_properties(*solid_mesh_integrals(tube, 64)).I_com, I_tube);
  CHECK(e64 < 1e-2);
  CHECK(e32 / e64 == Approx(4).epsilon(0.1));
  // The sphere on voxels: within a few percent at n = 64 (the staircase error falls as h).
  const Solid ball = make(SolidShape::sphere);
  CHECK(relative_error(to_mass_properties(*solid_voxel_integrals(ball, 64, VoxelRule::exact_cells)).I_com,
                       solid_mass_properties(ball).I_com) < 0.05);
}

TEST_CASE("the tube is the cylinder minus its bore", "[solid]") {
  // With the closed forms: I_tube (mass m) = I_cyl(ρ V_outer) − I_cyl(ρ V_inner).
  const Solid tube = make(SolidShape::hollow_cylinder);
  const double r2 = tube.radius, r1 = tube.inner_radius, h = tube.height;
  const double rho = tube.mass / (M_PI * (r2 * r2 - r1 * r1) * h);
  const Mat3 expected = solid_cylinder(rho * M_PI * r2 * r2 * h, r2, h).I_com -
                        solid_cylinder(rho * M_PI * r1 * r1 * h, r1, h).I_com;
  CHECK_CLOSE(solid_mass_properties(tube).I_com, expected, (test::Tolerance{1e-15, 1e-12}));
  const long count = solid_voxel_count(solid_voxels(tube, 32));
  CHECK(count > 0);
  CHECK(count < static_cast<long>(solid_voxels(make(SolidShape::cylinder), 32)[0].shape.count()));
}

TEST_CASE("a shifted or moved body obeys the parallel-axis theorem and rotation", "[solid]") {
  const Solid box = make(SolidShape::box);
  const Vec3 about(0.2, 0.1, 0.05);  // the box's corner
  const Mat3 I_c = solid_mass_properties(box).I_com;
  const Mat3 by_theorem = shift_from_com(I_c, box.mass, about);
  const test::Tolerance tol{1e-14, 1e-12};
  CHECK_CLOSE(inertia_tensor(solid_voxel_integrals(box, 64, VoxelRule::exact_cells, -about)->about_origin), by_theorem, tol);
  CHECK_CLOSE(inertia_tensor(solid_mesh_integrals(box, 64, translation(-about))->about_origin), by_theorem, tol);
  const Mat3 R = rpy_to_matrix(Vec3(0.3, 0.2, 0.1));
  CHECK_CLOSE(to_mass_properties(*solid_mesh_integrals(box, 64, Transform{R, Vec3::Zero()})).I_com,
              rotate_inertia(R, I_c), tol);
}

TEST_CASE("the prism's tensor is its mesh integral", "[solid]") {
  const Solid bar = make(SolidShape::prism);
  const TriangleMesh m = cylinder_mesh(bar.radius, bar.height, bar.facets);
  const double volume = integrate_mesh(m, 1).mass;
  CHECK_CLOSE(solid_mass_properties(bar).I_com, to_mass_properties(integrate_mesh(m, bar.mass / volume)).I_com,
              (test::Tolerance{1e-15, 1e-12}));
}

TEST_CASE("check_solid names what is wrong", "[solid]") {
  Solid s = make(SolidShape::hollow_cylinder);
  s.inner_radius = s.radius;
  CHECK_THROWS_WITH(check_solid(s), Catch::Contains("inner radius"));
  s = make(SolidShape::box);
  s.size.y() = 0;
  CHECK_THROWS_WITH(check_solid(s), Catch::Contains("side"));
  s = make(SolidShape::prism);
  s.facets = 2;
  CHECK_THROWS_WITH(check_solid(s), Catch::Contains("facets"));
  s = make(SolidShape::sphere);
  s.mass = std::nan("");
  CHECK_THROWS_WITH(check_solid(s), Catch::Contains("mass"));
}
