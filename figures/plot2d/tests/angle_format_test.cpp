// The angle formatter: multiples of π as fractions, other angles as decimals, and every formatted
// angle parses back to its value.
#include <catch2/catch.hpp>

#include <cmath>

#include "dynlab/plot2d/angle_format.hpp"

using namespace dynlab::plot2d;

TEST_CASE("multiples of π are written as fractions in lowest terms", "[angle]") {
  CHECK(format_angle(0) == "0");
  CHECK(format_angle(M_PI) == "π");
  CHECK(format_angle(M_PI / 2) == "π/2");
  CHECK(format_angle(-M_PI / 2) == "−π/2");
  CHECK(format_angle(-M_PI / 4) == "−π/4");
  CHECK(format_angle(3 * M_PI / 4) == "3π/4");
  CHECK(format_angle(2 * M_PI) == "2π");
  CHECK(format_angle(M_PI / 6) == "π/6");
  CHECK(format_angle(5 * M_PI / 12) == "5π/12");
  CHECK(format_angle(-160 * M_PI / 180) == "−2.79253");  // −8π/9: ninths are not written as π
}

TEST_CASE("other angles are decimals with a true minus", "[angle]") {
  CHECK(format_angle(0.5) == "0.5");
  CHECK(format_angle(-1.2) == "−1.2");
  CHECK(format_angle(1.0) == "1");
  CHECK(format_angle(M_PI / 2 + 1e-6) == "1.5708");  // near π/2 but not within the tolerance
  CHECK(format_angle(M_PI / 5) == "0.628319");       // π/5 is not a denominator we write
  CHECK_THROWS_AS(format_angle(std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(format_angle(1, 0), std::invalid_argument);
}

TEST_CASE("the tolerance is absolute plus relative, and stated", "[angle]") {
  const AngleTolerance tol{};
  CHECK(format_angle(M_PI / 2 + 0.5 * tol.absolute) == "π/2");
  CHECK(format_angle(M_PI / 2 + 10 * (tol.absolute + tol.relative * M_PI / 2)) != "π/2");
  CHECK(format_angle(M_PI / 2 + 1e-7, 6, AngleTolerance{1e-6, 0}) == "π/2");
  CHECK(format_angle(1e-13) == "0");
}

TEST_CASE("a formatted angle parses back to its value", "[angle]") {
  for (int d : angle_denominators)
    for (int k = -24; k <= 24; ++k) {
      const double x = k * M_PI / d;
      const std::string text = format_angle(x);
      INFO(text);
      const auto back = parse_angle(text);
      REQUIRE(back);
      CHECK(std::abs(*back - x) <= 1e-12 + 1e-12 * std::abs(x));
    }
  for (double x : {0.5, -1.2, 0.123456, 2.0, -1e-3}) {
    const auto back = parse_angle(format_angle(x));
    REQUIRE(back);
    CHECK(std::abs(*back - x) <= 1e-6 * std::abs(x));
  }
}

TEST_CASE("parse_angle refuses what is not an angle", "[angle]") {
  for (const char* bad : {"", "π/", "π/0", "xπ", "π2", "1..2x", "−", "ππ", "/2"}) {
    INFO(bad);
    CHECK_FALSE(parse_angle(bad));
  }
  CHECK(*parse_angle("-π") == -M_PI);
  CHECK(*parse_angle("π") == M_PI);
}
