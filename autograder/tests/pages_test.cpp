// The grader's two pages (a student's report, the class report) are built with the one page
// builder: its stylesheet and nothing else, and every name escaped.
#include <catch2/catch.hpp>
#include <filesystem>

#include "dynlab/grader/batch.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/html/page.hpp"
#include "dynlab/util/files.hpp"

namespace fs = std::filesystem;
using namespace dynlab;
using namespace dynlab::grader;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}

void shares_the_stylesheet(const std::string& page) {
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(count(page, "<style>") == 1);
  CHECK(count(page, "style=") == 0);  // no inline styles beside it
  CHECK(page.find("<style>\n" + html::stylesheet() + "</style>") != std::string::npos);
}
}  // namespace

TEST_CASE("the student and class reports share the one stylesheet and escape names", "[report][html]") {
  GradeResult g;
  g.assignment = "statics";
  g.title = "Statics <b>";
  CaseResult c;
  c.function = "gravload";
  c.id = "<script>alert(1)</script>";
  c.set = "public";
  c.reason = "1 of 1 outputs wrong";
  c.max_score = 1;
  g.cases = {c};
  g.max_score = 1;
  g.protections = {"no network <none>"};
  const std::string report = html_report(g);
  shares_the_stylesheet(report);
  CHECK(report.find("<script") == std::string::npos);
  CHECK(report.find("gravload: &lt;script&gt;alert(1)&lt;/script&gt;") != std::string::npos);
  CHECK(report.find("<title>Statics &lt;b&gt; — dynlab report</title>") != std::string::npos);
  CHECK(report.find("<li>no network &lt;none&gt;</li>") != std::string::npos);

  const fs::path out = fs::temp_directory_path() / "dynlab-pages-test";
  fs::remove_all(out);
  const std::string student = "<script>alert(2)";
  write_reports(g, (out / student).string());
  write_class_files({Student{student, "", false, ""}}, out.string(), g.title);
  const std::string cls = read_file((out / "class-report.html").string());
  shares_the_stylesheet(cls);
  CHECK(cls.find("<script") == std::string::npos);
  CHECK(cls.find("<td>&lt;script&gt;alert(2)</td>") != std::string::npos);               // the student
  CHECK(cls.find("<a href=\"&lt;script&gt;alert(2)/report.html\">") != std::string::npos);
  CHECK(cls.find("<td>gravload: &lt;script&gt;alert(1)&lt;/script&gt;</td>") != std::string::npos);  // the test
  CHECK(cls.find("1 of 1 students graded.") != std::string::npos);
  CHECK(count(cls, "data:image/png;base64,") >= 2);  // the scores, the kinds of failure
  fs::remove_all(out);
}
