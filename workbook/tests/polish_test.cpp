// What a lecturer's red pen found in the workbook (session 9): the poses in headings, captions
// and bookmarks set as q with a subscript; a figure kept in the section that refers to it;
// chapter 6's load named plainly; chapter 5's comparison drawn on the student's own arm.
// Each test reads one edition (the suite's student edition, or student s1234567's of
// student_edition.hpp), then the PDF's text (pdftotext), its words' boxes (pdftotext -bbox) and its
// bookmarks (the file).
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/model/robot_file.hpp"
#include "fixture_folder.hpp"
#include "shell_output.hpp"
#include "student_edition.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
namespace examples = dynlab::examples;

using dynlab::test::shell_output;

namespace {

const std::string binary = std::string(DYNLAB_BINARY_DIR) + "/bin/workbook";


/// One edition written into a folder of its own, removed at the end of the test run.
struct Rendered {
  fs::path dir, pdf;
  explicit Rendered(const std::string& options) {
    dir = fs::temp_directory_path() / ("workbook-polish-test-" + std::to_string(::getpid()) + "-" +
                                       std::to_string(std::hash<std::string>{}(options) % 100000));
    fs::create_directories(dir);
    pdf = dir / "workbook.pdf";
    const int rc = std::system((binary + " " + options + " --quiet --out " +
                                pdf.string() + " 2>/dev/null")
                                   .c_str());
    REQUIRE(rc == 0);
  }
  ~Rendered() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  Rendered(const Rendered&) = delete;
  Rendered& operator=(const Rendered&) = delete;
};

/// The student edition: under ctest, the suite's one render (fixture workbook-editions, tests
/// tagged [workbook-editions]); run alone, one of this process's own.
fs::path student_edition() {
  const fs::path shared = dynlab::test::fixture_folder("workbook-editions");
  if (!shared.empty()) return shared / "workbook-student.pdf";
  static const Rendered r("--edition student");
  return r.pdf;
}

/// A word of the page as pdftotext -bbox boxes it (poppler starts a new word where the size or
/// the baseline changes: a subscript is a word of its own, lower than the one before it).
struct Word {
  int page = 0;
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string text;
};

std::string unescape_html(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&#39;", "'"}, {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

std::vector<Word> words(const fs::path& pdf) {
  std::istringstream in(shell_output("pdftotext -bbox " + pdf.string() + " -"));
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">(.*)</word>)re");
  std::vector<Word> out;
  int page = 0;
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (line.find("<page ") != std::string::npos) ++page;
    if (std::regex_search(line, m, word))
      out.push_back({page, std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4]), unescape_html(m[5])});
  }
  return out;
}

/// Whether `base` (a word ending in the symbol, "q" or "jtraj(q") is followed on its page by a
/// word starting with `sub` set as a subscript: smaller, and its top lower than the base's.
bool subscripted(const std::vector<Word>& ws, const std::string& before, const std::string& base,
                 const std::string& sub) {
  for (std::size_t i = 1; i + 1 < ws.size(); ++i) {
    const Word &a = ws[i - 1], &b = ws[i], &s = ws[i + 1];
    if (a.text != before || b.text != base || s.text.rfind(sub, 0) != 0 || s.page != b.page) continue;
    const double h = b.y1 - b.y0, hs = s.y1 - s.y0;
    if (hs < 0.9 * h && s.y0 > b.y0 + 0.15 * h) return true;
  }
  return false;
}

/// The PDF's bookmark titles (and the document's title): each /Title string of the file, a
/// literal (...) or UTF-16BE hex <FEFF...>, as UTF-8.
std::vector<std::string> bookmark_titles(const fs::path& pdf) {
  std::ifstream in(pdf, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> out;
  const std::string key = "/Title ";
  for (std::size_t at = bytes.find(key); at != std::string::npos; at = bytes.find(key, at + 1)) {
    std::size_t i = at + key.size();
    std::string title;
    if (bytes[i] == '(') {
      for (++i; i < bytes.size() && bytes[i] != ')'; ++i) {
        if (bytes[i] == '\\') ++i;
        title += bytes[i];
      }
    } else if (bytes[i] == '<') {
      const std::size_t end = bytes.find('>', i);
      const std::string hex = bytes.substr(i + 1, end - i - 1);
      std::vector<unsigned> units;
      for (std::size_t k = 4; k + 4 <= hex.size(); k += 4) units.push_back(std::stoul(hex.substr(k, 4), nullptr, 16));
      for (std::size_t k = 0; k < units.size(); ++k) {
        unsigned c = units[k];
        if (c >= 0xD800 && c < 0xDC00 && k + 1 < units.size()) c = 0x10000 + ((c - 0xD800) << 10) + (units[++k] - 0xDC00);
        if (c < 0x80) {
          title += static_cast<char>(c);
        } else if (c < 0x800) {
          title += static_cast<char>(0xC0 | (c >> 6));
          title += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
          title += static_cast<char>(0xE0 | (c >> 12));
          title += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
          title += static_cast<char>(0x80 | (c & 0x3F));
        } else {
          title += static_cast<char>(0xF0 | (c >> 18));
          title += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
          title += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
          title += static_cast<char>(0x80 | (c & 0x3F));
        }
      }
    } else {
      continue;
    }
    out.push_back(title);
  }
  return out;
}

std::string squeeze(const std::string& text) {
  std::string out;
  for (const char c : text)
    if (c != ' ' && c != '\n' && c != '\t' && c != '\f') out += c;
  return out;
}

/// A bare pose name, "qn" where the lecture writes q with a subscript n.
const std::regex bare_pose(R"((^|[^A-Za-z_])q[zrns]([^A-Za-z_]|$))");

}  // namespace

TEST_CASE("headings, Table 4.1's caption and the bookmarks set the poses as q with a subscript",
          "[workbook][polish][poses][workbook-editions]") {
  const fs::path pdf = student_edition();
  const std::vector<Word> ws = words(pdf);
  REQUIRE(ws.size() > 1000);
  const examples::ToolboxSession& session = dynlab::examples::toolbox_session();
  REQUIRE(session.configuration == "qn");
  REQUIRE(session.jtraj_from == "qz");
  REQUIRE(session.jtraj_to == "qr");
  // Chapter 3's heading: "... the Puma 560 at q" with n below; chapter 8's: "q_z to q_r".
  CHECK(subscripted(ws, "at", "q", "n"));
  CHECK(subscripted(ws, "example:", "q", "z"));
  CHECK(subscripted(ws, "to", "q", "r"));
  // Table 4.1's caption: "rne(q, 0·q, 0·q) along jtraj(q_z, q_r, 10)".
  CHECK(subscripted(ws, "along", "jtraj(q", "z"));
  // No pose is left bare as a word of its own anywhere (the toolbox's calls in code type,
  // p560.gravload(qn), are what a student types and stay as they are).
  for (const Word& w : ws) {
    INFO("page " << w.page << ": " << w.text);
    if (w.text == "qn" || w.text == "qz" || w.text == "qr") CHECK(w.text.empty());
  }

  const std::vector<std::string> titles = bookmark_titles(pdf);
  REQUIRE(titles.size() > 40);
  const std::string puma = dynlab::load_robot(session.robot).robot.display_name();
  std::string all;
  for (const std::string& t : titles) {
    INFO(t);
    CHECK_FALSE(std::regex_search(t, bare_pose));
    all += t + "\n";
  }
  INFO(all);
  CHECK(all.find("Worked example: the " + puma + " at qₙ\n") != std::string::npos);
  CHECK(all.find("Worked example: q_z to qᵣ in ") != std::string::npos);  // Unicode has no subscript z
  // The check sees what the red pen saw.
  CHECK(std::regex_search(std::string("Worked example: the Puma 560 at qn"), bare_pose));
}

TEST_CASE("a figure stays in the section that refers to it, and chapter 6 names the lecture's load plainly",
          "[workbook][polish][pages][workbook-editions]") {
  const fs::path pdf = student_edition();
  // The section headings are the bookmarks below the chapters ("Theory", "Worked example", ...).
  const std::vector<std::string> titles = bookmark_titles(pdf);
  // The text in reading order, page after page: no heading lies between a figure's first
  // mention and its caption (the caption is the centred line that starts with its label).
  std::vector<std::string> lines;
  {
    std::istringstream in(shell_output("pdftotext -layout " + pdf.string() + " -"));
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  REQUIRE(lines.size() > 1000);
  const auto trimmed = [](const std::string& l) {
    const std::size_t a = l.find_first_not_of(" \f");
    return a == std::string::npos ? std::string() : l.substr(a, l.find_last_not_of(' ') - a + 1);
  };
  const std::regex caption(R"(^[ \f]{2,}(Figure [0-9]+\.[0-9]+) )");
  int figures_seen = 0;
  std::smatch m;
  for (std::size_t c = 0; c < lines.size(); ++c) {
    if (!std::regex_search(lines[c], m, caption)) continue;
    const std::string label = m[1].str();
    std::size_t first = c;
    for (std::size_t k = 0; k < c; ++k)
      if (lines[k].find(label + " ") != std::string::npos || lines[k].find(label + ",") != std::string::npos ||
          lines[k].find(label + ";") != std::string::npos || lines[k].find(label + ".") != std::string::npos) {
        first = k;
        break;
      }
    ++figures_seen;
    for (std::size_t k = first + 1; k < c; ++k)
      for (const std::string& t : titles) {
        INFO(label << " is referred to on line " << first << " and captioned on line " << c
                   << ", past the heading on line " << k << ": " << t);
        CHECK(trimmed(lines[k]) != t);
      }
  }
  // Every figure the text names was found by its caption.
  std::set<std::string> labels;
  const std::regex label_anywhere(R"(Figure [0-9]+\.[0-9]+)");
  for (const std::string& l : lines)
    for (auto it = std::sregex_iterator(l.begin(), l.end(), label_anywhere); it != std::sregex_iterator(); ++it)
      labels.insert(it->str());
  CHECK(labels.size() >= 10);
  CHECK(figures_seen == static_cast<int>(labels.size()));

  // Chapter 6: the lecture's load in a plain phrase, not "(the lecture's: the weight ...; g makes
  // m g the lecture's tip force)".
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const std::string t = squeeze(text);
  CHECK(t.find("thelecture's:theweight") == std::string::npos);
  CHECK(t.find("gmakesmg") == std::string::npos);
  CHECK(t.find("m/s²,thelecture'sloadandtipforce:") != std::string::npos);
}

TEST_CASE("workbook --student: Figure 5.1 compares Newton-Euler and Lagrange on the student's own arm",
          "[workbook][polish][student][workbook-student]") {
  const dynlab::workbook_test::StudentEdition edition = dynlab::workbook_test::student_edition_of_s1234567();
  REQUIRE(edition.rc == 0);
  const std::string t = squeeze(edition.text);
  const std::size_t chapter = t.find("Workedexample:yourowntwo-linkarm");
  REQUIRE(chapter != std::string::npos);
  const std::size_t figure = t.find("Newton–EulervsLagrangealong", chapter);
  REQUIRE(figure != std::string::npos);
  INFO(t.substr(figure, 120));
  CHECK(t.find("Newton–EulervsLagrangealongarandomjtraj(2s),yourowntwo-linkarm", figure) == figure);
  CHECK(t.find("Puma560", figure) > t.find("Figure5.1", figure));  // the title names no Puma
}
