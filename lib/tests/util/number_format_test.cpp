// The one number policy: digits, the sign of zero, non-finite values, typeset minus, clipping,
// vectors and matrices.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dynlab/util/number_format.hpp"

using dynlab::format_columns;
using dynlab::format_number;
using dynlab::format_row;
using dynlab::NumberStyle;

TEST_CASE("format short: 4 decimals, an exact zero as 0", "[number_format]") {
  CHECK(format_number(31.63993) == "31.6399");
  CHECK(format_number(6.03515) == "6.0351");  // the lecture's gravload(qn) digits
  CHECK(format_number(0.0) == "0");
  CHECK(format_number(-0.0) == "0");
  CHECK(format_number(1.5708, NumberStyle::toolbox(2)) == "1.57");
}

TEST_CASE("a value that prints as all zeros never shows a minus", "[number_format]") {
  for (const NumberStyle& style : {NumberStyle::toolbox(), NumberStyle::decimals(2), NumberStyle::decimals(0),
                                   NumberStyle::toolbox().typeset()}) {
    INFO("digits " << style.count);
    for (double tiny : {-1e-17, -4e-5, -0.0}) {
      const std::string text = format_number(tiny, style);
      CHECK(text.find('-') == std::string::npos);
      CHECK(text.find("\u2212") == std::string::npos);
    }
  }
  CHECK(format_number(-0.0, NumberStyle::significant(3)) == "0");  // significant digits: only -0 is zero
  CHECK(format_number(-4e-5) == "0.0000");  // rounds to zero: no sign, but not "exact"
  CHECK(format_number(-6e-5) == "-0.0001");
}

TEST_CASE("the sign is the only difference between x and -x when x does not round to zero",
          "[number_format]") {
  for (double x : {0.00006, 0.5, 1.23456789, 253.6866, 1e7, 2.5e-5}) {
    for (const NumberStyle& style : {NumberStyle::toolbox(), NumberStyle::decimals(1), NumberStyle::shortest()}) {
      const std::string positive = format_number(x, style);
      if (positive.find_first_of("123456789") == std::string::npos) continue;
      CHECK(format_number(-x, style) == "-" + positive);
      CHECK(format_number(-x, style.typeset()) == "\u2212" + format_number(x, style.typeset()));
    }
  }
}

TEST_CASE("the printed value is the number rounded to the digits asked for", "[number_format]") {
  for (double x : {0.1, 3.14159265, -62.61108, 98.0, 1e-3, 12345.678}) {
    for (int places : {0, 1, 3, 4, 6}) {
      INFO(x << " with " << places << " decimals");
      const double back = std::stod(format_number(x, NumberStyle::decimals(places)));
      CHECK(std::abs(back - x) <= 0.5 * std::pow(10.0, -places) * (1 + 1e-12));
    }
    for (int digits : {1, 3, 6}) {
      INFO(x << " with " << digits << " significant digits");
      const double back = std::stod(format_number(x, NumberStyle::significant(digits)));
      CHECK(std::abs(back - x) <= 0.5 * std::pow(10.0, 1 - digits) * std::abs(x) * (1 + 1e-12));
    }
  }
}

TEST_CASE("decimals keep zero's digits, shortest drops trailing zeros", "[number_format]") {
  CHECK(format_number(0.0, NumberStyle::decimals(2)) == "0.00");
  CHECK(format_number(5.0, NumberStyle::decimals(2)) == "5.00");
  CHECK(format_number(9.81, NumberStyle::shortest()) == "9.81");
  CHECK(format_number(10.0, NumberStyle::shortest()) == "10");
  CHECK(format_number(0.0, NumberStyle::shortest()) == "0");
}

TEST_CASE("non-finite values read inf, -inf and NaN in every style", "[number_format]") {
  const double inf = std::numeric_limits<double>::infinity();
  for (const NumberStyle& style : {NumberStyle::toolbox(), NumberStyle::decimals(2), NumberStyle::shortest()}) {
    CHECK(format_number(inf, style) == "inf");
    CHECK(format_number(-inf, style) == "-inf");
    CHECK(format_number(std::nan(""), style) == "NaN");
  }
  CHECK(format_number(-inf, NumberStyle::toolbox().typeset()) == "\u2212inf");
}

TEST_CASE("clipping relative to a scale shows noise beside the scale as an exact zero", "[number_format]") {
  const NumberStyle style = NumberStyle::shortest().clipped_relative_to(30.0, 1e-9);
  CHECK(format_number(1.2e-17, style) == "0");
  CHECK(format_number(-1.2e-17, style) == "0");
  CHECK(format_number(6e-8, style) == format_number(6e-8, NumberStyle::shortest()));  // above 30e-9
  CHECK(format_number(1.2e-17, NumberStyle::shortest()) != "0");  // without a scale it shows
}

TEST_CASE("a digit count outside 0..17 is refused", "[number_format]") {
  CHECK_THROWS_AS(format_number(1, NumberStyle::decimals(-1)), std::invalid_argument);
  CHECK_THROWS_AS(format_number(1, NumberStyle::decimals(18)), std::invalid_argument);
  CHECK_THROWS_AS(format_number(1, NumberStyle::significant(0)), std::invalid_argument);
}

TEST_CASE("vectors and matrices print element by element through the same rule", "[number_format]") {
  const Eigen::Vector3d v(1, -1e-17, -2.5);
  CHECK(format_row(v) == format_number(1) + " " + format_number(-1e-17) + " " + format_number(-2.5));
  CHECK(format_row(Eigen::Vector3d(1, -0.0, -2.5).transpose(), NumberStyle::shortest(), ", ") == "1, 0, -2.5");
  Eigen::Matrix2d m;
  m << 1, -0.5, 0, 12.25;
  const std::string table = format_columns(m);
  // Right-aligned columns, two spaces of indent, three of gap before the widest entry.
  const std::string row0 = "  " + std::string(3 + 6 - format_number(1).size(), ' ') + format_number(1) +
                           std::string(3, ' ') + format_number(-0.5);
  CHECK(table.substr(0, table.find('\n')) == row0);
  CHECK(table.find(format_number(12.25)) != std::string::npos);
  CHECK(std::count(table.begin(), table.end(), '\n') == 2);
}
