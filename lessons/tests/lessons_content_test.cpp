// The lessons' teaching content as checked against the lecture line by line (issue 15): each
// sentence here is held to the numbers or the algebra it states, so a wrong word fails.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cctype>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "lesson_runs.hpp"

using dynlab::test::json_of;
using dynlab::test::text_of;
using nlohmann::json;

namespace {

/// The coefficients of x², y², z² in an integrand such as "x² + 2y² + z²".
std::map<char, int> square_coefficients(const std::string& integrand) {
  std::map<char, int> c{{'x', 0}, {'y', 0}, {'z', 0}};
  const std::regex term("(\\d*)([xyz])²");
  for (auto it = std::sregex_iterator(integrand.begin(), integrand.end(), term); it != std::sregex_iterator(); ++it) {
    const std::string k = (*it)[1].str();
    c[(*it)[2].str()[0]] += k.empty() ? 1 : std::stoi(k);
  }
  return c;
}

/// The integrand of the moment of inertia about axis a: the squares of the other two coordinates.
std::map<char, int> moment_integrand(char a) {
  std::map<char, int> c{{'x', 1}, {'y', 1}, {'z', 1}};
  c[a] = 0;
  return c;
}

}  // namespace

TEST_CASE("lesson-inertia-tensors' aside writes each moment's integral as its definition", "[lessons][content]") {
  // Every "Iaa = ∭(…)ρdV" and "Iaa + Ibb = ∭(…)ρdV" the aside prints is the sum of the definitions
  // Iaa = ∭(b² + c²)ρdV; the text may break the line after "=".
  std::string text = text_of("lesson-inertia-tensors");
  text = std::regex_replace(text, std::regex("=\\s*\\n\\s*"), "= ");
  const std::regex claim("I([xyz])\\1(?: \\+ I([xyz])\\2)? = ∭\\(([^)]*)\\)ρdV");
  int claims = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), claim); it != std::sregex_iterator(); ++it) {
    std::map<char, int> expected = moment_integrand((*it)[1].str()[0]);
    if ((*it)[2].matched)
      for (const auto& [axis, k] : moment_integrand((*it)[2].str()[0])) expected[axis] += k;
    INFO((*it)[0].str());
    CHECK(square_coefficients((*it)[3].str()) == expected);
    ++claims;
  }
  CHECK(claims >= 2);  // Iyy and Ixx + Izz
}

TEST_CASE("lesson-equations-of-motion: joint 1's spin is entirely friction, F(q̇) = −τ_f", "[lessons][content]") {
  const json j = json_of("lesson-equations-of-motion");
  const double spin = j["rne_spin"][0].get<double>(), tau_f = j["friction_e1"][0].get<double>();
  // The numbers the sentence is about: rne's torque of joint 1 is exactly −τ_f.
  CHECK(std::abs(spin + tau_f) <= 1e-9 + 1e-9 * std::abs(tau_f));
  const std::string text = text_of("lesson-equations-of-motion");
  CHECK_THAT(text, Catch::Contains("joint 1: entirely friction") && !Catch::Contains("mostly"));
  CHECK_THAT(text, Catch::Contains("F(q̇) = −τ_f"));
}

TEST_CASE("lesson-equations-of-motion's link dyn line prints G as the toolbox does", "[lessons][content]") {
  // p560.links(1).dyn shows 4 significant digits: the value printed is the model's G rounded so.
  const json j = json_of("lesson-equations-of-motion");
  const double G = j["link1_dyn"]["G"].get<double>();
  std::smatch m;
  const std::string text = text_of("lesson-equations-of-motion");
  REQUIRE(std::regex_search(text, m, std::regex("Tc = \\S+ \\(\\+\\) \\S+ \\(-\\)   G = (\\S+)")));
  const std::string shown = m[1].str();
  const double digits = static_cast<double>(std::count_if(shown.begin(), shown.end(), ::isdigit));
  CHECK(digits <= 4);
  const double step = std::pow(10.0, std::floor(std::log10(std::abs(G))) - 3);  // 4th significant digit
  CHECK(std::abs(std::stod(shown) - G) <= 0.5 * step + 1e-12);
}

TEST_CASE("lesson-equations-of-motion's try-this says what its options do", "[lessons][content]") {
  const std::string text = text_of("lesson-equations-of-motion");
  // The suggested payload is twice the session's in every entry: mass and offset alike.
  const json j = json_of("lesson-equations-of-motion");
  CHECK_THAT(text, Catch::Contains("doubles both the payload's mass and its offset"));
  CHECK_THAT(text, !Catch::Contains("doubles the payload:"));
  // qr is the arm pointing straight up: the gravity torques there nearly vanish.
  CHECK_THAT(text, Catch::Contains("--q qr points the arm straight up") && !Catch::Contains("folded"));
  const json qr = json_of("lesson-equations-of-motion", "--q qr");
  double largest = 0;
  for (const json& t : qr["gravload"]) largest = std::max(largest, std::abs(t.get<double>()));
  double at_qn = 0;
  for (const json& t : j["gravload"]) at_qn = std::max(at_qn, std::abs(t.get<double>()));
  CHECK(largest < 0.1 * at_qn);
}

namespace {

/// |a − e| ≤ abs + rel |e| for every element of a JSON matrix (rows) against m.
void check_rows(const json& actual, const Eigen::MatrixXd& expected, double abs, double rel) {
  REQUIRE(actual.size() == static_cast<std::size_t>(expected.rows()));
  for (Eigen::Index i = 0; i < expected.rows(); ++i) {
    const json& row = actual[static_cast<std::size_t>(i)];
    REQUIRE(row.size() == static_cast<std::size_t>(expected.cols()));
    for (Eigen::Index k = 0; k < expected.cols(); ++k) {
      INFO("row " << i << " column " << k);
      CHECK(std::abs(row[static_cast<std::size_t>(k)].get<double>() - expected(i, k)) <=
            abs + rel * std::abs(expected(i, k)));
    }
  }
}

/// The lecture's slide: J of the planar arm in its own frame, rows vx vy vz ωx ωy ωz.
Eigen::MatrixXd slide_jacobian(double l1, double l2, double t1, double t2) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 2);
  J << -l1 * std::sin(t1) - l2 * std::sin(t1 + t2), -l2 * std::sin(t1 + t2),
      l1 * std::cos(t1) + l2 * std::cos(t1 + t2), l2 * std::cos(t1 + t2), 0, 0, 0, 0, 0, 0, 1, 1;
  return J;
}

}  // namespace

TEST_CASE("lesson-statics states its sign convention once and holds the load with −τ", "[lessons][content]") {
  const json j = json_of("lesson-statics", "--l1 0.5 --l2 0.7 --mass 10");
  const double weight = 10 * 9.8;  // the example's g (dynlab/examples)
  // The motors' torques are +m g (l₁ + l₂) and +m g l₂: the opposite of the weight's moment.
  CHECK(j["tau_hold_zero"][0].get<double>() == Approx(weight * 1.2).epsilon(1e-12));
  CHECK(j["tau_hold_zero"][1].get<double>() == Approx(weight * 0.7).epsilon(1e-12));
  CHECK(j["tau_zero"][0].get<double>() == Approx(-weight * 1.2).epsilon(1e-12));
  // The Puma part uses the same convention: F_tip is the weight, the motors supply −Jᵀ F_tip.
  REQUIRE(j["puma_payload_tau"].size() == j["puma_payload_moment"].size());
  for (std::size_t k = 0; k < j["puma_payload_tau"].size(); ++k)
    CHECK(j["puma_payload_tau"][k].get<double>() == -j["puma_payload_moment"][k].get<double>());
  CHECK(j["puma_payload_tau"][1].get<double>() > 0);  // lifting the load takes positive τ₂ at qn
  const std::string text = text_of("lesson-statics");
  std::size_t explained = 0;
  for (std::size_t at = text.find("\nSign convention\n"); at != std::string::npos;
       at = text.find("\nSign convention\n", at + 1))
    ++explained;
  CHECK(explained == 1);
  CHECK_THAT(text, Catch::Contains("(see Sign convention)") && Catch::Contains("F_tip is its weight"));
}

TEST_CASE("lesson-statics shows jacob0 with and without twolink's base, and says why", "[lessons][content]") {
  for (const auto& [t1, t2] : {std::pair{0.0, 0.0}, {0.3, -0.8}}) {
    const json j = json_of("lesson-statics", "--angles " + std::to_string(t1) + "," + std::to_string(t2));
    const Eigen::MatrixXd slide = slide_jacobian(1, 1, t1, t2);
    check_rows(j["jacob0_base_removed"], slide, 1e-12, 1e-12);
    // trotx(π/2) maps (x, y, z) to (x, −z, y) for the linear and the angular rows alike.
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    Eigen::MatrixXd world(6, 2);
    world << R * slide.topRows(3), R * slide.bottomRows(3);
    check_rows(j["jacob0"], world, 1e-12, 1e-12);
  }
  CHECK_THAT(text_of("lesson-statics"), Catch::Contains("Why they differ") && Catch::Contains("trotx(π/2)") &&
                                            Catch::Contains("J (jacob0, base removed)"));
}

TEST_CASE("lesson-statics credits the arm to the courseware, the load to the lecture", "[lessons][content]") {
  const std::string help = text_of("lesson-statics", "--help");
  CHECK_THAT(help, Catch::Contains("the lecture's 10 kg") && Catch::Contains("on the courseware's arm") &&
                       !Catch::Contains("the lecture's example, l1"));
}

TEST_CASE("every lesson writes one unit style: N·m, rad/s², l₁ and θ₁ in prose", "[lessons][content][units]") {
  // The old forms as a student would see them in a lesson's text or help ("--l1" is an option's
  // name and stays).
  const std::regex old_forms("\\bN m\\b|\\bNm\\b|rad/s\\^2|rad/s2\\b|(^|[^-\\w])(l|θ)[12]\\b");
  for (const char* lesson : {"lesson-rigid-body-acceleration", "lesson-inertia-tensors", "lesson-newton-euler",
                             "lesson-equations-of-motion", "lesson-lagrange", "lesson-statics"}) {
    for (const char* args : {"", "--help"}) {
      const std::string text = text_of(lesson, args);
      std::smatch m;
      const bool found = std::regex_search(text, m, old_forms);
      INFO(lesson << " " << args << ": \"" << (found ? m[0].str() : "") << "\"");
      CHECK_FALSE(found);
    }
  }
}
