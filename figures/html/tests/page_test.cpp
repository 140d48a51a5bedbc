#include "dynlab/html/page.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "dynlab/util/base64.hpp"
#include "test_paths.hpp"

using namespace dynlab;

namespace {
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = 0; (p = text.find(what, p)) != std::string::npos; p += what.size()) ++n;
  return n;
}
}  // namespace

TEST_CASE("a page is one self-contained document with the shared stylesheet", "[html]") {
  const std::string page = html::Page("Statics", "de").paragraph("x").str();
  CHECK(page.rfind("<!DOCTYPE html>\n<html lang=\"de\">", 0) == 0);
  CHECK(page.find("<title>Statics</title>") != std::string::npos);
  CHECK(count(page, "<style>") == 1);
  CHECK(page.find("<style>\n" + html::stylesheet() + "</style>") != std::string::npos);
  CHECK(page.find("name=\"viewport\" content=\"width=device-width") != std::string::npos);
  CHECK(page.find("<p>x</p>") != std::string::npos);
  CHECK(page.size() - page.rfind("</body></html>\n") == std::string("</body></html>\n").size());
}

TEST_CASE("the stylesheet keeps a page readable on a phone and a wide screen", "[html]") {
  const std::string& css = html::stylesheet();
  CHECK(css.find("body{") != std::string::npos);
  CHECK(css.find("max-width:960px") != std::string::npos);             // a column on 1280 px
  CHECK(css.find("img{max-width:100%;height:auto}") != std::string::npos);  // images shrink at 390 px
  CHECK(css.find(".table{overflow-x:auto") != std::string::npos);      // wide tables scroll
  CHECK(css.find("@media (max-width:480px)") != std::string::npos);
  // Tables come in the scrolling box.
  const std::string t = html::Table({"a"}).row({html::Cell::text("1", "n")}).str();
  CHECK(t == "<div class=\"table\"><table>\n<tr><th>a</th></tr>\n<tr><td class=\"n\">1</td></tr>\n"
             "</table></div>\n");
}

TEST_CASE("text is escaped everywhere unless it is given as markup", "[html]") {
  const std::string evil = "<script>alert('x')</script>";
  html::Table t({evil});
  t.row({html::Cell::text(evil), html::Cell::raw("<b>kept</b>")});
  const std::string page = html::Page(evil)
                               .heading(1, evil)
                               .heading(2, evil, "warn")
                               .paragraph(evil, "meta")
                               .list({evil})
                               .preformatted(evil)
                               .table(t)
                               .image({1, 2, 3}, evil)
                               .paragraph_markup("<em>kept</em>")
                               .str();
  CHECK(page.find("<script") == std::string::npos);
  CHECK(count(page, "&lt;script&gt;alert(&apos;x&apos;)&lt;/script&gt;") == 9);
  CHECK(page.find("<h2 class=\"warn\">") != std::string::npos);
  CHECK(page.find("<b>kept</b>") != std::string::npos);
  CHECK(page.find("<p><em>kept</em></p>") != std::string::npos);
}

TEST_CASE("an image is its PNG bytes as a base64 data URI with alt text", "[html]") {
  const std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n'};
  CHECK(html::image(png, "a \"chart\"") ==
        "<img alt=\"a &quot;chart&quot;\" src=\"data:image/png;base64," + base64(png) + "\">");
  CHECK(html::image(png, "c", 462, 308) ==
        "<img alt=\"c\" width=\"462\" height=\"308\" src=\"data:image/png;base64,iVBORw0K\">");
}

TEST_CASE("the page builder and the escape are the only ones in the sources", "[html][one-definition]") {
  namespace fs = std::filesystem;
  // Who may spell out a page head, a data URI or an entity: the owners, and tests that check them.
  const auto owner = [](const std::string& rel) {
    return rel == "figures/html/src/page.cpp" || rel == "figures/html/include/dynlab/html/page.hpp" ||
           rel == "lib/src/util/escape.cpp" || rel == "lib/include/dynlab/util/escape.hpp" ||
           rel.find("/tests/") != std::string::npos;
  };
  std::vector<std::string> copies;
  const fs::path root = DYNLAB_SOURCE_DIR;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator(); ++it) {
    const std::string name = it->path().filename().string();
    if (it->is_directory() && (name.rfind("build", 0) == 0 || name[0] == '.')) {
      it.disable_recursion_pending();
      continue;
    }
    const std::string ext = it->path().extension().string();
    if (!it->is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
    const std::string rel = fs::relative(it->path(), root).generic_string();
    if (owner(rel)) continue;
    std::ifstream in(it->path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    for (const char* mark : {"<!DOCTYPE html", "data:image/png;base64", "\"&lt;\"", "\"&amp;\""})
      if (text.find(mark) != std::string::npos) copies.push_back(rel + ": " + mark);
  }
  INFO([&] {
    std::string s;
    for (const auto& c : copies) s += c + "\n";
    return s;
  }());
  CHECK(copies.empty());
}
