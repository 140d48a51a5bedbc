// workbook --student ID: the student edition works that student's own examples, chapter 6 at
// their own pose and chapter 5 on their own two-link arm, with text that is true there.
#include <catch2/catch.hpp>
#include <string>

#include "dynlab/examples/course_secret.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/util/number_format.hpp"
#include "student_edition.hpp"

namespace examples = dynlab::examples;

namespace {


/// Text without white space: pdftotext breaks lines where the layout does.
std::string squeeze(const std::string& text) {
  std::string out;
  for (const char c : text)
    if (c != ' ' && c != '\n' && c != '\t' && c != '\f') out += c;
  return out;
}

/// A parameter as the workbook prints it (its par()): the shortest form, typeset minus.
std::string par(double x) { return dynlab::format_number(x, dynlab::NumberStyle::shortest().typeset()); }

}  // namespace

TEST_CASE("workbook --student works chapter 6 at the student's own pose and chapter 5 on their arm",
          "[workbook][student][workbook-student]") {
  // The student edition of `workbook --both --student s1234567` with the test class's secret
  // (student_edition.hpp): that student's numbers are examples::student_examples(secret, id).
  const dynlab::workbook_test::StudentEdition edition =
      dynlab::workbook_test::student_edition_of_s1234567();
  REQUIRE(edition.rc == 0);
  const std::string t = squeeze(edition.text);
  const examples::Examples own = examples::student_examples(edition.course_secret, "s1234567");
  const examples::StaticsArm& arm = own.statics_arm;
  REQUIRE(!arm.theta.isZero(0));
  // Chapter 6: the student's load and pose, the product with the cosines left in, and the lecture's
  // stretched arm named as the special case it is.
  CHECK(t.find("Workedexample:holding" + par(arm.load_mass) + "kg") != std::string::npos);
  CHECK(t.find("ownpose)thetipforce") != std::string::npos);
  CHECK(t.find("(l1c1+l2c12)") != std::string::npos);
  CHECK(t.find("atθ=0bothcosinesare1") != std::string::npos);
  CHECK(t.find("holding10kg") == std::string::npos);  // not the lecture's
  // Chapter 5: the student's own two-link arm, with both centres of mass and inertias.
  const dynlab::Planar2rParameters& p = own.lagrange_arm.parameters;
  CHECK(t.find("Workedexample:yourowntwo-linkarm") != std::string::npos);
  CHECK(t.find("m1=" + par(p.m1) + "kg,m2=" + par(p.m2) + "kg,l1=" + par(p.l1) + "m,lc1=" + par(p.lc1) +
               "m,lc2=" + par(p.lc2) + "m") != std::string::npos);
}
