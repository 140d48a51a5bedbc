// The lessons' teaching content as checked against the lecture line by line (issue 15): each
// sentence here is held to the numbers or the algebra it states, so a wrong word fails.
#include <catch2/catch.hpp>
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
