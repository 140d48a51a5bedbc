// Nice ticks, log ticks and number formatting.
#include "dynlab/plot2d/ticks.hpp"

#include <catch2/catch.hpp>

using namespace dynlab::plot2d;
using Catch::Matchers::Contains;

namespace {
std::vector<double> rounded(const std::vector<double>& v) {
  return v;
}
}  // namespace

TEST_CASE("nice_step rounds up to 1, 2 or 5 times a power of ten", "[ticks]") {
  CHECK(nice_step(7.5) == 10);
  CHECK(nice_step(0.3) == Approx(0.5));
  CHECK(nice_step(1.0) == 1);
  CHECK(nice_step(1.01) == 2);
  CHECK(nice_step(2.0) == 2);
  CHECK(nice_step(3e-13) == Approx(5e-13));
  CHECK_THROWS_AS(nice_step(0), std::invalid_argument);
}

TEST_CASE("linear ticks for 0..37.48 are 0, 10, 20, 30, 40", "[ticks]") {
  Ticks t = linear_ticks(0, 37.48, 5);
  CHECK(t.step == 10);
  CHECK(t.lo == 0);
  CHECK(t.hi == 40);
  CHECK(rounded(t.major) == std::vector<double>{0, 10, 20, 30, 40});
  CHECK(t.minor.empty());
  // Asking for more ticks gives step 5, still on the same grid.
  Ticks dense = linear_ticks(0, 37.48, 8);
  CHECK(dense.step == 5);
  CHECK(dense.major == std::vector<double>{0, 5, 10, 15, 20, 25, 30, 35, 40});
}

TEST_CASE("linear ticks: negative ranges, decimals, no extension, degenerate ranges", "[ticks]") {
  Ticks t = linear_ticks(-2.3, 7.9, 6);
  CHECK(t.step == 2);
  CHECK(t.major == std::vector<double>{-4, -2, 0, 2, 4, 6, 8});

  Ticks d = linear_ticks(0, 0.9, 3);
  CHECK(d.step == Approx(0.5));
  CHECK(d.major.size() == 3);
  CHECK(d.major[1] == 0.5);
  // Tick values are the decimals themselves, not accumulated sums (0.3, not 0.30000000000000004).
  Ticks f = linear_ticks(0, 1, 10);
  CHECK(f.major[3] == 0.3);
  CHECK(f.major[7] == 0.7);

  Ticks inner = linear_ticks(0.13, 0.87, 4, false);
  CHECK(inner.lo == 0.13);
  CHECK(inner.hi == 0.87);
  CHECK(inner.major == std::vector<double>{0.2, 0.4, 0.6, 0.8});

  Ticks flat = linear_ticks(5, 5, 5);
  CHECK(flat.lo < 5);
  CHECK(flat.hi > 5);
  Ticks zero = linear_ticks(0, 0, 5);
  CHECK(zero.lo == -1);
  CHECK(zero.hi == 1);

  CHECK_THROWS_WITH(linear_ticks(0, std::numeric_limits<double>::infinity()),
                    Contains("not finite"));
  CHECK_THROWS_AS(linear_ticks(0, 1, 0), std::invalid_argument);
}

TEST_CASE("log ticks for 1e-15..1e-10 are the six decades with 2..9 minors", "[ticks]") {
  Ticks t = log_ticks(1e-15, 1e-10);
  REQUIRE(t.major.size() == 6);
  for (int i = 0; i < 6; ++i) CHECK(t.major[i] == Approx(std::pow(10.0, -15 + i)).epsilon(1e-12));
  CHECK(t.lo == Approx(1e-15));
  CHECK(t.hi == Approx(1e-10));
  CHECK(t.step == 1);
  CHECK(t.minor.size() == 5 * 8);  // 2..9 in each of the five decades
  CHECK(t.minor.front() == Approx(2e-15));
  CHECK(t.minor.back() == Approx(9e-11));
}

TEST_CASE("log ticks extend to decades and thin out over wide ranges", "[ticks]") {
  Ticks t = log_ticks(3e-13, 2e-11);
  CHECK(t.lo == Approx(1e-13));
  CHECK(t.hi == Approx(1e-10));
  CHECK(t.major.size() == 4);
  Ticks exact = log_ticks(1e-13, 1e-11);  // already on decades: unchanged
  CHECK(exact.lo == Approx(1e-13));
  CHECK(exact.hi == Approx(1e-11));
  Ticks inner = log_ticks(3e-13, 2e-11, 8, false);
  CHECK(inner.lo == 3e-13);
  CHECK(inner.major.size() == 2);  // 1e-12, 1e-11

  Ticks wide = log_ticks(1e-16, 1e2, 8);
  CHECK(wide.major.size() <= 8);
  CHECK(wide.step == 3);  // 18 decades: every third labelled (1e-18, 1e-15, ..., 1e3)
  for (double v : wide.major) CHECK(std::fmod(std::round(std::log10(v)), 3.0) == 0);
  CHECK(wide.lo <= 1e-16);
  CHECK(wide.hi >= 1e2);
  CHECK_FALSE(wide.minor.empty());  // the unlabelled decades

  CHECK_THROWS_WITH(log_ticks(0, 1), Contains("positive"));
  CHECK_THROWS_AS(log_ticks(-1, 1), std::invalid_argument);
}

TEST_CASE("tick labels use a true minus, few decimals and superscript powers", "[ticks]") {
  CHECK(format_tick(-0.5, 0.5) == "\u22120.5");
  CHECK(format_tick(20, 10) == "20");
  CHECK(format_tick(0.25, 0.25) == "0.25");
  CHECK(format_tick(1e-17, 0.5) == "0");
  CHECK(format_tick(2e-12, 1e-12) == "2×10\u207B\u00B9\u00B2");
  CHECK(format_tick(1.5e6, 5e5) == "1.5×10\u2076");
  CHECK(format_power_of_ten(-12) == "10⁻¹²");
  CHECK(format_power_of_ten(0) == "10⁰");
  CHECK(format_power_of_ten(3) == "10³");
}

TEST_CASE("the labels of one axis share their decimals or their power of ten", "[ticks]") {
  using L = std::vector<std::string>;
  CHECK(format_ticks({0, 0.5, 1}, 0.5) == L{"0.0", "0.5", "1.0"});
  CHECK(format_ticks({-20, 0, 20, 40}, 20) == L{"−20", "0", "20", "40"});
  CHECK(format_ticks({0, 5e5, 1e6, 1.5e6}, 5e5) == L{"0", "0.5×10⁶", "1.0×10⁶", "1.5×10⁶"});
  CHECK(format_ticks({0, 2e-4, 4e-4}, 2e-4) == L{"0", "2×10⁻⁴", "4×10⁻⁴"});
  CHECK(format_ticks({0.001, 0.002}, 0.001) == L{"0.001", "0.002"});
  CHECK(format_ticks({0, 0.25, 0.5}, 0.25) == L{"0.00", "0.25", "0.50"});
  CHECK(format_ticks({}, 1).empty());
}

TEST_CASE("format_number validates its format and never prints −0", "[ticks]") {
  CHECK(format_number(3.14159, "%.4f") == "3.1416");
  CHECK(format_number(-1.5, "%.2f N·m") == "\u22121.50 N·m");
  CHECK(format_number(-0.00004, "%.4f") == "0.0000");
  CHECK(format_number(-0.0, "%.1f") == "0.0");
  CHECK(format_number(12.5, "%g%%") == "12.5%");
  CHECK(format_number(1.5e-5, "%.1e") == "1.5e\u221205");
  CHECK_THROWS_WITH(format_number(1, "%d"), Contains("must end in f, e, g"));
  CHECK_THROWS_WITH(format_number(1, "%s"), Contains("not a valid number format"));
  CHECK_THROWS_WITH(format_number(1, "%f %f"), Contains("more than one"));
  CHECK_THROWS_WITH(format_number(1, "value"), Contains("no conversion"));
  CHECK_THROWS_AS(format_number(1, "%*f"), std::invalid_argument);
}
