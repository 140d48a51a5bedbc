#include "dynlab/ethics/summary.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <set>

#include "dynlab/ethics/reflection.hpp"
#include "dynlab/html/page.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;

namespace {

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto p = text.find(from);
  REQUIRE(p != std::string::npos);
  return text.replace(p, from.size(), to);
}

/// A class folder: the two samples under students' names, a third with an identifying sentence,
/// and two unreadable files.
std::string class_folder() {
  const std::string dir = test::scratch_dir();
  std::string complete = test::read(test::source("samples/handover-complete.md"));
  complete = replaced(complete, "student: Sample Student (complete)", "student: Grace Hopper");
  complete = replaced(complete, "Accountability is shared but not vague:",
                      "Accountability, as Grace Hopper (grace@example.edu, 12345678) sees it, is "
                      "shared but not vague:");
  test::write(dir + "/hopper-grace.md", complete);
  std::string incomplete = test::read(test::source("samples/handover-incomplete.md"));
  test::write(dir + "/turing.md",
              replaced(incomplete, "student: Sample Student (incomplete)", "student: Alan Turing"));
  Reflection care = empty_reflection(catalogue().scenario("care-home-monitoring"));
  care.student = "Ada Lovelace";
  care.answers = {"Privacy matters to the residents, because the cameras record their bedrooms.",
                  "", ""};
  test::write(dir + "/lovelace.md",
              render_reflection(catalogue(), catalogue().scenario("care-home-monitoring"), care));
  test::write(dir + "/empty.md", "");
  test::write(dir + "/latin1.md", "scenario: handover\ncaf\xE9\n");
  test::write(dir + "/notes.txt", "not a reflection, not read");
  return dir;
}

}  // namespace

TEST_CASE("the class summary reads every reflection and lists the unreadable ones", "[summary]") {
  const ClassSummary s = read_class(catalogue(), class_folder());
  CHECK(s.entries.size() == 3);
  REQUIRE(s.unreadable.size() == 2);
  CHECK(s.unreadable[0].first == "empty.md");
  CHECK(s.unreadable[0].second.find("empty.md: the file is empty") == 0);
  CHECK(s.unreadable[1].second.find("not valid UTF-8") != std::string::npos);
  std::set<std::string> labels;
  for (const auto& e : s.entries) labels.insert(e.label);
  CHECK(labels == std::set<std::string>{"R1", "R2", "R3"});
}

TEST_CASE("the summary is self-contained HTML with charts and anonymised excerpts", "[summary]") {
  const std::string dir = class_folder();
  const std::string html = summary_html(catalogue(), read_class(catalogue(), dir));
  CHECK(html.find("<!DOCTYPE html>") == 0);
  CHECK(html.find("</html>") != std::string::npos);
  // Charts are embedded PNGs; nothing is loaded from elsewhere.
  std::size_t images = 0;
  for (std::size_t p = 0;
       (p = html.find("src=\"data:image/png;base64,iVBOR", p)) != std::string::npos; ++p)
    ++images;
  CHECK(images >= 3);
  CHECK(html.find("src=\"http") == std::string::npos);
  CHECK(html.find("<link") == std::string::npos);
  // Completion, principles, safety.
  CHECK(html.find("<td>handover</td><td class=\"n\">2</td><td class=\"n\">1</td>") != std::string::npos);
  CHECK(html.find("<td>Accountability</td>") != std::string::npos);
  CHECK(html.find("Safety computations") != std::string::npos);
  // Anonymised: no names, e-mail addresses or student numbers anywhere.
  for (const char* leak :
       {"Hopper", "Grace", "Turing", "Lovelace", "grace@example.edu", "12345678"})
    CHECK(html.find(leak) == std::string::npos);
  CHECK(html.find("[name]") != std::string::npos);
  CHECK(html.find("[email]") != std::string::npos);
  CHECK(html.find("[id]") != std::string::npos);
  CHECK(html.find("cameras record their bedrooms") != std::string::npos);  // an excerpt
  // The unreadable files are named so the instructor can follow up.
  CHECK(html.find("empty.md") != std::string::npos);
}

TEST_CASE("ethics-reflection --summary writes the report", "[summary][cli]") {
  const std::string dir = class_folder();
  const std::string out = test::scratch_dir() + "/report.html";
  const test::Run run =
      test::run_tool("--summary " + test::quote(dir) + " --out " + test::quote(out));
  CHECK(run.exit_code == 0);
  CHECK(run.err.find("3 reflections, 2 unreadable") != std::string::npos);
  CHECK(test::read(out).find("<!DOCTYPE html>") == 0);
  CHECK(test::run_tool("--summary " + test::quote(dir)).exit_code == 2);  // --out missing
}

TEST_CASE("the summary uses the one page stylesheet and escapes names", "[summary][html]") {
  const std::string dir = class_folder();
  test::write(dir + "/<script>alert(1).md", "");  // an unreadable file, named on the page
  const std::string page = summary_html(catalogue(), read_class(catalogue(), dir), "Class <i>");
  CHECK(page.find("<style>\n" + dynlab::html::stylesheet() + "</style>") != std::string::npos);
  CHECK(page.find("<style>", page.find("<style>") + 1) == std::string::npos);
  CHECK(page.find("style=") == std::string::npos);
  CHECK(page.find("<script") == std::string::npos);
  CHECK(page.find("<td>&lt;script&gt;alert(1).md</td>") != std::string::npos);
  CHECK(page.find("<h1>Class &lt;i&gt;</h1>") != std::string::npos);
}
