// Lesson 2: mass distribution, the inertia tensor (lecture: "Mass Distribution"): the closed form
// of a solid beside the lecture's six volume integrals evaluated numerically (voxels, triangle
// mesh) as the grid is refined; the parallel-axis theorem, rotation, principal axes, the sign of
// the products of inertia and the physical laws a tensor obeys. Every number comes from lib.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "dynlab/cli/input_policy.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/inertia_tensor.hpp"
#include "dynlab/dynamics/solid.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/number_format.hpp"
#include "lesson.hpp"

using namespace dynlab;

namespace {

/// The worked example (dynlab/examples): the default box, its corner and rotation.
const examples::SolidBox& example() {
  return examples::box();
}

using lesson::csv;

/// --size, --about and --rpy are empty unless given: then the example's values are used exactly.
struct Args {
  std::string figures;  ///< --figures DIR
  std::string solid = "box";
  double mass = example().mass;
  std::string size;
  double radius = 0.07, inner_radius = 0.02, height = 0.4, length = 0.4;
  int facets = 6;
  std::string about, rpy;
  bool json = false;
};

/// A parameter as it was typed (--mass, --size, --radius ...).
std::string typed(double value) { return format_number(value, NumberStyle::shortest()); }

/// What the lesson says about a solid, beside lib's descriptor (dynlab/dynamics/solid.hpp).
std::string describe(const Solid& s) {
  switch (s.shape) {
    case SolidShape::box:
      return fmt::format("a box of sides a × b × c = {} × {} × {} m along x, y, z", typed(s.size.x()), typed(s.size.y()),
                         typed(s.size.z()));
    case SolidShape::cylinder:
      return fmt::format("a cylinder of radius {} m and height {} m, axis z", typed(s.radius), typed(s.height));
    case SolidShape::hollow_cylinder:
      return fmt::format("a tube of radii r₁ = {} m and r₂ = {} m, height {} m, axis z", typed(s.inner_radius),
                         typed(s.radius), typed(s.height));
    case SolidShape::sphere: return fmt::format("a sphere of radius {} m", typed(s.radius));
    case SolidShape::rod: return fmt::format("a thin rod of length {} m along z", typed(s.length));
    case SolidShape::prism: break;
  }
  return fmt::format("a {}-sided prism (a bar given only as a triangle mesh), circumradius {} m,\n  height {} m, axis z",
                     s.facets, typed(s.radius), typed(s.height));
}

std::string formula(const Solid& s) {
  const std::string f = closed_form_formula(s.shape);
  return f.empty() ? "no closed form here: the mesh integral is exact for the polyhedron, and is the reference" : f;
}

double relative_error(const Mat3& I, const Mat3& reference) { return (I - reference).norm() / reference.norm(); }

/// An error's size: two significant digits are all it needs.
std::string error_size(double value) { return format_number(value, NumberStyle::significant(2)); }

nlohmann::json six_json(const InertiaProducts& s) {
  return {{"Ixx", s.Ixx}, {"Iyy", s.Iyy}, {"Izz", s.Izz}, {"Ixy", s.Ixy}, {"Ixz", s.Ixz}, {"Iyz", s.Iyz}};
}

nlohmann::json rows_or_null(const std::optional<Mat3>& I) {
  return I ? cli::json_rows(*I) : nlohmann::json(nullptr);
}

std::optional<Mat3> tensor_of(const std::optional<VolumeIntegrals>& v) {
  if (!v) return std::nullopt;
  return to_mass_properties(*v).I_com;
}

Solid make_solid(const Args& a) {
  const std::optional<SolidShape> shape = solid_shape_from_name(a.solid);
  if (!shape) {
    std::string names;
    for (SolidShape k : solid_shapes()) names += std::string(names.empty() ? "" : ", ") + solid_shape_name(k);
    throw cli::UsageError("--solid must be one of " + names + "; got '" + a.solid + "'");
  }
  // Every option is checked, used by this shape or not: a nan is a typing error either way.
  const auto positive = [](double v, const char* what) {
    if (!(v > 0) || !std::isfinite(v)) throw cli::UsageError(std::string(what) + " must be a positive, finite number");
    return v;
  };
  Solid s;
  s.shape = *shape;
  s.mass = positive(a.mass, "--mass");
  s.size = lesson::vector_or(a.size, "--size", example().size);
  for (int i = 0; i < 3; ++i) positive(s.size(i), "--size: every side");
  s.radius = positive(a.radius, "--radius");
  s.inner_radius = positive(a.inner_radius, "--inner-radius");
  s.height = positive(a.height, "--height");
  s.length = positive(a.length, "--length");
  if (s.shape == SolidShape::hollow_cylinder && !(s.inner_radius < s.radius))
    throw cli::UsageError("--inner-radius must be smaller than --radius");
  if (a.facets < solid_min_facets || a.facets > solid_max_facets)
    throw cli::UsageError(fmt::format("--facets must be between {} and {}", solid_min_facets, solid_max_facets));
  s.facets = a.facets;
  check_solid(s);  // lib's own rule for the shape: what passed above passes here
  return s;
}

using Six = std::optional<std::array<double, 6>>;

/// The lecture's six integrals Ixx, Iyy, Izz, Ixy, Ixz, Iyz of a tensor.
Six integrals(const std::optional<Mat3>& I) {
  if (!I) return std::nullopt;
  const InertiaProducts s = inertia_products(*I);
  return std::array<double, 6>{s.Ixx, s.Iyy, s.Izz, s.Ixy, s.Ixz, s.Iyz};
}

/// The tensor's own entries in the same order: I₁₁, I₂₂, I₃₃, I₁₂, I₁₃, I₂₃.
Six entries(const Mat3& I) { return std::array<double, 6>{I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)}; }

void six_table(lesson::Page& page, const std::vector<std::string>& heads, const std::vector<Six>& columns,
               const char* const* names = nullptr) {
  static const char* const six_names[] = {"Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz"};
  if (!names) names = six_names;
  std::size_t width = 0;
  for (std::size_t k = 0; k < 6; ++k) width = std::max(width, lesson::display_width(names[k]));
  std::string line = std::string(4 + width, ' ');
  for (const std::string& h : heads) line += std::string(16 - std::min<std::size_t>(15, lesson::display_width(h)), ' ') + h;
  page.text(line);
  for (std::size_t k = 0; k < 6; ++k) {
    line = "    " + lesson::pad(names[k], width);
    for (const Six& c : columns) {
      if (!c) {
        line += std::string(15, ' ') + "—";
        continue;
      }
      double largest = 0;
      for (double v : *c) largest = std::max(largest, std::abs(v));
      // rounding noise of a zero shows as 0, not -0.000000
      line += fmt::format("{:>16}", format_number((*c)[k], NumberStyle::toolbox(6).clipped_relative_to(largest, 1e-12)));
    }
    page.text(line + (k == 0 ? "   kg·m²" : ""));
  }
}

int run(const Args& a) {
  // The plain numbers too, so that an overflow they cause is refused naming them.
  for (const auto& [what, value] : {std::pair{"--mass", a.mass}, {"--radius", a.radius}, {"--inner-radius", a.inner_radius},
                                    {"--height", a.height}, {"--length", a.length}})
    cli::note_input(what, MatX::Constant(1, 1, value));
  const Solid s = make_solid(a);
  const Vec3 about = lesson::vector_or(a.about, "--about", example().about);
  const Vec3 rpy = lesson::vector_or(a.rpy, "--rpy", example().rpy);
  const MassProperties closed = solid_mass_properties(s);
  const Mat3& I_c = closed.I_com;
  const bool is_mesh = s.shape == SolidShape::prism;
  const std::string kind = solid_shape_name(s.shape);
  lesson::Page page(a.json);
  nlohmann::json& doc = page.doc();
  doc = {{"lesson", "inertia-tensors"}, {"solid", kind}, {"mass", s.mass}};

  page.title("Lesson 2 — Mass distribution: the inertia tensor");
  page.text("How a body's mass is spread about a point, along a frame's axes: three moments and three\n"
            "products of inertia, the lecture's six volume integrals, gathered into one symmetric matrix.");
  page.equation("ᴬI = [  Ixx  −Ixy  −Ixz ;  −Ixy   Iyy  −Iyz ;  −Ixz  −Iyz   Izz ]");
  page.equation("Ixx = ∭_V (y² + z²) ρ dV     Ixy = ∭_V xy ρ dV");
  page.equation("Iyy = ∭_V (x² + z²) ρ dV     Ixz = ∭_V xz ρ dV");
  page.equation("Izz = ∭_V (x² + y²) ρ dV     Iyz = ∭_V yz ρ dV");

  page.section(fmt::format("The solid (--solid {}): m = {} kg, uniform density", kind, typed(s.mass)));
  page.text("  " + describe(s) + ",\n  centred on its frame {C}: the origin is the centre of mass.");

  page.section("Closed form, about the centre of mass");
  page.equation(formula(s));
  page.matrix("ᶜI", I_c, "kg·m²");
  doc["I_com"] = cli::json_rows(I_c);
  doc["six_com"] = six_json(inertia_products(I_c));

  page.section("The six integrals evaluated numerically");
  page.text("  Voxels: N³ cubes of edge h over the bounding cube, a cube counted when its centre is inside.\n"
            "  The midpoint rule puts each cube's mass at its centre and misses its own inertia ρh⁵/6;\n"
            "  adding it (\"exact cells\") leaves only the error of the staircase shape.\n"
            "  Mesh: the surface as triangles; the divergence theorem turns ∭ into signed tetrahedra,\n"
            "  exact for the polyhedron (a cylinder becomes an N-sided prism).\n"
            "  Each numeric body gets the solid's mass: ρ = m / its own volume.");
  if (s.shape == SolidShape::hollow_cylinder) page.text("  The tube is the full cylinder minus the bore (integrated with density −ρ).");
  if (s.shape == SolidShape::rod) page.text("  The rod is modelled as a bar of cross-section L/N × L/N: one voxel thick.");
  if (s.shape == SolidShape::sphere) page.text("  (dynlab has no sphere mesh, so only voxels here.)");
  if (is_mesh)
    page.text("  (dynlab cannot voxelize a mesh, so only its own integral here; the closed form of the\n"
              "  circumscribed cylinder shows what modelling the bar as a cylinder would cost.)");

  const std::vector<int> grid_sizes = {8, 16, 32, 64};
  const int finest = grid_sizes.back();  // the N of every later numeric comparison
  nlohmann::json refinement = nlohmann::json::array();
  std::optional<Mat3> mid64, exact64, mesh64;
  bool empty_grid = false;
  if (!is_mesh) {
    page.text("\n  Relative error ‖I − ᶜI‖ / ‖ᶜI‖ (Frobenius norm) as the grid is refined:");
    page.text("        N     voxels      midpoint   exact cells     mesh (N facets)");
    for (int n : grid_sizes) {
      const std::optional<Mat3> mid = tensor_of(solid_voxel_integrals(s, n, VoxelRule::midpoint));
      const std::optional<Mat3> exact = tensor_of(solid_voxel_integrals(s, n, VoxelRule::exact_cells));
      const std::optional<Mat3> mesh = tensor_of(solid_mesh_integrals(s, n));
      const long count = solid_voxel_count(solid_voxels(s, n));  // a bore's voxels taken away
      const auto err = [&](const std::optional<Mat3>& I) { return I ? error_size(relative_error(*I, I_c)) : std::string("—"); };
      const std::string mesh_note =
          s.shape == SolidShape::box ? fmt::format("  ({} triangles)", solid_meshes(s, n)[0].shape.triangles.size()) : "";
      page.text(fmt::format("  {:>7}  {:>9}  {:>12}  {:>12}  {:>12}{}", n, count, err(mid), err(exact), err(mesh), mesh_note));
      const auto value = [&](const std::optional<Mat3>& I) {
        return I ? nlohmann::json(relative_error(*I, I_c)) : nlohmann::json(nullptr);
      };
      refinement.push_back({{"N", n}, {"voxels", count}, {"midpoint_error", value(mid)},
                            {"exact_cells_error", value(exact)}, {"mesh_error", value(mesh)}});
      if (n == finest) mid64 = mid, exact64 = exact, mesh64 = mesh;
      empty_grid = empty_grid || (!mid && !solid_voxels(s, 8).empty());
    }
    if (s.shape == SolidShape::box)
      page.text("  The box's sides are multiples of h, so exact cells are exact; the midpoint error falls as\n"
                "  h², four times per halving. A curved surface adds the staircase error, which falls only\n"
                "  as h: try --solid cylinder.");
    else if (s.shape == SolidShape::rod)
      page.text("  The midpoint rule sees a line of points (Izz = 0, as the thin-rod formula); exact cells a bar\n"
                "  of thickness h. Both errors fall as 1/N².");
    else
      page.text(std::string("  The voxels' staircase error falls roughly as h, and noisily: it depends on how the grid\n"
                            "  meets the curved surface, and exact cells do not remove it.") +
                (s.shape == SolidShape::sphere ? "" : "\n  The prism's error falls as 1/N², four times per doubling of the facets."));
    if (empty_grid)
      page.text("  —: no voxel centre falls inside the body at that N (its wall is thinner than a voxel).");
    page.text(fmt::format("\n  The six integrals about the centre of mass at N = {}:", finest));
    six_table(page, {"closed form", "midpoint", "exact cells", "mesh"},
              {integrals(I_c), integrals(mid64), integrals(exact64), integrals(mesh64)});
  } else {
    const MassProperties cylinder = solid_cylinder(s.mass, s.radius, s.height);
    mesh64 = I_c;
    page.text(fmt::format("\n  The mesh: {} triangles, closed and consistently wound: {}.",
                          solid_meshes(s, 0)[0].shape.triangles.size(), is_closed_mesh(solid_meshes(s, 0)[0].shape) ? "yes" : "NO"));
    six_table(page, {"mesh", "cylinder"}, {integrals(I_c), integrals(cylinder.I_com)});
    page.text(fmt::format("  Modelling the bar as its circumscribed cylinder: relative error {}.",
                          error_size(relative_error(cylinder.I_com, I_c))));
    doc["cylinder_error"] = relative_error(cylinder.I_com, I_c);
  }
  doc["refinement"] = refinement;
  doc["numeric_N64"] = {{"midpoint", rows_or_null(mid64)}, {"exact_cells", rows_or_null(exact64)},
                        {"mesh", rows_or_null(mesh64)}};

  page.section(fmt::format("Parallel-axis theorem: about the point --about = ({})", csv(about)));
  page.equation("ᴬI = ᶜI + m (Pᵀ P 1₃ − P Pᵀ)      P: the centre of mass seen from the point");
  page.text("  Same axes, another point. (The default point is the corner of the default box.)");
  page.vector("point", about, "m", "in {C}; P = −point (its sign does not matter)");
  const Mat3 steiner = steiner_term(s.mass, about);
  const Mat3 I_about = shift_from_com(I_c, s.mass, about);
  page.matrix("m (PᵀP 1₃ − PPᵀ)", steiner, "kg·m²");
  page.matrix("ᴬI = ᶜI + m (PᵀP 1₃ − PPᵀ)", I_about, "kg·m²");
  // Directly, without the theorem: integrate over the body moved so the point is at the origin.
  const bool by_mesh = !solid_meshes(s, finest).empty();
  const std::optional<VolumeIntegrals> direct =
      by_mesh ? solid_mesh_integrals(s, finest, translation(-about))
              : solid_voxel_integrals(s, finest, VoxelRule::exact_cells, -about);
  const Mat3 I_direct = inertia_tensor(direct->about_origin);
  const std::string method = by_mesh ? (s.shape == SolidShape::box || is_mesh ? "mesh" : fmt::format("mesh, {} facets", finest))
                                     : fmt::format("voxels, N = {}", finest);
  page.text(fmt::format("  The six integrals about the point itself ({}) give the same tensor:\n"
                        "  ‖difference‖ / ‖ᴬI‖ = {}{}.",
                        method, error_size(relative_error(I_direct, I_about)),
                        s.shape == SolidShape::box || is_mesh ? ", rounding only" : ", the discretization's error"));
  doc["about"] = {about.x(), about.y(), about.z()};
  doc["steiner_term"] = cli::json_rows(steiner);
  doc["I_about"] = cli::json_rows(I_about);
  doc["I_about_numeric"] = cli::json_rows(I_direct);
  doc["about_numeric_method"] = method;

  page.section("The sign of the products of inertia");
  const InertiaProducts six = inertia_products(I_about);
  page.text("  The six integrals about that point, as the lecture defines them, and the tensor's entries:");
  static const char* const pairs[] = {"Ixx  I₁₁", "Iyy  I₂₂", "Izz  I₃₃", "Ixy  I₁₂", "Ixz  I₁₃", "Iyz  I₂₃"};
  six_table(page, {"by Steiner", method, "tensor entry"}, {integrals(I_about), integrals(I_direct), entries(I_about)},
            pairs);
  page.text(fmt::format("  Ixy = ∭ xy ρ dV = {} kg·m², and the tensor's entry is ᴬI₁₂ = −Ixy = {}.",
                        format_number(six.Ixy, NumberStyle::toolbox(6)),
                        format_number(I_about(0, 1), NumberStyle::toolbox(6))));
  page.text("  Seen from the default box's corner every point of it has x, y, z > 0: the integrals are\n"
            "  positive, the off-diagonal entries negative. Sources differ: some list the integrals,\n"
            "  others the tensor's entries (−Ixy); check which one a data sheet means before copying it.");
  if (s.shape == SolidShape::box)
    page.text("  The textbook's box seen from its corner (the first column, when the point is the corner):\n"
              "  Ixx = m(b² + c²)/3, Iyy = m(a² + c²)/3, Izz = m(a² + b²)/3, Ixy = m a b/4, Ixz = m a c/4,\n"
              "  Iyz = m b c/4.");
  doc["six_about"] = six_json(six);

  page.section(fmt::format("Rotation: the same body along axes turned by --rpy = ({})", csv(rpy)));
  page.equation("ᴬI = ᴬ_CR ᶜI ᴬ_CRᵀ      (about the centre of mass still)");
  const Mat3 R = rpy_to_matrix(rpy);
  const Mat3 I_rot = rotate_inertia(R, I_c);
  page.matrix("ᴬ_CR", R);
  page.matrix("ᴬI", I_rot, "kg·m²");
  std::optional<Mat3> I_rot_mesh;
  if (by_mesh) {
    I_rot_mesh = tensor_of(solid_mesh_integrals(s, finest, Transform{R, Vec3::Zero()}));
    page.text(fmt::format("  The mesh turned by ᴬ_CR and integrated: ‖difference‖ / ‖ᴬI‖ = {}.",
                          error_size(relative_error(*I_rot_mesh, I_rot))));
  } else {
    page.text("  (A voxel grid cannot be turned; a sphere looks the same along any axes anyway.)");
  }
  doc["rpy"] = {rpy.x(), rpy.y(), rpy.z()};
  doc["R"] = cli::json_rows(R);
  doc["I_rotated"] = cli::json_rows(I_rot);
  doc["I_rotated_mesh"] = rows_or_null(I_rot_mesh);

  page.section("Principal moments and axes");
  page.equation("ᴬI = V diag(I₁, I₂, I₃) Vᵀ,   I₁ ≤ I₂ ≤ I₃,   V's columns: the principal axes");
  const PrincipalInertia principal = principal_inertia(I_rot);
  page.vector("I₁, I₂, I₃", principal.moments, "kg·m²", "the eigenvalues of ᴬI");
  page.matrix("V", principal.axes);
  page.text("  The rotated tensor has products of inertia, but the moments are the solid's own and the axes\n"
            "  are ᴬ_CR's columns (up to sign, and in any order where moments are equal): the body's axes\n"
            "  of symmetry. Along them the tensor is diagonal again.");
  doc["principal"] = {{"moments", {principal.moments.x(), principal.moments.y(), principal.moments.z()}},
                      {"axes", cli::json_rows(principal.axes)}};

  page.section("The physical laws every tensor obeys");
  page.text("  finite · symmetric · positive semi-definite (I₁ ≥ 0: kinetic energy is never negative) ·\n"
            "  triangle inequality (each principal moment ≤ the sum of the other two, as for any real body)");
  const auto verdict = [](const InertiaCheck& c) {
    if (c.ok()) return std::string("every law holds");
    std::string out;
    for (const InertiaViolation& v : c.violations) out += (out.empty() ? "" : "; ") + v.message;
    return out;
  };
  const InertiaCheck check = check_inertia(I_about);
  page.text("  This solid about the point: " + verdict(check) + ".");
  nlohmann::json messages = nlohmann::json::array();
  for (const InertiaViolation& v : check.violations) messages.push_back(v.message);
  doc["check"] = {{"ok", check.ok()}, {"violations", messages}};

  const Robot puma = load_robot("puma560").robot;
  constexpr std::size_t aside_link = 2;  // 0-based: the lecture's link 3, whose tensor breaks a law
  const Mat3& I_link3 = puma.links[aside_link].dyn.I;
  page.text(fmt::format("\n  Aside: the {} robot's published link {} (the toolbox's model, about its centre of mass):",
                        puma.name, aside_link + 1));
  const InertiaCheck check3 = check_inertia(I_link3);
  page.matrix("ᶜI₃", I_link3, "kg·m²");
  page.text("  " + verdict(check3) + ".");
  page.text("  No rigid body has this tensor: Iyy = ∭(x² + z²)ρdV can never exceed Ixx + Izz =\n"
            "  ∭(x² + 2y² + z²)ρdV. The numbers are estimates; the equations of motion still run with them,\n"
            "  but a physics engine may refuse the link.");
  nlohmann::json messages3 = nlohmann::json::array();
  for (const InertiaViolation& v : check3.violations) messages3.push_back(v.message);
  doc["puma_link3"] = {{"I", cli::json_rows(I_link3)}, {"ok", check3.ok()}, {"violations", messages3}};

  page.try_this(fmt::format("--solid cylinder: the voxels' staircase against the prism's 1/N²; --about 0,0,{} puts\n"
                            "the axis at the end of a {} m link; --rpy 0.3,0.2,0.1 gives all three products.",
                            typed(a.height / 2), typed(a.height)));
  // The figure draws this run's box; it has no drawing of the other solids.
  if (!a.figures.empty() && s.shape != SolidShape::box)
    throw cli::UsageError("--figures draws the box (figure box-inertia): use it with --solid box");
  lesson::FigureState drawn;
  drawn.box = example();
  drawn.box->mass = s.mass;
  drawn.box->size = s.size;
  drawn.box->about = about;
  drawn.box->rpy = rpy;
  lesson::write_figures(a.figures, {"box-inertia"}, drawn);
  return page.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (const int code = cli::select_student(argc, argv, "lesson-inertia-tensors"); code >= 0) return code;
  const examples::SolidBox& e = example();
  CLI::App app(
      fmt::format(
          "Lesson 2: the inertia tensor of a solid by its closed form and by the six volume\n"
          "integrals (voxels, triangle mesh), shifted, rotated, diagonalised and checked.\n"
          "Default: a {} kg box {} × {} × {} m ({}); about its corner it\n"
          "gives Craig's example, Ixx = m(b² + c²)/3, Ixy = m a b / 4 (the tensor holds −Ixy).",
          typed(e.mass), typed(e.size.x()), typed(e.size.y()), typed(e.size.z()), examples::to_string(e.provenance.source)),
      "lesson-inertia-tensors");
  Args a;
  app.add_option("--solid", a.solid, "box, cylinder, hollow-cylinder, sphere, rod or mesh")->capture_default_str();
  app.add_option("--mass", a.mass, "mass m (kg)")->capture_default_str();
  app.add_option("--size", a.size, "box sides a,b,c along x,y,z (m)")
      ->default_str(csv(example().size));
  app.add_option("--radius", a.radius, "radius of cylinder, sphere, tube (outer), mesh prism (m)")->capture_default_str();
  app.add_option("--inner-radius", a.inner_radius, "inner radius of the hollow cylinder (m)")->capture_default_str();
  app.add_option("--height", a.height, "height of cylinder, tube and mesh prism, along z (m)")->capture_default_str();
  app.add_option("--length", a.length, "length of the rod, along z (m)")->capture_default_str();
  app.add_option("--facets", a.facets, "sides of the mesh prism (--solid mesh)")->capture_default_str();
  app.add_option("--about", a.about, "point X,Y,Z for the parallel-axis theorem (m, solid's frame)")
      ->default_str(csv(example().about));
  app.add_option("--rpy", a.rpy, "roll,pitch,yaw (rad) of the axes the tensor is rotated to")
      ->default_str(csv(example().rpy));
  app.add_flag("--json", a.json, "the same numbers as one JSON object");
  lesson::add_figures_option(app, a.figures);
  cli::add_student_options(app);
  if (const int code = cli::parse(app, argc, argv); code >= 0) return code;
  return cli::guarded("lesson-inertia-tensors", [&] { return run(a); });
}
