// The document engine: pages, the flow of paragraphs across pages, lead-ins kept with what
// follows, floating figures, the page frame; and that it is the sources' one PDF engine and
// plot2d's the one Pango setup.
#include "dynlab/document/document.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "dynlab/document/markup.hpp"
#include "dynlab/document/pdf_output.hpp"
#include "test_paths.hpp"

using dynlab::document::Document;
using dynlab::document::FigureArt;
using dynlab::document::PageStyle;
using dynlab::document::PdfOutput;
using dynlab::document::TextStyle;

namespace {

std::string long_text(int sentences) {
  std::string s;
  for (int i = 0; i < sentences; ++i)
    s += "The torque is the transpose of the Jacobian times the force. ";
  return s;
}

}  // namespace

TEST_CASE("a paragraph longer than a page breaks between lines onto the next", "[document]") {
  PdfOutput out = PdfOutput::discard();
  Document d(out.surface(), PageStyle{});
  d.new_page();
  REQUIRE(d.page() == 1);
  const std::string text = long_text(150);
  const double one_page = d.bottom() - d.top();
  REQUIRE(d.measure(text, TextStyle{}) > one_page);  // it cannot fit one page
  const double first = d.paragraph(text, TextStyle{});
  CHECK(first == Approx(d.top()).margin(1e-9));
  CHECK(d.page() >= 2);
  CHECK(d.y() <= d.bottom() + TextStyle{}.space_after);
}

TEST_CASE("a heading and a lead-in move to the next page with the block they introduce",
          "[document]") {
  PdfOutput out = PdfOutput::discard();
  Document d(out.surface(), PageStyle{});
  d.new_page();
  // Fill the page until less than a table's height is left, then a heading, a lead-in and the
  // table.
  while (d.y() < d.bottom() - 60) d.paragraph("Filler line.");
  const int page = d.page();
  d.section("Worked example");
  d.paragraph("The table below lists:");
  CHECK(d.page() == page);  // both wait
  std::vector<std::vector<std::string>> rows(6, {"a", "b"});
  d.table({"x", "y"}, rows, {0.5, 0.5});
  CHECK(d.page() == page + 1);
}

TEST_CASE("a figure that does not fit floats and the text goes on", "[document]") {
  PdfOutput out = PdfOutput::discard();
  Document d(out.surface(), PageStyle{}, true);
  d.new_page();
  while (d.y() < d.bottom() - 120) d.paragraph("Filler line.");
  const int page = d.page();
  FigureArt art;  // 400 × 300 pt: too tall for what is left
  d.figure(art, "A figure", 0.8);
  d.paragraph("Text after the figure.");
  CHECK(d.page() == page);  // the text stayed
  d.flush_floats();
  CHECK(d.page() == page + 1);  // the figure opened the next page
}

TEST_CASE("skip, ensure and block start a new page only when the height does not fit",
          "[document]") {
  PdfOutput out = PdfOutput::discard();
  PageStyle frame;
  frame.footer = "notes";
  Document d(out.surface(), frame);
  d.new_page();
  const double y0 = d.y();
  d.skip(10);
  CHECK(d.y() == Approx(y0 + 10).margin(1e-9));
  d.ensure(d.bottom() - d.y());  // exactly fits
  CHECK(d.page() == 1);
  double drawn_at = -1;
  d.block(d.bottom() - d.y() + 1, [&](cairo_t*, double, double y) { drawn_at = y; });
  CHECK(d.page() == 2);
  CHECK(drawn_at == Approx(d.top()).margin(1e-9));
  d.skip(d.bottom());  // more than a page: a new page, not a run of them
  CHECK(d.page() == 3);
}

TEST_CASE("a PDF in memory has its pages and metadata", "[document]") {
  PdfOutput out = PdfOutput::memory({"Engine test", "dynlab", "document_tests", ""});
  {
    Document d(out.surface(), PageStyle{});
    d.new_page();
    d.paragraph(long_text(200), TextStyle{});
  }
  const std::string pdf = out.finish();
  REQUIRE(pdf.size() > 1000);
  CHECK(pdf.rfind("%PDF-", 0) == 0);
  CHECK(pdf.find("/Count 3") != std::string::npos);
  CHECK(pdf.find("Engine test") != std::string::npos);
}

TEST_CASE("markup: invalid markup is detected, inline Markdown becomes markup", "[document]") {
  CHECK(dynlab::document::valid_markup("<b>bold</b> and x<sub>1</sub>"));
  CHECK_FALSE(dynlab::document::valid_markup("<b>unclosed"));
  CHECK(dynlab::document::markdown_inline("a **safe** `stop` *now*") ==
        "a <b>safe</b> <tt>stop</tt> <i>now</i>");
  CHECK(dynlab::document::markdown_inline("3 < 4 **") == "3 &lt; 4 **");
}

namespace {

/// The C++ sources of the tree (paths relative to its top), without build folders, hidden
/// folders and tests, each with its text.
std::map<std::string, std::string> sources() {
  namespace fs = std::filesystem;
  const fs::path root = DYNLAB_SOURCE_DIR;
  std::map<std::string, std::string> out;
  fs::recursive_directory_iterator it(root), end;
  for (; it != end; ++it) {
    const std::string leaf = it->path().filename().string();
    const bool skipped_dir = leaf.rfind("build", 0) == 0 || leaf[0] == '.' || leaf == "tests";
    if (it->is_directory() && skipped_dir) it.disable_recursion_pending();
    if (!it->is_regular_file()) continue;
    if (const auto ext = it->path().extension(); ext == ".cpp" || ext == ".hpp") {
      std::ifstream in(it->path());
      out[fs::relative(it->path(), root).generic_string()] =
          std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the document engine and the Pango setup are the only ones in the sources",
          "[document][one-definition]") {
  // Who may make a PDF surface, end a page or set up a Pango context: the engine, plot2d's figure
  // canvas (a figure as a one-page PDF) and plot2d's one Pango setup.
  const std::map<std::string, std::set<std::string>> owners{
      {"cairo_pdf_surface_create",
       {"figures/document/src/pdf_output.cpp", "figures/plot2d/src/canvas.cpp"}},
      {"cairo_show_page", {"figures/document/src/document.cpp"}},
      {"pango_cairo_context_set_resolution", {"figures/plot2d/src/pango_context.cpp"}},
      {"pango_cairo_create_context", {"figures/plot2d/src/pango_context.cpp"}},
      {"pango_cairo_create_layout", {}}};
  const std::map<std::string, std::string> tree = sources();
  REQUIRE(tree.count("figures/document/src/pdf_output.cpp") == 1);  // the walk found the sources
  std::vector<std::string> copies;
  for (const auto& [path, text] : tree)
    for (const auto& [mark, allowed] : owners)
      if (text.find(mark) != std::string::npos && allowed.count(path) == 0)
        copies.push_back(path + ": " + mark);
  CHECK(copies == std::vector<std::string>{});
}
