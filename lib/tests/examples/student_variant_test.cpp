// Every student their own robot: the keyed PRF, the ranges file, and the variants drawn from them
// (two IDs differ, each is valid, the same ID and secret give the same set, another secret
// another), and the lecture's numbers untouched without a student.
#include "dynlab/examples/student_variant.hpp"

#include <fmt/format.h>
#include <stdlib.h>
#include <unistd.h>

#include <Eigen/SVD>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "dynlab/examples/course_secret.hpp"
#include "dynlab/examples/keyed_prf.hpp"
#include "dynlab/kinematics/planar_2r.hpp"
#include "dynlab/util/xml.hpp"
#include "test_support.hpp"

using namespace dynlab;
using dynlab::test::Tolerance;

namespace {

constexpr const char* secret = "a course secret for the tests";

/// Every number a variant draws, in one vector (for "differ" and "the same").
std::vector<double> drawn(const examples::Examples& e) {
  const examples::StaticsArm& s = e.statics_arm;
  const Planar2rParameters& p = e.lagrange_arm.parameters;
  return {s.l1, s.l2, s.link_mass, s.load_mass, s.theta(0), s.theta(1), e.box.mass, e.box.size.x(), e.box.size.y(),
          e.box.size.z(), e.box.rpy.z(), e.rotating_body.point.position.x(), e.rotating_body.point.position.y(),
          e.rotating_body.point.position.z(), e.rotating_body.rpy.z(), e.newton_euler_arm.q(0), e.newton_euler_arm.q(1),
          e.newton_euler_arm.q(2), e.toolbox_session.payload_mass, e.toolbox_session.payload_offset.z(),
          p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2};
}

std::string id(int k) { return fmt::format("s{:07d}", 1000000 + 7919 * k); }

/// Selects a set for one test and puts the lecture's back afterwards, whatever happens.
struct Selected {
  explicit Selected(const examples::Examples& e) { examples::select_examples(e); }
  ~Selected() { examples::select_examples(examples::lecture_examples()); }
};

}  // namespace

TEST_CASE("HMAC-SHA256 gives RFC 4231's test case 2", "[examples][student]") {
  const examples::Sha256Digest d = examples::hmac_sha256("Jefe", "what do ya want for nothing?");
  std::string hex;
  for (const unsigned char c : d) hex += fmt::format("{:02x}", c);
  CHECK(hex == "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
  CHECK(examples::prf_u64("Jefe", "what do ya want for nothing?") == 0x5bdcc146bf60754eull);
}

TEST_CASE("without a student every accessor reads the lecture's set", "[examples][student]") {
  CHECK(examples::selected_examples().student.empty());
  CHECK(&examples::statics_arm() == &examples::selected_examples().statics_arm);
  CHECK(drawn(examples::selected_examples()) == drawn(examples::lecture_examples()));
  {
    const Selected student(examples::student_examples(secret, "s1234567"));
    CHECK(examples::statics_arm().load.source == examples::Source::student);
    CHECK(drawn(examples::selected_examples()) != drawn(examples::lecture_examples()));
  }
  // Selected back: the lecture's worked numbers, exactly (the lecture's 98 N at the stretched arm).
  const examples::StaticsArm& arm = examples::statics_arm();
  CHECK(arm.load.source == examples::Source::lecture);
  CHECK(arm.load_mass == 10);
  CHECK(arm.g == 9.8);
  CHECK(arm.theta.isZero(0));
  const Planar2rParameters& two = examples::lagrange_arm().parameters;  // mdl_twolink's
  CHECK((two.m1 == 1 && two.m2 == 1 && two.l1 == 1 && two.lc1 == 0.5 && two.lc2 == 0.5 && two.I1 == 0 && two.I2 == 0));
  CHECK_CLOSE(arm.torques(), Eigen::Vector2d(-98 * (arm.l1 + arm.l2), -98 * arm.l2), (Tolerance{1e-12, 1e-12}));
  CHECK(examples::toolbox_session().payload_mass == 2.5);
  CHECK(examples::box().mass == 12);
}

TEST_CASE("the lecture's statics arm as a robot is mdl_twolink's links", "[examples][student]") {
  const Robot arm = examples::lecture_examples().statics_arm.robot();
  const Robot& twolink = test::robot("twolink");
  REQUIRE(arm.links.size() == twolink.links.size());
  for (std::size_t i = 0; i < arm.links.size(); ++i) {
    CHECK(arm.links[i].dh.a == twolink.links[i].dh.a);
    CHECK(arm.links[i].dyn.m == twolink.links[i].dyn.m);
    CHECK_CLOSE(arm.links[i].dyn.r, twolink.links[i].dyn.r, (Tolerance{0, 0}));
    CHECK_CLOSE(arm.links[i].dyn.I, twolink.links[i].dyn.I, (Tolerance{0, 0}));
  }
}

TEST_CASE("500 student IDs get 500 different, valid variants within the ranges", "[examples][student]") {
  const examples::VariantRanges& ranges = examples::shipped_variant_ranges();
  REQUIRE(ranges.parameters.size() == 27);
  std::set<std::vector<double>> seen;
  double worst_statics = 0, worst_ne = 0, worst_lagrange = 0, worst_jacobian = 0;
  for (int k = 0; k < 500; ++k) {
    const examples::Examples e = examples::student_examples(secret, id(k));
    INFO(id(k));
    CHECK(e.student == id(k));
    CHECK(examples::variant_problems(e, ranges).empty());
    worst_statics = std::max(worst_statics, examples::statics_arm_condition(e.statics_arm));
    worst_ne = std::max(worst_ne, examples::newton_euler_arm_condition(e.newton_euler_arm));
    worst_lagrange = std::max(worst_lagrange, examples::lagrange_arm_condition(e.lagrange_arm));
    // The statics pose keeps J = planar_2r_jacobian invertible: |det J| = l1 l2 |s2| > 0.
    const Eigen::JacobiSVD<Eigen::Matrix2d> J(planar_2r_jacobian(e.statics_arm.l1, e.statics_arm.l2, e.statics_arm.theta));
    worst_jacobian = std::max(worst_jacobian, J.singularValues()(0) / J.singularValues()(1));
    CHECK(e.lagrange_arm.parameters.g == examples::lecture_examples().lagrange_arm.parameters.g);
    CHECK(seen.insert(drawn(e)).second);
    // Each drawn number lies on its grid, min + k step, within [min, max].
    const std::vector<double> values = drawn(e);
    for (std::size_t i = 0; i < ranges.parameters.size(); ++i) {
      const examples::VariantParameter& p = ranges.parameters[i];
      const double v = p.unit == "deg" ? values[i] * 180 / M_PI : values[i];
      INFO(p.example << "." << p.name << " = " << v);
      CHECK(v >= p.min - 1e-9);
      CHECK(v <= p.max + 1e-9);
      CHECK(std::abs((v - p.min) / p.step - std::round((v - p.min) / p.step)) < 1e-6);
    }
    CHECK(e.box.about.cwiseAbs() == e.box.size / 2);  // the corner follows the sides
    CHECK_CLOSE(e.rotating_body.body.R, rpy_to_matrix(e.rotating_body.rpy), (Tolerance{0, 0}));
  }
  // The bounds M is held to (lib/data/student-variants.xml): cond₂(M) ≤ 500 at the poses used.
  CHECK(worst_statics <= ranges.checks.at("max_condition_statics_arm"));
  CHECK(worst_ne <= ranges.checks.at("max_condition_newton_euler_arm"));
  CHECK(worst_lagrange <= ranges.checks.at("max_condition_lagrange_arm"));
  CHECK(worst_jacobian < 50);  // sin 20° and the ranges' l2/l1 keep it far from singular (the grid's worst is 24)
}

TEST_CASE("the ranges' order is the drawn vector's order", "[examples][student]") {
  // drawn() above lists the parameters in the file's order; a reordered file would make the grid
  // check compare the wrong numbers, so the order is pinned here.
  const std::vector<std::string> order = {"l1", "l2", "link_mass", "load_mass", "theta1", "theta2", "mass", "a", "b",
                                          "c", "yaw", "Q_x", "Q_y", "Q_z", "yaw", "q1", "q2", "q3", "payload_mass",
                                          "payload_z", "m1", "m2", "l1", "lc1", "lc2", "I1", "I2"};
  const examples::VariantRanges& ranges = examples::shipped_variant_ranges();
  REQUIRE(ranges.parameters.size() == order.size());
  for (std::size_t i = 0; i < order.size(); ++i) CHECK(ranges.parameters[i].name == order[i]);
}

TEST_CASE("the same ID and secret give the same variant, another secret another", "[examples][student]") {
  const examples::Examples a = examples::student_examples(secret, "s1234567");
  const examples::Examples again = examples::student_examples(secret, "s1234567");
  const examples::Examples other_secret = examples::student_examples("another course's secret", "s1234567");
  CHECK(drawn(a) == drawn(again));
  CHECK(drawn(a) != drawn(other_secret));
  CHECK(examples::student_seed(secret, "s1234567") == examples::student_seed(secret, "s1234567"));
  CHECK(examples::student_seed(secret, "s1234567") != examples::student_seed(secret, "s7654321"));
  CHECK(examples::student_seed(secret, "s1234567") != examples::student_seed("another", "s1234567"));
  // Every number drawn differs between the secrets' sets in at least half of the parameters (a
  // keyed draw, not a shared one with a small change).
  int differ = 0;
  for (std::size_t i = 0; i < drawn(a).size(); ++i) differ += drawn(a)[i] != drawn(other_secret)[i];
  CHECK(differ >= 14);
}

TEST_CASE("a student ID that could name another place is refused", "[examples][student]") {
  for (const std::string& bad : std::vector<std::string>{"", "../s1", "a/b", ".hidden", "-x", "s 1", std::string(65, 'a'), "é"}) {
    INFO(bad);
    CHECK_THROWS_AS(examples::check_student_id(bad), std::invalid_argument);
  }
  for (const std::string& good : std::vector<std::string>{"s1234567", "Ada.Lovelace", "ab_12-3", std::string(64, 'a')})
    CHECK_NOTHROW(examples::check_student_id(good));
}

TEST_CASE("a malformed ranges file names file, line and column", "[examples][student]") {
  const std::string head = "<student-variants>\n  <example name=\"box\">\n";
  const std::string checks = "  <check name=\"max_condition_statics_arm\" value=\"500\"/>\n"
                             "  <check name=\"max_condition_newton_euler_arm\" value=\"500\"/>\n"
                             "  <check name=\"max_condition_lagrange_arm\" value=\"500\"/>\n";
  const auto message = [&](const std::string& parameter) -> std::string {
    try {
      examples::parse_variant_ranges(head + parameter + "  </example>\n" + checks + "</student-variants>\n", "r.xml");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "accepted";
  };
  CHECK(message("    <parameter name=\"mass\" unit=\"kg\" min=\"1\" max=\"2\" step=\"0.5\"/>\n") == "accepted");
  CHECK_THAT(message("    <parameter name=\"heft\" unit=\"kg\" min=\"1\" max=\"2\" step=\"0.5\"/>\n"), Catch::StartsWith("r.xml:3:6: error: no parameter 'heft'"));
  CHECK_THAT(message("    <parameter name=\"mass\" unit=\"g\" min=\"1\" max=\"2\" step=\"0.5\"/>\n"), Catch::StartsWith("r.xml:3:6: error: 'mass' is in kg"));
  CHECK_THAT(message("    <parameter name=\"mass\" unit=\"kg\" min=\"3\" max=\"2\" step=\"0.5\"/>\n"), Catch::StartsWith("r.xml:3:6: error: min is larger"));
  CHECK_THAT(message("    <parameter name=\"mass\" unit=\"kg\" min=\"1\" max=\"2\" step=\"0\"/>\n"), Catch::StartsWith("r.xml:3:6: error: step must be positive"));
  CHECK_THAT(message("    <parameter name=\"mass\" unit=\"kg\" min=\"1\" max=\"nan\" step=\"1\"/>\n"), Catch::StartsWith("r.xml:3:6: error: max is not a finite"));
  CHECK_THAT(message("    <parameter name=\"mass\" unit=\"kg\" min=\"1\" max=\"2\"\n"), Catch::StartsWith("r.xml:"));  // malformed XML
  CHECK_THROWS_WITH(examples::parse_variant_ranges(head + "  </example>\n</student-variants>\n", "r.xml"),
                    Catch::Contains("r.xml:1:2: error: <check name=\"max_condition_statics_arm\""));
}

TEST_CASE("the course secret comes from the file, else the variable, else the development secret", "[examples][student]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("dynlab-secret-{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "secret").string();
  std::ofstream(file) << "the file's secret\n";
  ::unsetenv("DYNLAB_COURSE_SECRET");
  examples::CourseSecret s = examples::course_secret("");
  CHECK(s.development);
  CHECK(s.key == examples::development_secret);
  ::setenv("DYNLAB_COURSE_SECRET", "the variable's secret", 1);
  s = examples::course_secret("");
  CHECK_FALSE(s.development);
  CHECK(s.key == "the variable's secret");
  s = examples::course_secret(file);  // the file wins over the variable
  CHECK(s.key == "the file's secret");
  ::unsetenv("DYNLAB_COURSE_SECRET");
  std::ofstream(file) << "\n";
  CHECK_THROWS_WITH(examples::course_secret(file), Catch::Contains("the file is empty"));
  CHECK_THROWS_AS(examples::course_secret((dir / "missing").string()), std::invalid_argument);
  std::ofstream(file) << std::string(5000, 'k');
  CHECK_THROWS_AS(examples::course_secret(file), std::invalid_argument);
  std::filesystem::remove_all(dir);
}
