#include "dynlab/ethics/export.hpp"

#include <catch2/catch.hpp>
#include <filesystem>

#include "dynlab/ethics/reflection.hpp"
#include "dynlab/ethics/safety.hpp"
#include "dynlab/util/number_format.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

std::string shell(const std::string& command) {
  const std::string out = test::scratch_dir() + "/out";
  const int status = std::system((command + " >" + out + " 2>&1").c_str());
  REQUIRE(status == 0);
  return test::read(out);
}

}  // namespace

TEST_CASE("export writes a PDF page, Markdown and the arm figure", "[export]") {
  const LoadedReflection loaded =
      load_reflection(catalogue(), test::source("samples/handover-complete.md"));
  const std::string dir = test::scratch_dir() + "/out";
  const ExportedFiles files =
      export_reflection(catalogue(), *loaded.scenario, loaded.reflection, dir);
  CHECK(files.pdf == dir + "/handover.pdf");
  CHECK(files.markdown == dir + "/handover.md");
  CHECK(files.figure == dir + "/handover-arm.png");

  // The PDF: A4, titled, with the student's text and safety computation.
  const std::string info = shell("pdfinfo " + test::quote(files.pdf));
  CHECK(info.find("Title:           Handing a 10 kg part to a worker") != std::string::npos);
  CHECK(info.find("595.276 x 841.89 pts (A4)") != std::string::npos);
  std::string text = shell("pdftotext -layout " + test::quote(files.pdf) + " -");
  CHECK(text.find("Safety computation") != std::string::npos);
  CHECK(text.find("493.4") != std::string::npos);
  CHECK(text.find("F = 300 N") != std::string::npos);  // the figure's arrow label
  CHECK(text.find("Chest") != std::string::npos);
  CHECK(text.find("Q4") != std::string::npos);
  CHECK(text.find("cannot support with force figures") != std::string::npos);
  CHECK(text.find("Automatic checks: 20 of 20 points") != std::string::npos);
  // Text is set at its point size (the 72-dpi resolution): the title is 17 pt, not 22.7.
  const std::string fonts = shell("pdffonts " + test::quote(files.pdf));
  CHECK(fonts.find("DejaVuSans") != std::string::npos);

  // The Markdown links the figure, which is a PNG.
  const std::string md = test::read(files.markdown);
  CHECK(md.find("# Handing a 10 kg part to a worker") == 0);
  CHECK(md.find("![The arm at the exercise's pose with the force along u](handover-arm.png)") !=
        std::string::npos);
  CHECK(md.find("| force along u [N] | 300 | ✓ |") != std::string::npos);
  const std::string png = test::read(files.figure);
  REQUIRE(png.size() > 1000);
  CHECK(png.substr(1, 3) == "PNG");
}

TEST_CASE("export of an incomplete reflection marks what is missing", "[export]") {
  const LoadedReflection loaded =
      load_reflection(catalogue(), test::source("samples/handover-incomplete.md"));
  const std::string dir = test::scratch_dir();
  const ExportedFiles files =
      export_reflection(catalogue(), *loaded.scenario, loaded.reflection, dir);
  const std::string text = shell("pdftotext " + test::quote(files.pdf) + " -");
  CHECK(text.find("(no answer)") != std::string::npos);
  CHECK(text.find("does not agree with dynlab") != std::string::npos);
  CHECK(text.find("300 N") == std::string::npos);  // the reference is not given away
  CHECK(test::read(files.markdown).find("*(no answer)*") != std::string::npos);
}

TEST_CASE("a long reflection flows onto further pages", "[export]") {
  const Scenario& s = catalogue().scenario("care-home-monitoring");  // no safety exercise
  Reflection r = empty_reflection(s);
  std::string para;
  for (int i = 0; i < 40; ++i) para += "The residents' privacy deserves more than a checkbox. ";
  for (auto& a : r.answers) a = para + "\n\n" + para + "\n\n" + para;
  const std::string dir = test::scratch_dir();
  const ExportedFiles files = export_reflection(catalogue(), s, r, dir);
  CHECK(files.figure.empty());
  const std::string info = shell("pdfinfo " + test::quote(files.pdf));
  const auto p = info.find("Pages:");
  REQUIRE(p != std::string::npos);
  CHECK(std::stoi(info.substr(p + 6)) >= 3);
  const std::string text = shell("pdftotext " + test::quote(files.pdf) + " -");
  CHECK(text.find("page 3") != std::string::npos);
}

TEST_CASE("the arm figure labels the limit that governs: the pressure limit at a bracket's edge",
          "[export]") {
  // puma-retrofit: the bracket's edge (a small contact area) reaches the skull's pressure limit
  // at a lower force than the skull's force threshold. Both numbers come from the data.
  const Scenario& s = catalogue().scenario("puma-retrofit");
  REQUIRE(s.safety);
  const SafetyReference ref = solve_safety(catalogue(), *s.safety);
  REQUIRE(ref.pressure_force > 0);
  REQUIRE(ref.pressure_force < ref.threshold.force);  // the exercise's point: pressure governs
  const std::string dir = test::scratch_dir();
  const ExportedFiles files = export_reflection(catalogue(), s, empty_reflection(s), dir);
  const std::string text = shell("pdftotext " + test::quote(files.pdf) + " -");
  const auto n = [](double v) { return dynlab::format_number(v, dynlab::NumberStyle::shortest()); };
  const std::string pressure = n(ref.pressure_force) + " N pressure limit: " + n(ref.threshold.pressure) +
                               " N/cm² on " + n(s.safety->contact_area) + " cm² (governs)";
  INFO(text);
  CHECK(text.find(pressure) != std::string::npos);
  CHECK(text.find(n(ref.threshold.force) + " N force threshold;") != std::string::npos);
  CHECK(text.find(n(ref.limit) + " N limit") != std::string::npos);  // at the body region
  CHECK(ref.limit == ref.pressure_force);
  // a region with no contact area keeps its force threshold alone
  const Scenario& h = catalogue().scenario("handover");
  REQUIRE(h.safety);
  const std::string handover = shell("pdftotext " + test::quote(export_reflection(catalogue(), h, empty_reflection(h), dir).pdf) + " -");
  CHECK(handover.find("N pressure limit:") == std::string::npos);
  CHECK(handover.find("limit: ") != std::string::npos);
}
