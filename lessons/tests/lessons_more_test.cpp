// Lessons 1, 2 and 5 (rigid-body acceleration, inertia tensors, Lagrange): each runs with no
// arguments; its --json numbers equal the closed forms, written out here independently of lib;
// the text carries the key numbers; bad input gives one line and exit code 2; 100 columns.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <nlohmann/json.hpp>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/dynamics/planar_rp.hpp"
#include "dynlab/examples/planar_rp_arm.hpp"
#include "run_support.hpp"

using dynlab::test::run;
using nlohmann::json;

namespace {

json lesson_json(const std::string& lesson, const std::string& args = "") {
  const auto r = run(lesson, args + " --json");
  INFO(lesson << " " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

std::string lesson_text(const std::string& lesson, const std::string& args = "") {
  const auto r = run(lesson, args);
  INFO(lesson << " " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return r.out;
}

Eigen::Vector3d vec3_of(const json& j) {
  REQUIRE(j.size() == 3);
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

Eigen::Matrix3d mat3_of(const json& j) {
  REQUIRE(j.size() == 3);
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) m(i, k) = j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>();
  return m;
}

/// |actual - expected| <= tol element by element (Eigen arrays of equal size).
template <class A, class B>
void check_close(const A& actual, const B& expected, double tol) {
  REQUIRE(actual.size() == expected.size());
  INFO("actual\n" << actual << "\nexpected\n" << expected);
  CHECK((actual - expected).cwiseAbs().maxCoeff() <= tol);
}

Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// Terminal columns of a UTF-8 line, combining marks (U+0300..U+036F) taking none.
std::size_t columns(const std::string& line) {
  std::size_t width = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if ((c & 0xC0) == 0x80) continue;
    if (c == 0xCC || (c == 0xCD && i + 1 < line.size() && static_cast<unsigned char>(line[i + 1]) < 0xB0)) continue;
    ++width;
  }
  return width;
}

void check_fits_100_columns(const std::string& lesson, const std::string& args = "") {
  const std::string text = lesson_text(lesson, args);
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    INFO(lesson << " " << args << ": " << line);
    CHECK(columns(line) <= 100);
    if (end == std::string::npos) break;
    start = end + 1;
  }
}

}  // namespace

// ---- Lesson 1: acceleration of a rigid body ---------------------------------------------------

TEST_CASE("lesson-rigid-body-acceleration: the lecture's terms, their sum, the finite difference", "[lessons]") {
  const json j = lesson_json("lesson-rigid-body-acceleration");
  const Eigen::Matrix3d R = rot_z(M_PI / 6);
  const Eigen::Vector3d w(0, 0, 2), wd(0, 0, 1), a(0.3, 0, 0), q(0.5, 0, 0);
  check_close(mat3_of(j["R"]), R, 1e-15);
  const json& t = j["linear"];
  const Eigen::Vector3d r = R * q;
  check_close(vec3_of(t["r"]), r, 1e-15);
  check_close(vec3_of(t["origin"]), a, 0);
  check_close(vec3_of(t["tangential"]), wd.cross(r), 1e-15);
  check_close(vec3_of(t["centripetal"]), w.cross(w.cross(r)), 1e-15);
  check_close(vec3_of(t["coriolis"]), Eigen::Vector3d::Zero(), 0);
  check_close(vec3_of(t["relative"]), Eigen::Vector3d::Zero(), 0);
  const Eigen::Vector3d total = vec3_of(t["total"]);
  check_close(total, vec3_of(t["origin"]) + vec3_of(t["tangential"]) + vec3_of(t["centripetal"]) +
                         vec3_of(t["coriolis"]) + vec3_of(t["relative"]), 1e-15);
  check_close(total, Eigen::Vector3d(0.3 - 0.25 - std::sqrt(3.0), std::sqrt(3.0) / 4 - 1, 0), 1e-14);

  // The finite difference agrees within the bound the lesson prints, and the bound is small.
  const json& fd = j["linear_fd"];
  const double difference = (vec3_of(fd["value"]) - total).norm();
  CHECK(fd["h"].get<double>() == 1e-3);
  CHECK(fd["difference"].get<double>() == Approx(difference).margin(1e-15));
  CHECK(difference <= fd["error_bound"].get<double>());
  CHECK(fd["error_bound"].get<double>() < 1e-5);
  // O(h²): h = 0.1, 0.01, 0.001 give errors a hundred times apart.
  const json& c = j["convergence"];
  REQUIRE(c.size() >= 3);
  for (std::size_t k = 0; k + 1 < 3; ++k)
    CHECK(c[k]["difference"].get<double>() / c[k + 1]["difference"].get<double>() == Approx(100).epsilon(0.1));
  for (const json& row : c) CHECK(row["difference"].get<double>() <= row["error_bound"].get<double>());

  // ᴬΩ̇_C = ᴬΩ̇_B + ᴬ_BR ᴮΩ̇_C + ᴬΩ_B × ᴬ_BR ᴮΩ_C for the wheel spinning at 3 rad/s, speeding up at 0.5.
  const json& g = j["angular"];
  const Eigen::Vector3d wc(3, 0, 0), wcd(0.5, 0, 0);
  check_close(vec3_of(g["frame"]), wd, 0);
  check_close(vec3_of(g["relative"]), R * wcd, 1e-15);
  check_close(vec3_of(g["cross"]), w.cross(R * wc), 1e-15);
  check_close(vec3_of(g["total"]), wd + R * wcd + w.cross(R * wc), 1e-14);
  check_close(vec3_of(j["angular_velocity"]["total"]), w + R * wc, 1e-15);
  const json& gfd = j["angular_fd"];
  CHECK((vec3_of(gfd["value"]) - vec3_of(g["total"])).norm() <= gfd["error_bound"].get<double>());
  CHECK(gfd["error_bound"].get<double>() < 1e-4);

  const std::string text = lesson_text("lesson-rigid-body-acceleration");
  for (const char* s : {"-1.6821", "-0.5670", "-1.7321", "-0.2500", "5.1962", "-2.5670", "5.4462", "tangential",
                        "centripetal", "Coriolis", "ᴬV̇_Q = ᴬV̇_BORG + ᴬΩ̇_B × ᴬ_BR ᴮQ + ᴬΩ_B × (ᴬΩ_B × ᴬ_BR ᴮQ)",
                        "ᴬΩ̇_C = ᴬΩ̇_B + ᴬ_BR ᴮΩ̇_C + ᴬΩ_B × ᴬ_BR ᴮΩ_C", "Try this"})
    CHECK_THAT(text, Catch::Contains(s));
}

TEST_CASE("lesson-rigid-body-acceleration: a point sliding in the body adds Coriolis and relative terms",
          "[lessons]") {
  const json j = lesson_json("lesson-rigid-body-acceleration",
                             "--point-velocity 0.1,0,0.2 --point-acceleration 0,0.2,0 --rpy 0.3,-0.2,0.5 "
                             "--omega 0.4,-0.7,1.5 --omega-dot=-0.3,0.8,0.6 --origin-acceleration 0,0,-9.81");
  const Eigen::Matrix3d R = mat3_of(j["R"]);
  const Eigen::Vector3d w(0.4, -0.7, 1.5), wd(-0.3, 0.8, 0.6), q(0.5, 0, 0), v(0.1, 0, 0.2), acc(0, 0.2, 0);
  const Eigen::Matrix3d expected_R = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                     Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  check_close(R, expected_R, 1e-15);
  const json& t = j["linear"];
  check_close(vec3_of(t["coriolis"]), 2 * w.cross(R * v), 1e-15);
  check_close(vec3_of(t["relative"]), R * acc, 1e-15);
  const Eigen::Vector3d r = R * q;
  const Eigen::Vector3d total = Eigen::Vector3d(0, 0, -9.81) + wd.cross(r) + w.cross(w.cross(r)) +
                                2 * w.cross(R * v) + R * acc;
  check_close(vec3_of(t["total"]), total, 1e-14);
  CHECK((vec3_of(j["linear_fd"]["value"]) - total).norm() <= j["linear_fd"]["error_bound"].get<double>());
  CHECK_THAT(lesson_text("lesson-rigid-body-acceleration", "--point-velocity 0.1,0,0"),
             Catch::Contains("2 ᴬΩ_B × ᴬ_BR ᴮV_Q") && !Catch::Contains("Q is fixed in {B}"));
}

// ---- Lesson 2: inertia tensors ------------------------------------------------------------------

TEST_CASE("lesson-inertia-tensors: the default box, about its centre and its corner", "[lessons]") {
  const json j = lesson_json("lesson-inertia-tensors");
  const double m = 12, a = 0.4, b = 0.2, c = 0.1;
  CHECK(j["solid"] == "box");
  const Eigen::Matrix3d I_c = Eigen::Vector3d(m * (b * b + c * c) / 12, m * (a * a + c * c) / 12,
                                              m * (a * a + b * b) / 12).asDiagonal();
  check_close(mat3_of(j["I_com"]), I_c, 1e-15);

  // Voxels: the sides are multiples of h, so exact cells are exact and the midpoint rule's error
  // falls as h²; the box mesh is exact.
  const json& rows = j["refinement"];
  REQUIRE(rows.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("N = " << rows[k]["N"]);
    CHECK(rows[k]["exact_cells_error"].get<double>() < 1e-12);
    CHECK(rows[k]["mesh_error"].get<double>() < 1e-14);
    if (k > 0)
      CHECK(rows[k - 1]["midpoint_error"].get<double>() / rows[k]["midpoint_error"].get<double>() ==
            Approx(4).epsilon(0.05));
  }
  CHECK(rows[0]["N"] == 8);
  CHECK(rows[3]["N"] == 64);
  check_close(mat3_of(j["numeric_N64"]["exact_cells"]), I_c, 1e-13);

  // Steiner to the corner: m((PᵀP)1 − PPᵀ), and the textbook's box about its corner.
  const Eigen::Vector3d p(-0.2, -0.1, -0.05);
  const Eigen::Matrix3d steiner = m * (p.dot(p) * Eigen::Matrix3d::Identity() - p * p.transpose());
  check_close(mat3_of(j["steiner_term"]), steiner, 1e-15);
  Eigen::Matrix3d corner;
  corner << m * (b * b + c * c) / 3, -m * a * b / 4, -m * a * c / 4,  //
      -m * a * b / 4, m * (a * a + c * c) / 3, -m * b * c / 4,        //
      -m * a * c / 4, -m * b * c / 4, m * (a * a + b * b) / 3;
  check_close(mat3_of(j["I_about"]), corner, 1e-14);
  check_close(mat3_of(j["I_about_numeric"]), corner, 1e-14);
  // The products as integrated are positive; the tensor holds them negated.
  CHECK(j["six_about"]["Ixy"].get<double>() == Approx(m * a * b / 4).margin(1e-14));
  CHECK(j["six_about"]["Ixz"].get<double>() == Approx(m * a * c / 4).margin(1e-14));
  CHECK(j["six_about"]["Iyz"].get<double>() == Approx(m * b * c / 4).margin(1e-14));

  // Rotation ᴬI = R ᶜI Rᵀ, its principal moments the box's own.
  const Eigen::Matrix3d R = rot_z(M_PI / 6);
  check_close(mat3_of(j["R"]), R, 1e-15);
  check_close(mat3_of(j["I_rotated"]), R * I_c * R.transpose(), 1e-15);
  check_close(mat3_of(j["I_rotated_mesh"]), R * I_c * R.transpose(), 1e-14);
  check_close(vec3_of(j["principal"]["moments"]), Eigen::Vector3d(0.05, 0.17, 0.2), 1e-14);
  const Eigen::Matrix3d V = mat3_of(j["principal"]["axes"]);
  check_close(V * Eigen::Vector3d(0.05, 0.17, 0.2).asDiagonal() * V.transpose(), R * I_c * R.transpose(), 1e-14);

  // The laws: this tensor is fine; the Puma's link 3 breaks the triangle inequality.
  CHECK(j["check"]["ok"] == true);
  CHECK(j["puma_link3"]["ok"] == false);
  REQUIRE(j["puma_link3"]["violations"].size() == 1);
  CHECK_THAT(j["puma_link3"]["violations"][0].get<std::string>(),
             Catch::Contains("triangle inequality") && Catch::Contains("0.0785") && Catch::Contains("0.086"));

  const std::string text = lesson_text("lesson-inertia-tensors");
  for (const char* s : {"0.0500", "0.1700", "0.2000", "-0.2400", "0.680000", "0.240000", "-0.240000",
                        "Ixx = ∭_V (y² + z²) ρ dV", "Ixy = ∭_V xy ρ dV", "triangle inequality", "Try this"})
    CHECK_THAT(text, Catch::Contains(s));
}

TEST_CASE("lesson-inertia-tensors: each solid's closed form, and the numeric integrals converge", "[lessons]") {
  const double m = 12, r = 0.07, r1 = 0.02, h = 0.4, L = 0.4;
  SECTION("cylinder: the prism's error falls as 1/N², the voxels' below 1%") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid cylinder");
    const double Ixx = m * (3 * r * r + h * h) / 12;
    check_close(mat3_of(j["I_com"]), Eigen::Vector3d(Ixx, Ixx, m * r * r / 2).asDiagonal().toDenseMatrix(), 1e-15);
    const json& rows = j["refinement"];
    for (std::size_t k = 1; k < 4; ++k)
      CHECK(rows[k - 1]["mesh_error"].get<double>() / rows[k]["mesh_error"].get<double>() == Approx(4).epsilon(0.05));
    CHECK(rows[3]["exact_cells_error"].get<double>() < 1e-2);
    CHECK(rows[3]["midpoint_error"].get<double>() < 1e-2);
  }
  SECTION("hollow cylinder") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid hollow-cylinder");
    const double Ixx = m * (3 * (r1 * r1 + r * r) + h * h) / 12;
    check_close(mat3_of(j["I_com"]),
                Eigen::Vector3d(Ixx, Ixx, m * (r1 * r1 + r * r) / 2).asDiagonal().toDenseMatrix(), 1e-15);
    CHECK(j["refinement"][3]["mesh_error"].get<double>() < 1e-3);
    CHECK(j["refinement"][3]["exact_cells_error"].get<double>() < 1e-2);
  }
  SECTION("sphere: voxels only") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid sphere");
    check_close(mat3_of(j["I_com"]), (0.4 * m * r * r * Eigen::Matrix3d::Identity()).eval(), 1e-15);
    CHECK(j["refinement"][0]["mesh_error"].is_null());
    CHECK(j["refinement"][3]["exact_cells_error"].get<double>() < 1e-2);
    // Steiner checked by voxels integrated about the point directly.
    CHECK(j["about_numeric_method"] == "voxels, N = 64");
    CHECK((mat3_of(j["I_about_numeric"]) - mat3_of(j["I_about"])).norm() / mat3_of(j["I_about"]).norm() < 1e-3);
  }
  SECTION("rod: m L²/12 across, zero along") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid rod");
    check_close(mat3_of(j["I_com"]), Eigen::Vector3d(m * L * L / 12, m * L * L / 12, 0).asDiagonal().toDenseMatrix(),
                1e-15);
    const json& rows = j["refinement"];
    for (std::size_t k = 1; k < 4; ++k)
      CHECK(rows[k - 1]["midpoint_error"].get<double>() / rows[k]["midpoint_error"].get<double>() ==
            Approx(4).epsilon(0.05));
  }
  SECTION("mesh: a hexagonal bar, its own integral the reference") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid mesh");
    // A regular hexagonal prism of circumradius r: Izz = 5/12 m r², Ixx = Iyy = m (5 r²/24 + h²/12).
    const double Ixx = m * (5 * r * r / 24 + h * h / 12);
    check_close(mat3_of(j["I_com"]), Eigen::Vector3d(Ixx, Ixx, 5 * m * r * r / 12).asDiagonal().toDenseMatrix(),
                1e-14);
    CHECK(j["refinement"].empty());
    CHECK(j["cylinder_error"].get<double>() > 0.01);
  }
  SECTION("Steiner with any point: I_about = I_com + m((pᵀp)1 − ppᵀ)") {
    const json j = lesson_json("lesson-inertia-tensors", "--solid cylinder --about 0,0,0.2 --rpy 0.3,0.2,0.1");
    const Eigen::Vector3d p(0, 0, 0.2);
    check_close(mat3_of(j["I_about"]),
                mat3_of(j["I_com"]) + m * (p.dot(p) * Eigen::Matrix3d::Identity() - p * p.transpose()), 1e-15);
    const Eigen::Matrix3d R = mat3_of(j["R"]);
    check_close(mat3_of(j["I_rotated"]), R * mat3_of(j["I_com"]) * R.transpose(), 1e-15);
  }
}

// ---- Every lesson of this file ------------------------------------------------------------------

TEST_CASE("lessons 1 and 2 have --help and --figures, and refuse bad input with exit code 2", "[lessons][errors]") {
  for (const char* lesson : {"lesson-rigid-body-acceleration", "lesson-inertia-tensors"}) {
    INFO(lesson);
    const auto help = run(lesson, "--help");
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("Usage") && Catch::Contains("Default") && Catch::Contains("--figures"));
    CHECK(run(lesson, "--figures /proc/no-such-folder").exit_code == 2);
  }
  for (const char* bad :
       {"lesson-rigid-body-acceleration --omega 1,2", "lesson-rigid-body-acceleration --point 1,nan,0",
        "lesson-rigid-body-acceleration --rpy 0,0,inf", "lesson-rigid-body-acceleration --h 0",
        "lesson-rigid-body-acceleration --point-velocity 1,2,3,4", "lesson-rigid-body-acceleration --bogus",
        "lesson-inertia-tensors --solid cone", "lesson-inertia-tensors --size 1,2", "lesson-inertia-tensors --mass -1",
        "lesson-inertia-tensors --radius nan", "lesson-inertia-tensors --size 0.1,-0.2,0.3",
        "lesson-inertia-tensors --solid hollow-cylinder --inner-radius 0.2", "lesson-inertia-tensors --about 1,x,2",
        "lesson-inertia-tensors --facets 2", "lesson-inertia-tensors --length inf"}) {
    INFO(bad);
    const std::string s = bad;
    const auto r = run(s.substr(0, s.find(' ')), s.substr(s.find(' ') + 1));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error:"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.out.empty());
  }
}

TEST_CASE("lessons 1 and 2 fit a 100-column terminal", "[lessons]") {
  check_fits_100_columns("lesson-rigid-body-acceleration");
  check_fits_100_columns("lesson-rigid-body-acceleration", "--point-velocity 0.1,0,0 --point-acceleration 0,0.2,0");
  for (const char* solid : {"box", "cylinder", "hollow-cylinder", "sphere", "rod", "mesh"})
    check_fits_100_columns("lesson-inertia-tensors", std::string("--solid ") + solid);
}

// ---- Lesson 5: the Lagrangian formulation -------------------------------------------------------

namespace {

/// The textbook's planar two-link arm with twolink's numbers (m = 1 kg, l1 = 1 m, lc = 0.5 m,
/// I = 0, g = 9.81): τ = M θ̈ + C θ̇ + G written out.
struct TwoLink {
  Eigen::Matrix2d M, C;
  Eigen::Vector2d G, tau;
};
TwoLink two_link(const Eigen::Vector2d& th, const Eigen::Vector2d& thd, const Eigen::Vector2d& thdd) {
  const double g = 9.81, c1 = std::cos(th(0)), c2 = std::cos(th(1)), s2 = std::sin(th(1));
  const double c12 = std::cos(th(0) + th(1)), h = -0.5 * s2;
  TwoLink t;
  t.M << 0.25 + 1.25 + c2, 0.25 + 0.5 * c2, 0.25 + 0.5 * c2, 0.25;
  t.C << h * thd(1), h * (thd(0) + thd(1)), -h * thd(0), 0;
  t.G << 1.5 * g * c1 + 0.5 * g * c12, 0.5 * g * c12;
  t.tau = t.M * thdd + t.C * thd + t.G;
  return t;
}

Eigen::Vector2d vec2_of(const json& j) {
  REQUIRE(j.size() == 2);
  return {j[0].get<double>(), j[1].get<double>()};
}

Eigen::Matrix2d mat2_of(const json& j) {
  REQUIRE(j.size() == 2);
  Eigen::Matrix2d m;
  m << j[0][0].get<double>(), j[0][1].get<double>(), j[1][0].get<double>(), j[1][1].get<double>();
  return m;
}

void check_lagrange_lesson(const json& j, const Eigen::Vector2d& th, const Eigen::Vector2d& thd,
                           const Eigen::Vector2d& thdd) {
  const TwoLink e = two_link(th, thd, thdd);
  const json& c = j["closed_form"];
  check_close(mat2_of(c["M"]), e.M, 1e-12);
  check_close(mat2_of(c["C"]), e.C, 1e-12);
  check_close(vec2_of(c["G"]), e.G, 1e-12);
  check_close(vec2_of(c["tau"]), e.tau, 1e-12);
  // The Euler-Lagrange steps add up: τ = d/dt ∂L/∂θ̇ − ∂L/∂θ, by hand and by the general code.
  check_close(vec2_of(c["ddt_dL_dqd"]) - vec2_of(c["dL_dq"]), e.tau, 1e-12);
  const json& g = j["euler_lagrange_general"];
  check_close(vec2_of(g["dL_dqd"]), e.M * thd, 1e-12);  // ∂L/∂θ̇ = M θ̇
  check_close(vec2_of(g["tau"]), e.tau, 1e-9);
  // Lagrange against Newton-Euler, term by term.
  check_close(vec2_of(j["tau"]["lagrange"]), vec2_of(j["tau"]["newton_euler"]), 1e-9);
  check_close(vec2_of(j["tau"]["newton_euler"]), e.tau, 1e-9);
  check_close(mat2_of(j["lagrange_terms"]["M"]), mat2_of(j["newton_euler_terms"]["M"]), 1e-9);
  check_close(mat2_of(j["lagrange_terms"]["C"]), mat2_of(j["newton_euler_terms"]["C"]), 1e-9);
  check_close(vec2_of(j["lagrange_terms"]["G"]), vec2_of(j["newton_euler_terms"]["G"]), 1e-9);
  CHECK(j["largest_difference"]["lagrange_vs_newton_euler"].get<double>() < 1e-9);
  CHECK(j["largest_difference"]["by_hand_vs_lagrange"].get<double>() < 1e-9);
  // The energies: k = ½ θ̇ᵀ M θ̇, u = Σ m g y_C with the centres at lc = 0.5 along each link.
  const json& en = j["energies"];
  CHECK(en["k"].get<double>() == Approx(0.5 * thd.dot(e.M * thd)).margin(1e-12));
  const double u = 9.81 * (0.5 * std::sin(th(0)) + std::sin(th(0)) + 0.5 * std::sin(th(0) + th(1)));
  CHECK(en["u"].get<double>() == Approx(u).margin(1e-12));
  CHECK(en["L"].get<double>() == Approx(en["k"].get<double>() - u).margin(1e-12));
  CHECK(j["general_energies"]["kinetic"].get<double>() == Approx(en["k"].get<double>()).margin(1e-12));
}

}  // namespace

TEST_CASE("lesson-lagrange: by hand, general Lagrange and Newton-Euler agree, fdyn conserves k + u", "[lessons]") {
  const json j = lesson_json("lesson-lagrange");
  const Eigen::Vector2d th(M_PI / 6, -M_PI / 6), thd(1, 0.5), thdd(0.5, -1);
  check_close(vec2_of(j["q"]), th, 1e-15);
  check_lagrange_lesson(j, th, thd, thdd);
  CHECK(j["closed_form"]["M"][0][0].get<double>() == Approx(1.5 + std::sqrt(3.0) / 2).margin(1e-12));

  // Energy: the drift stays below the stated bound, and the bound is tight (1e-6 of the energy
  // traded, about 56 J here), so a wrong term would break it.
  const json& en = j["energy"];
  CHECK(en["t"].size() == 201);
  CHECK(en["t"].back().get<double>() == Approx(2));
  CHECK(en["k"][0].get<double>() + en["u"][0].get<double>() ==
        Approx(j["energies"]["k"].get<double>() + j["energies"]["u"].get<double>()).margin(1e-12));
  double drift = 0;
  const double E0 = en["k"][0].get<double>() + en["u"][0].get<double>();
  for (std::size_t s = 0; s < en["t"].size(); ++s)
    drift = std::max(drift, std::abs(en["k"][s].get<double>() + en["u"][s].get<double>() - E0));
  CHECK(en["drift"].get<double>() == Approx(drift).margin(1e-15));
  CHECK(drift <= en["bound"].get<double>());
  CHECK(en["scale"].get<double>() > 10);  // the arm really swings
  CHECK(en["bound"].get<double>() < 1e-3);

  const std::string text = lesson_text("lesson-lagrange");
  for (const char* s : {"L(Θ, Θ̇) = k(Θ, Θ̇) − u(Θ)", "d/dt ∂L/∂Θ̇ − ∂L/∂Θ = τ", "2.3660", "0.6830", "18.4611", "4.7465",
                        "17.6486", "k₂ = ½ m₂", "Newton-Euler", "Largest drift", "Try this"})
    CHECK_THAT(text, Catch::Contains(s));
}

TEST_CASE("lesson-lagrange at another state, and its bad input", "[lessons][errors]") {
  const json j = lesson_json("lesson-lagrange", "--q 0.3,1.1 --qd=-1,2 --qdd 0.7,0.2 --duration 1");
  check_lagrange_lesson(j, Eigen::Vector2d(0.3, 1.1), Eigen::Vector2d(-1, 2), Eigen::Vector2d(0.7, 0.2));
  CHECK(j["energy"]["drift"].get<double>() <= j["energy"]["bound"].get<double>());
  // At rest only gravity needs torque: τ = G.
  const json rest = lesson_json("lesson-lagrange", "--qd 0,0 --qdd 0,0");
  check_close(vec2_of(rest["tau"]["lagrange"]), vec2_of(rest["closed_form"]["G"]), 1e-12);

  const auto help = run("lesson-lagrange", "--help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("Usage") && Catch::Contains("Default") && Catch::Contains("--figures"));
  for (const char* bad : {"--q 1,2,3", "--qd nan,0", "--qdd 1", "--q qx", "--duration -1", "--duration inf",
                          "--figures /proc/no-such-folder", "--robot puma560"}) {
    INFO(bad);
    const auto r = run("lesson-lagrange", bad);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error:"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  check_fits_100_columns("lesson-lagrange");
  check_fits_100_columns("lesson-lagrange", "--q pi/2,0 --qd 3,0");
}

namespace {

/// lib's RP arm: the closed form and Newton-Euler on its model (planar_rp.hpp).
dynlab::PlanarRpParameters rp_of(const json& j) {
  const json& p = j["parameters"];
  return {p["m1"].get<double>(), p["m2"].get<double>(), p["lc1"].get<double>(),
          p["I1"].get<double>(), p["I2"].get<double>(), p["g"].get<double>()};
}

}  // namespace

TEST_CASE("lesson-lagrange --mechanism rp: the RP arm's derivation equals Newton-Euler for any parameters", "[lessons]") {
  for (const char* args : {"", "--m1 3 --m2 0.7 --lc1 0.2 --I1 0.1 --I2 0.04 --g 3.7 --q 1.2,0.9 --qd=-2,0.4 --qdd 1,2"}) {
    INFO(args);
    const json j = lesson_json("lesson-lagrange", std::string("--mechanism rp ") + args);
    CHECK(j["mechanism"] == "rp");
    CHECK(j["agrees"] == true);
    const dynlab::PlanarRpParameters p = rp_of(j);
    const Eigen::Vector2d q = vec2_of(j["q"]), qd = vec2_of(j["qd"]), qdd = vec2_of(j["qdd"]);
    const dynlab::Model arm(dynlab::planar_rp_robot(p));
    dynlab::RneOptions rigid;
    rigid.friction = false;
    const json& c = j["closed_form"];
    check_close(vec2_of(c["tau"]), dynlab::rne(arm, q, qd, qdd, rigid), 1e-9);  // lib's Newton-Euler, here
    check_close(mat2_of(c["M"]), dynlab::inertia(arm, q), 1e-9);
    check_close(mat2_of(c["C"]), dynlab::coriolis(arm, q, qd), 1e-9);
    check_close(vec2_of(c["ddt_dL_dqd"]) - vec2_of(c["dL_dq"]), vec2_of(c["tau"]), 1e-12);  // Euler-Lagrange
    CHECK(j["largest_difference"]["by_hand_vs_newton_euler"].get<double>() < 1e-9);
    if (std::string(args).empty()) {  // the example's own numbers
      const dynlab::examples::PlanarRpArm& e = dynlab::examples::planar_rp_arm();
      CHECK(p.m2 == e.parameters.m2);
      check_close(q, e.q, 0);
    } else {
      CHECK(p.m1 == 3);  // the options reach the arm
      CHECK(p.g == 3.7);
    }
  }
  check_fits_100_columns("lesson-lagrange", "--mechanism rp");
  CHECK_THAT(lesson_text("lesson-lagrange", "--mechanism rp"), Catch::Contains("C = [ m₂dḋ   m₂dθ̇ ;  −m₂dθ̇   0 ]") &&
                                                                   Catch::Contains("they agree"));
}

TEST_CASE("lesson-lagrange takes the two-link arm's masses and lengths and inertias as options", "[lessons]") {
  const json j = lesson_json("lesson-lagrange", "--m1 2 --m2 0.5 --l1 0.8 --lc1 0.3 --lc2 0.6 --I1 0.05 --I2 0.02 --g 5");
  CHECK(j["agrees"] == true);
  const json& p = j["parameters"];
  const dynlab::Planar2rParameters P{p["m1"].get<double>(), p["m2"].get<double>(), p["l1"].get<double>(),
                                     p["lc1"].get<double>(), p["lc2"].get<double>(), p["I1"].get<double>(),
                                     p["I2"].get<double>(), p["g"].get<double>()};
  CHECK(P.m1 == 2);
  CHECK(P.lc2 == 0.6);
  CHECK(P.I2 == 0.02);
  const Eigen::Vector2d q = vec2_of(j["q"]), qd = vec2_of(j["qd"]), qdd = vec2_of(j["qdd"]);
  check_close(vec2_of(j["closed_form"]["tau"]), dynlab::planar_2r_dynamics(P, q, qd, qdd).tau, 1e-12);
  check_close(vec2_of(j["tau"]["newton_euler"]), vec2_of(j["closed_form"]["tau"]), 1e-9);
  check_close(q, Eigen::Vector2d(M_PI / 6, -M_PI / 6), 1e-15);  // twolink's qn is kept
}

TEST_CASE("lesson-lagrange refuses a mechanism or parameters no arm has, in one line with exit code 2", "[lessons][errors]") {
  for (const char* bad : {"--mechanism 3r", "--m1 -1", "--m2 0", "--m1 nan", "--I1 inf", "--lc1 2 --l1 1",
                          "--mechanism rp --l1 1", "--mechanism rp --lc2 0.3", "--mechanism rp --robot twolink",
                          "--mechanism rp --m2 -2", "--mechanism rp --q 1,2,3"}) {
    INFO(bad);
    const auto r = run("lesson-lagrange", bad);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error:"));
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK_THAT(run("lesson-lagrange", "--m1 -1").err, Catch::Contains("--m1"));
  CHECK_THAT(run("lesson-lagrange", "--mechanism rp --lc1 -0.1").err, Catch::Contains("--lc1"));
}
