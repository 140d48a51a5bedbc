// The workbook binary end to end: both editions built once per test run, then inspected with
// poppler's pdfinfo / pdftotext / pdftoppm and Cairo's PNG reader.
#include <cairo.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "dynlab/examples/statics_sign.hpp"
#include "dynlab/examples/worked_examples.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/workbook/class_answers.hpp"
#include "dynlab/workbook/expected.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_solids.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/dynamics/rigid_body.hpp"
#include "dynlab/dynamics/statics.hpp"
#include "dynlab/examples/course_secret.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/model/model.hpp"
#include "fixture_folder.hpp"
#include "shell_output.hpp"
#include "student_edition.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

using dynlab::test::shell_output;

namespace {

const std::string binary = std::string(DYNLAB_BINARY_DIR) + "/bin/workbook";


/// The numbered chapters, in order.
const std::vector<std::string> chapter_titles = {
    "Rigid-body acceleration", "Inertia tensors", "Newton-Euler", "The equations of motion",
    "The Lagrangian formulation", "Static forces", "Friction, payload, wrenches and motors",
    "Torques along a trajectory", "Ethics in robotics"};

/// A folder of this test process's own, removed when it exits.
struct OwnFolder {
  fs::path dir;
  explicit OwnFolder(const std::string& name)
      : dir(fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    fs::create_directories(dir);
  }
  ~OwnFolder() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  OwnFolder(const OwnFolder&) = delete;
  OwnFolder& operator=(const OwnFolder&) = delete;
};

/// Where a test writes what it makes itself (page images, refused outputs): never a fixture's
/// folder, which the tests running beside it read.
const fs::path& scratch() {
  static const OwnFolder f("workbook-test-scratch");
  return f.dir;
}

/// The lecture's two editions, as `workbook --json --both DIR` writes them, with the JSON summary
/// it printed (summary.json) and each edition's text (pdftotext -layout, workbook-*.txt).
void render_editions(const fs::path& dir) {
  int rc = -1;
  const std::string out = shell_output(binary + " --json --both " + dir.string(), &rc);
  REQUIRE(rc == 0);
  REQUIRE_NOTHROW(nlohmann::json::parse(out));  // stdout is the JSON object alone
  dynlab::test::write_file_atomically(dir / "summary.json", out);
  for (const char* edition : {"student", "instructor"}) {
    const fs::path pdf = dir / ("workbook-" + std::string(edition) + ".pdf");
    dynlab::test::write_file_atomically(fs::path(pdf).replace_extension(".txt"),
                                        shell_output("pdftotext -layout " + pdf.string() + " -"));
  }
}

/// Both editions, rendered once per ctest run by the fixture workbook-editions (the tests tagged
/// [workbook-editions] read its folder), or, run alone, once per test process.
struct Built {
  fs::path dir;
  std::string student_text, instructor_text;
  nlohmann::json summary;  ///< what --json printed
  std::unique_ptr<OwnFolder> own;
  Built() {
    dir = dynlab::test::fixture_folder("workbook-editions");
    if (dir.empty()) {
      own = std::make_unique<OwnFolder>("workbook-test");
      dir = own->dir;
      render_editions(dir);
    }
    INFO(dir.string() << ": the fixture's setup test writes both editions here");
    REQUIRE(fs::exists(dir / "summary.json"));
    summary = nlohmann::json::parse(dynlab::test::file_bytes(dir / "summary.json"));
    student_text = dynlab::test::file_bytes(dir / "workbook-student.txt");
    instructor_text = dynlab::test::file_bytes(dir / "workbook-instructor.txt");
  }
  fs::path student() const { return dir / "workbook-student.pdf"; }
  fs::path instructor() const { return dir / "workbook-instructor.pdf"; }
};

const Built& built() {
  static const Built b;
  return b;
}

std::string squeeze(const std::string& s) {
  std::string out;
  for (char c : s)
    if (c != ' ' && c != '\n' && c != '\t') out += c;
  return out;
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

int page_count(const fs::path& pdf) {
  const std::string info = shell_output("pdfinfo " + pdf.string());
  const auto at = info.find("Pages:");
  return at == std::string::npos ? -1 : std::atoi(info.c_str() + at + 6);
}

/// The text of page `page` (1-based) in an edition's text (pdftotext -layout): what comes before
/// that page's form feed, the same text as `pdftotext -layout -f N -l N` gives (compared on every
/// page of both editions), without a pdftotext run per page.
std::string page_text(const std::string& text, int page) {
  std::size_t start = 0;
  for (int p = 1; p < page && start != std::string::npos; ++p) {
    start = text.find('\f', start);
    if (start != std::string::npos) ++start;
  }
  if (start == std::string::npos) return "";
  return text.substr(start, text.find('\f', start) - start);
}

struct TocEntry {
  std::string title;  ///< as printed, e.g. "3. The iterative Newton-Euler formulation"
  int page = 0;
};

/// The contents page's entries: "<title> ...... <page>" lines of page 2.
std::vector<TocEntry> toc(const std::string& text) {
  std::vector<TocEntry> out;
  std::istringstream in(page_text(text, 2));
  const std::regex line(R"(^\s*((?:[0-9]+\. |Appendix: ).*?)[ .]+([0-9]+)\s*$)");
  std::string l;
  std::smatch m;
  while (std::getline(in, l))
    if (std::regex_match(l, m, line)) out.push_back({m[1].str(), std::stoi(m[2].str())});
  return out;
}

/// The running header a page of that TOC entry carries: "Chapter 3 · The iterative ..." or
/// "Appendix".
std::string header_of(const TocEntry& e) {
  if (e.title.rfind("Appendix", 0) == 0) return "Appendix";
  const auto dot = e.title.find(". ");
  return "Chapter " + e.title.substr(0, dot) + " · " + e.title.substr(dot + 2);
}

/// The first line of a page's text (its running header), spaces squeezed.
std::string first_line(const std::string& text) {
  std::istringstream in(text);
  std::string l;
  while (std::getline(in, l))
    if (l.find_first_not_of(" \f") != std::string::npos) break;
  std::string out;
  bool space = false;
  for (char c : l) {
    if (c == ' ' || c == '\f') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

/// pdfimages -list: one row per embedded image (soft masks excluded).
struct ImageRow {
  int page = 0, width = 0, height = 0;
  double x_ppi = 0, y_ppi = 0;
};
std::vector<ImageRow> images(const fs::path& pdf) {
  std::vector<ImageRow> rows;
  std::istringstream in(shell_output("pdfimages -list " + pdf.string()));
  std::string l;
  while (std::getline(in, l)) {
    std::istringstream f(l);
    ImageRow r;
    int num = 0;
    std::string type, color, enc, interp;
    int comp = 0, bpc = 0, object = 0, gen = 0;
    if (!(f >> r.page >> num >> type >> r.width >> r.height >> color >> comp >> bpc >> enc >> interp >>
          object >> gen >> r.x_ppi >> r.y_ppi))
      continue;  // the two header lines
    if (type == "image") rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST_CASE("both editions open and have a sensible page count", "[workbook][workbook-editions]") {
  for (const auto& pdf : {built().student(), built().instructor()}) {
    int rc = -1;
    const std::string info = shell_output("pdfinfo " + pdf.string(), &rc);
    CHECK(rc == 0);
    CHECK(info.find("dynlab") != std::string::npos);  // author
    CHECK(info.find("A4") != std::string::npos);
    const int pages = page_count(pdf);
    CHECK(pages >= 20);
    CHECK(pages <= 80);
  }
  CHECK(page_count(built().instructor()) >= page_count(built().student()) - 2);
}

TEST_CASE("the --json summary: each edition written, its path, pages, chapters and time",
          "[workbook][workbook-editions]") {
  const nlohmann::json& written = built().summary.at("workbooks");
  REQUIRE(written.size() == 2);
  const fs::path pdfs[] = {built().student(), built().instructor()};
  const char* editions[] = {"student", "instructor"};
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(written[i].at("path").get<std::string>() == pdfs[i].string());
    CHECK(written[i].at("edition").get<std::string>() == editions[i]);
    CHECK(written[i].at("pages").get<int>() == page_count(pdfs[i]));
    CHECK(written[i].at("chapters").get<std::size_t>() == chapter_titles.size());
    CHECK(written[i].at("seconds").get<double>() > 0);
  }
}

TEST_CASE("text has every chapter and the lecture's numbers", "[workbook][workbook-editions]") {
  const std::string& t = built().student_text;
  for (const std::string& title : chapter_titles) CHECK(t.find(title) != std::string::npos);
  for (const char* title : {"Contents", "Puma 560", "Notation"}) CHECK(t.find(title) != std::string::npos);
  for (const char* number : {"31.6399", "6.0351", "253.6866", "25.86", "3.6594", "4.4137", "0.9378",
                             "0.1925", "0.1713", "0.1941", "−196"})
    CHECK(squeeze(t).find(number) != std::string::npos);
  CHECK(squeeze(t).find("−98(l1+l2)") != std::string::npos);
  CHECK(t.find("build/bin/grade --assignment newton-euler") != std::string::npos);
}

TEST_CASE("the instructor edition has answers the student edition lacks",
          "[workbook][workbook-editions]") {
  CHECK(built().instructor_text.find("Answer Q3.1") != std::string::npos);
  CHECK(built().instructor_text.find("Expected outputs") != std::string::npos);
  CHECK(built().student_text.find("Answer Q") == std::string::npos);
  CHECK(built().student_text.find("Expected outputs") == std::string::npos);
}

TEST_CASE("every page renders and none is blank", "[workbook][workbook-editions]") {
  const fs::path pages = scratch() / "pages";
  fs::create_directories(pages);
  const fs::path prefix = pages / "page";
  int rc = -1;
  shell_output("pdftoppm -r 20 -png " + built().student().string() + " " + prefix.string(), &rc);
  REQUIRE(rc == 0);
  int pngs = 0;
  for (const auto& e : fs::directory_iterator(pages)) {
    if (e.path().extension() != ".png") continue;
    ++pngs;
    cairo_surface_t* s = cairo_image_surface_create_from_png(e.path().c_str());
    REQUIRE(cairo_surface_status(s) == CAIRO_STATUS_SUCCESS);
    cairo_surface_flush(s);
    const int w = cairo_image_surface_get_width(s), h = cairo_image_surface_get_height(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    long dark = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const unsigned char* px = data + y * stride + 4 * x;
        if (px[0] < 200 || px[1] < 200 || px[2] < 200) ++dark;
      }
    INFO(e.path().string());
    CHECK(dark > 30);
    cairo_surface_destroy(s);
  }
  CHECK(pngs == page_count(built().student()));
}

TEST_CASE("bad input gives exit 2 with one line", "[workbook]") {
  int rc = -1;
  const std::string a = shell_output(binary + " --out /nonexistent-folder/x.pdf 2>&1", &rc);
  CHECK(rc == 2);
  CHECK(a.find("error") != std::string::npos);
  shell_output(binary + " --out " + (scratch() / "x.pdf").string() + " --edition teacher 2>&1", &rc);
  CHECK(rc == 2);
  shell_output(binary + " 2>&1", &rc);
  CHECK(rc == 2);
  shell_output(binary + " --help 2>&1", &rc);
  CHECK(rc == 0);
}

TEST_CASE("the contents' page numbers are the pages the chapters start on",
          "[workbook][workbook-editions]") {
  for (const auto& [pdf, edition] :
       {std::pair{built().student(), &built().student_text}, std::pair{built().instructor(), &built().instructor_text}}) {
    const std::string& text = *edition;
    const std::vector<TocEntry> entries = toc(text);
    REQUIRE(entries.size() == chapter_titles.size() + 1);  // the chapters and the appendix
    const int pages = page_count(pdf);
    REQUIRE(std::count(text.begin(), text.end(), '\f') == pages);  // a form feed ends each page
    // Each page's running header (its left part, before the edition's label on the right).
    std::vector<std::string> headers{""};
    for (int p = 1; p <= pages; ++p) {
      const std::string line = first_line(page_text(text, p));
      headers.push_back(line.substr(0, line.find(" dynlab workbook")));
    }
    int previous = 2;
    for (const auto& e : entries) {
      INFO(pdf.filename().string() << ": " << e.title << " listed on page " << e.page);
      // The first page that carries the chapter's running header.
      const auto found = std::find(headers.begin(), headers.end(), header_of(e));
      REQUIRE(found != headers.end());
      CHECK(found - headers.begin() == e.page);
      CHECK(e.page > previous);
      previous = e.page;
      // The chapter's title is on that page as its heading (which may wrap), not only in the
      // header; the appendix's heading is "Model parameters and notation".
      const std::string page = lower(squeeze(page_text(text, e.page)));
      const std::string title = lower(squeeze(e.title.substr(e.title.find(' ') + 1)));
      CHECK(page.find(title, lower(squeeze(header_of(e))).size()) != std::string::npos);
    }
  }
}

TEST_CASE("the contents' entries are links to the chapters' pages",
          "[workbook][workbook-editions]") {
  const fs::path pdf = built().student();
  const std::vector<TocEntry> entries = toc(built().student_text);
  REQUIRE(entries.size() == chapter_titles.size() + 1);
  // pdftohtml resolves every link annotation on the page to the page it goes to.
  const std::string xml = shell_output("pdftohtml -xml -i -stdout -q -f 2 -l 2 " + pdf.string());
  const std::regex link(R"re(<a href="[^"#]*#([0-9]+)">([^<]*)</a>)re");
  std::map<std::string, int> targets;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), link); it != std::sregex_iterator(); ++it)
    targets[(*it)[2].str()] = std::stoi((*it)[1].str());
  for (const auto& e : entries) {
    INFO(e.title);
    const auto t = targets.find(e.title);
    REQUIRE(t != targets.end());
    CHECK(t->second == e.page);
  }
  // The named destinations exist on those pages too (pdfinfo -dests: "page [ XYZ ...] name").
  const std::string dests = shell_output("pdfinfo -dests " + pdf.string());
  std::vector<std::string> names;
  for (std::size_t i = 1; i <= chapter_titles.size(); ++i) names.push_back("ch" + std::to_string(i));
  names.push_back("appendix");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::regex dest("(^|\\n)\\s*" + std::to_string(entries[i].page) + " \\[[^\\]]*\\] \"" +
                          names[i] + "\"");
    INFO(names[i]);
    CHECK(std::regex_search(dests, dest));
  }
}

TEST_CASE("2D figures are vectors, only the 3D renders are images, at print resolution",
          "[workbook][workbook-editions]") {
  // The 3D figures of the workbook: box-inertia (2), puma-qn (3), the stills of jtraj-motion and
  // fdyn-fall and base-wrench (4).
  const int renders = 5;
  for (const auto& pdf : {built().student(), built().instructor()}) {
    INFO(pdf.filename().string());
    const std::vector<ImageRow> rows = images(pdf);
    CHECK(rows.size() == renders);
    for (const auto& r : rows) {
      INFO("image on page " << r.page << ": " << r.width << " x " << r.height << " at " << r.x_ppi << " ppi");
      CHECK(r.x_ppi >= 200);
      CHECK(r.y_ppi >= 200);
      CHECK(r.width >= 1000);  // rendered for print, not the generator's screen size
    }
  }
  // The plots' own words are text in the PDF: axis labels, legends, titles, tick labels.
  const std::string t = squeeze(built().student_text);
  for (const char* words :
       {"t/T(normalisedtime)", "joints1,4,5,6stayat0", "maxoverjoints", "viscous", "Coulomb,|G|T",
        "PointQonabodyrotating", "outward,i=1→3", "(10kg·g,g=9.8m/s²)"})
    CHECK(t.find(words) != std::string::npos);
  // 3D figures' labels are text over their image as well.
  CHECK(t.find("Basewrenchatq") != std::string::npos);
}

TEST_CASE("no text outside the page's text block", "[workbook][workbook-editions]") {
  // Every word's box (pdftotext -bbox) lies within the margins (66 pt left and right), except on
  // the title page, which has its own layout.
  const std::string html = shell_output("pdftotext -bbox -f 2 " + built().instructor().string() + " -");
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  int words = 0;
  std::vector<std::string> outside;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it) {
    ++words;
    const double x0 = std::stod((*it)[1].str()), y0 = std::stod((*it)[2].str()),
                 x1 = std::stod((*it)[3].str()), y1 = std::stod((*it)[4].str());
    if (x0 < 66 - 2 || x1 > 595.276 - 66 + 2 || y0 < 30 || y1 > 841.89 - 30)
      outside.push_back("'" + (*it)[5].str() + "' at x " + std::to_string(x0) + "–" + std::to_string(x1) +
                        ", y " + std::to_string(y0) + "–" + std::to_string(y1));
  }
  CHECK(words > 3000);
  if (outside.size() > 10) outside.resize(10);
  CHECK(outside == std::vector<std::string>{});
}

TEST_CASE("the instructor edition's expected answers are the grader's references",
          "[workbook][expected][workbook-editions]") {
  // The grader's references, read here from the source tree's cases (make-cases wrote them from
  // the model answers), against what expected_answers() hands the workbook and what the printed
  // instructor edition shows.
  const std::string printed = squeeze(built().instructor_text);
  int outputs = 0;
  for (const dynlab::grader::Assignment& a : dynlab::grader::assignments()) {
    const dynlab::grader::CaseSet set = dynlab::grader::read_cases(
        std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/" + a.name + "/visible.xml");
    const std::vector<dynlab::workbook::ExpectedAnswer> answers =
        dynlab::workbook::expected_answers(a.name);
    REQUIRE(answers.size() == a.functions.size());
    for (std::size_t f = 0; f < answers.size(); ++f) {
      const dynlab::workbook::ExpectedAnswer& e = answers[f];
      INFO(a.name << ": " << e.function << " (case " << e.case_id << ")");
      CHECK(e.function == a.functions[f].name);
      const dynlab::grader::Case* reference = nullptr;
      for (const dynlab::grader::Case& c : set.cases)
        if (c.function == e.function) {
          reference = &c;
          break;
        }
      REQUIRE(reference != nullptr);
      CHECK(reference->id == e.case_id);
      REQUIRE(e.outputs.size() == a.functions[f].outputs.size());
      CHECK(printed.find(squeeze("Expected outputs of " + e.function)) != std::string::npos);
      for (const dynlab::workbook::CaseValue& v : e.outputs) {
        INFO("output " << v.name);
        const auto r = reference->expected.find(v.name);
        REQUIRE(r != reference->expected.end());
        std::vector<double> values;
        if (r->is_number()) values.push_back(r->get<double>());
        if (r->is_array())
          for (const auto& row : *r) {
            if (row.is_array())
              for (const auto& x : row) values.push_back(x.get<double>());
            else
              values.push_back(row.get<double>());
          }
        REQUIRE(values.size() == v.values.size());
        for (std::size_t k = 0; k < values.size(); ++k)
          CHECK(std::abs(v.values[k] - values[k]) <= 1e-12 + 1e-12 * std::abs(values[k]));
        // Each reference, rounded as the workbook prints it, is in the printed text of its line.
        for (double x : values) {
          const std::string shown = dynlab::workbook::number(x);
          CHECK(v.text.find(shown) != std::string::npos);
          // Four decimals for every value, an exact zero too ("0.0000" beside its neighbours: one
          // rule for a printed row), and a value that rounds to zero has no sign.
          char independent[64];
          std::snprintf(independent, sizeof independent, "%.4f", std::abs(x) < 0.5e-4 ? 0.0 : x);
          std::string typeset = independent;  // with the typographic minus sign
          if (typeset[0] == '-') typeset = "−" + typeset.substr(1);
          CHECK(shown == typeset);
        }
        CHECK(printed.find(squeeze("Expected " + v.name + " = " + v.text)) != std::string::npos);
        ++outputs;
      }
    }
  }
  CHECK(outputs >= 18);
  // The regression of issue 14: the equations-of-motion box gave the toolbox's M with the motor
  // inertia (3.6594 …) and joint 1's friction as "Cq̇"; the grader expects the rigid-body M.
  CHECK(printed.find(squeeze("Expected M = [2.8753")) != std::string::npos);
  CHECK(printed.find(squeeze("diag M(qn) = 3.6594")) == std::string::npos);
  CHECK(printed.find(squeeze("Expected Cqd = (−0.0957, 0.3858")) != std::string::npos);
}

namespace {
/// A worked example's parameter as the test expects it printed: shortest form, a true minus.
std::string g_(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", x);
  const std::string t = buf;
  return t[0] == '-' ? "−" + t.substr(1) : t;
}
std::string g3(const Eigen::Vector3d& v) {
  return "(" + g_(v.x()) + "," + g_(v.y()) + "," + g_(v.z()) + ")";
}
}  // namespace

TEST_CASE("the workbook's worked examples are the examples' one definition",
          "[workbook][examples][workbook-editions]") {
  // The same struct the lessons' defaults and the figures read (dynlab/examples): if the workbook
  // typed its own numbers, or another copy drifted, these are not on its pages.
  const std::string t = squeeze(built().student_text);
  const dynlab::examples::RotatingBody& body = dynlab::examples::rotating_body();
  CHECK(t.find("Ω=" + g3(body.body.omega) + "rad/s") != std::string::npos);
  CHECK(t.find("Ω̇=" + g3(body.body.omegadot) + "rad/s²") != std::string::npos);
  CHECK(t.find("Q=" + g3(body.point.position) + "m") != std::string::npos);
  CHECK(t.find("V̇BORG=" + g3(body.body.vdot) + "m/s²") != std::string::npos);
  const dynlab::examples::SolidBox& box = dynlab::examples::box();
  CHECK(t.find("Asolidboxofmass" + g_(box.mass) + "kgwithsidesa=" + g_(box.size.x()) +
               ",b=" + g_(box.size.y()) + ",c=" + g_(box.size.z()) + "m") != std::string::npos);
  CHECK(t.find("Solidbox" + g_(box.mass) + "kg") != std::string::npos);  // the figure beside it
  const dynlab::examples::StaticsArm& arm = dynlab::examples::statics_arm();
  CHECK(t.find("Ftip=(0,−mg)=(0," + g_(arm.tip_force()(1)) + ")Nwithm=" + g_(arm.load_mass) +
               "kgandg=" + g_(arm.g) + "m/s²") != std::string::npos);
  CHECK(t.find("(0,−98)N") != std::string::npos);  // the lecture's tip force
  CHECK(t.find("l1=" + g_(arm.l1) + "m,l2=" + g_(arm.l2) + "m(thecourseware'schoice") !=
        std::string::npos);
  CHECK(t.find("98.1N") == std::string::npos);  // the figure's old g = 9.81
  CHECK(t.find("holding10kg") != std::string::npos);
}

TEST_CASE("no number is typed into the workbook's prose", "[workbook][prose]") {
  // Every string literal of the chapters' sources (and of the writer, front matter and computed
  // numbers they use), markup removed: a decimal number, or a whole number with a unit, must come
  // from lib or the examples instead. The exceptions are explicit: font sizes, table numbers and
  // the lecture's number.
  const std::regex literal(R"re("((?:[^"\\\n]|\\.)*)")re");
  const std::regex markup(R"(<su[bp]>[^<]*</su[bp]>|<[^>]*>)");
  const std::regex allowed(R"(DejaVu Sans( Bold)? [0-9.]+|Table [0-9A]+\.[0-9]+|Lecture 14)");
  const std::regex decimal(R"((^|[^A-Za-z_0-9.])[0-9]+\.[0-9]+)");
  const std::regex with_unit(R"((^|[^A-Za-z_0-9.])[0-9]+ ?(kg|N·m|N m|N\b|m/s|rad/s|J\b|m\b|°))");
  std::vector<std::string> typed;
  int chapters = 0;
  const fs::path src = fs::path(DYNLAB_SOURCE_DIR) / "workbook" / "src";
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    if (entry.path().extension() != ".cpp") continue;
    chapters += entry.path().parent_path().filename() == "chapters";
    std::ifstream in(entry.path());
    REQUIRE(in.good());
    const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = fs::relative(entry.path(), src).generic_string();
    for (auto it = std::sregex_iterator(source.begin(), source.end(), literal);
         it != std::sregex_iterator(); ++it) {
      std::string text = std::regex_replace((*it)[1].str(), markup, "");
      text = std::regex_replace(text, allowed, "");
      if (std::regex_search(text, decimal) || std::regex_search(text, with_unit)) {
        const auto line = std::count(source.begin(), source.begin() + it->position(), '\n') + 1;
        typed.push_back(name + ":" + std::to_string(line) + ": \"" + (*it)[1].str() + "\"");
      }
    }
  }
  CHECK(chapters >= 7);  // the chapters' sources were read
  CHECK(typed == std::vector<std::string>{});
  // The test sees what it must: the sentence issue 14 found.
  const std::string old = "\"□ I can explain 253.6866 N = 25.86 kg × 9.81 m/s².\"";
  std::smatch m;
  REQUIRE(std::regex_search(old, m, literal));
  CHECK(std::regex_search(std::regex_replace(m[1].str(), markup, ""), decimal));
}

namespace {

/// The words of `text` that look like maths markup that leaked: '^' or '<' anywhere, or an
/// underscore that is not part of a code name (an ASCII identifier such as A_vdot_Q or the
/// grader's input A_R_B, a file name, a path): a leaked subscript has maths next to it
/// (V̇_BORG, ᴬ_BR, τ_NE).
std::vector<std::string> markup_leaks(const std::string& text) {
  const std::regex code(R"(^[A-Za-z0-9_.]+$)");
  std::vector<std::string> leaks;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word == "<") continue;  // a relation between spaces (q̇ < 0) is maths, not markup
    if (word.find_first_of("^<") != std::string::npos) {
      leaks.push_back(word);
      continue;
    }
    if (word.find('_') == std::string::npos || word.find('/') != std::string::npos) continue;
    std::string bare = word;
    while (!bare.empty() && std::string(",;:.()[]\"'").find(bare.back()) != std::string::npos)
      bare.pop_back();
    while (!bare.empty() && std::string("([\"'").find(bare.front()) != std::string::npos)
      bare.erase(0, 1);
    if (std::regex_match(bare, code)) continue;
    leaks.push_back(word);
  }
  return leaks;
}

}  // namespace

TEST_CASE("no maths markup leaks onto the pages: no ^, _ or < where maths was meant",
          "[workbook][math][workbook-editions]") {
  const Built& b = built();
  CHECK(markup_leaks(b.student_text) == std::vector<std::string>{});
  CHECK(markup_leaks(b.instructor_text) == std::vector<std::string>{});
  // the test sees what the issue saw in the function tables
  CHECK(markup_leaks("A_vdot_Q: ᴬV̇_Q = ᴬV̇_BORG + ᴬ_BR ᴮQ") ==
        std::vector<std::string>{"ᴬV̇_Q", "ᴬV̇_BORG", "ᴬ_BR"});
  CHECK(markup_leaks("^A_BR <sub>") == std::vector<std::string>{"^A_BR", "<sub>"});
  CHECK(markup_leaks("Tc⁻ for q̇ < 0") == std::vector<std::string>{});
  // the function table still names what the student implements
  CHECK(b.student_text.find("A_vdot_Q") != std::string::npos);
}

TEST_CASE("d/dt is set as a fraction, not inline", "[workbook][math][workbook-editions]") {
  const Built& b = built();
  CHECK(b.student_text.find("d/dt") == std::string::npos);
  CHECK(b.instructor_text.find("d/dt") == std::string::npos);
  // the derivative is there (the text layer has its parts)
  CHECK(squeeze(page_text(b.student_text, 3)).find("lim") != std::string::npos);
}

TEST_CASE("no text on the pages is smaller than 7 pt", "[workbook][math][workbook-editions]") {
  const Built& b = built();
  REQUIRE(b.summary["workbooks"].size() == 2);
  for (const auto& w : b.summary["workbooks"]) {
    INFO(w["path"].get<std::string>());
    REQUIRE(w.contains("smallest_text_pt"));
    const double smallest = w["smallest_text_pt"].get<double>();
    CHECK(smallest > 0);
    CHECK(smallest >= 7.0 - 1e-9);
  }
}

TEST_CASE("chapter 6 states the statics sign convention once, Q7.1 uses its holding torque",
          "[workbook][content][workbook-editions]") {
  const dynlab::examples::StaticsArm& arm = dynlab::examples::statics_arm();
  const Eigen::Vector2d hold = dynlab::examples::holding_torques(arm);
  for (const std::string* text : {&built().student_text, &built().instructor_text}) {
    const std::string t = squeeze(*text);
    std::size_t stated = 0;
    for (std::size_t at = t.find("Signconvention."); at != std::string::npos; at = t.find("Signconvention.", at + 1))
      ++stated;
    CHECK(stated == 1);
    CHECK(t.find("τhold=(" + g_(hold(0)) + "," + g_(hold(1)) + ")N·m") != std::string::npos);
  }
  const std::string answers = squeeze(built().instructor_text);
  CHECK(answers.find("mustsupplyτhold=" + g_(hold(0)) + "N·mjusttoholdthepart,Chapter6'ssignconvention") !=
        std::string::npos);
  CHECK(answers.find("mustexert") == std::string::npos);  // the old answer's sign
  CHECK(hold(0) > 0);
  CHECK(hold(0) == -arm.torques()(0));
}

TEST_CASE("Appendix A prints the Puma's parameters with the toolbox's digits",
          "[workbook][content][workbook-editions]") {
  // Each parameter of the model file, in its shortest form (6 significant digits), on the page:
  // d₃ = 0.15005, not 0.1500; Jm₁ = 0.0002 and Jm₄ = 3.3e−05, not 0.00003; the friction too.
  const dynlab::Robot puma = dynlab::load_robot("puma560").robot;
  const std::string t = built().student_text;
  const std::string appendix = t.substr(t.rfind("Model parameters and notation"));
  for (std::size_t i = 0; i < puma.links.size(); ++i) {
    const dynlab::Link& l = puma.links[i];
    for (double x : {l.dh.d, l.dh.a, l.dyn.m, l.dyn.I(0, 0), l.dyn.I(1, 1), l.dyn.I(2, 2), l.dyn.Jm, l.dyn.B,
                     l.dyn.Tc_pos, l.dyn.Tc_neg, l.dyn.G}) {
      std::string printed = g_(x);
      const std::size_t e = printed.find("e-");
      if (e != std::string::npos) printed.replace(e, 2, "e−");
      INFO("link " << i + 1 << ": " << printed);
      CHECK(appendix.find(printed) != std::string::npos);
    }
  }
  const std::string flat = squeeze(appendix);
  for (const dynlab::NamedConfiguration& c : puma.configurations) {
    INFO(c.name);
    CHECK(flat.find(c.name + "=(") != std::string::npos);
  }
  CHECK(flat.find("qs=(") != std::string::npos);
}

TEST_CASE("both editions write one unit style: N·m, kg·m² and rad/s²",
          "[workbook][content][units][workbook-editions]") {
  // pdftotext of the rendered pages: the old spellings are not on any page. (Subscripts lose
  // their level in the text layer, so l₁ cannot be told from l1 here; the lessons' test checks it.)
  const std::regex old_forms("\\bN m\\b|\\bNm\\b|rad/s\\^2|rad/s2\\b|\\bkg m");
  for (const std::string* text : {&built().student_text, &built().instructor_text}) {
    std::smatch m;
    const bool found = std::regex_search(*text, m, old_forms);
    INFO("\"" << (found ? m[0].str() : "") << "\"");
    CHECK_FALSE(found);
  }
}

TEST_CASE("the figures' text prints legibly: nothing under 7 pt, 3D captions at least 8 pt",
          "[workbook][figures][workbook-editions]") {
  // The sizes as printed: the engine's text and every placed figure's text, from the figures'
  // layout logs and the scale each is printed at (the 3D figures' captions scale with their
  // printed width; Fig. 3.1's boxes are 7 pt at its natural size and must not be shrunk).
  for (const auto& w : built().summary["workbooks"]) {
    INFO(w["path"].get<std::string>());
    REQUIRE(w.contains("smallest_render_text_pt"));
    const double render = w["smallest_render_text_pt"].get<double>();
    CHECK(render > 0);  // the 3D figures were placed and their text measured
    CHECK(render >= 8.0 - 1e-9);
    CHECK(w["smallest_text_pt"].get<double>() <= render + 1e-9);  // the figures count in it
  }
}

TEST_CASE("numbers print with a true minus sign (U+2212), in prose, tables and expected answers",
          "[workbook][minus][workbook-editions]") {
  // pdftotext of both editions: a hyphen-minus right before a digit, where a number starts
  // (after a space, a bracket, a comma, '=' ...), is a number printed with the wrong sign.
  const std::regex hyphen_number(R"((^|[\s(\[,;:=/|])-[0-9.])");
  for (const std::string* text : {&built().student_text, &built().instructor_text}) {
    std::smatch m;
    const bool found = std::regex_search(*text, m, hyphen_number);
    const std::string around =
        found ? text->substr(static_cast<std::size_t>(std::max<long>(0, m.position(0) - 30)), 70) : "";
    INFO("hyphen-minus number in: \"" << around << "\"");
    CHECK_FALSE(found);
    // The check can fail: the statics example's torques are negative.
    CHECK(squeeze(*text).find("τ=(−196,−98)") != std::string::npos);
  }
  // The instructor's expected answers: the grader's references, with the typeset sign.
  CHECK(squeeze(built().instructor_text).find("ExpectedCqd=(−0.0957,") != std::string::npos);
  // The regex itself flags what the issue saw.
  CHECK(std::regex_search(std::string("τ = (-196, -98) N·m"), hyphen_number));
  CHECK_FALSE(std::regex_search(std::string("τ = (−196, −98) N·m, build/bin/grade --assignment x"), hyphen_number));
}

TEST_CASE("a zero among four-decimal numbers prints with four decimals too",
          "[workbook][zeros][workbook-editions]") {
  // pdftotext of both editions: a bare "0" beside a four-decimal number in a row (G(qn), τ(qn),
  // C, W_b, the jtraj table) is the toolbox's exact-zero "0" among "0.0000"s: one rule, not two.
  const std::regex bare_zero(R"((\d\.\d{4}[ \t]+0([ \t\n]|$))|((^|[ \t\n(])0[ \t]+(−)?\d+\.\d{4}))");
  // Not the appendix's model tables: they print the toolbox's own digits (%g, issue 15), where
  // α = 1.5708 is only by chance four decimals beside a d of 0.
  for (const std::string* edition : {&built().student_text, &built().instructor_text}) {
    const std::size_t appendix = edition->find("Model parameters and notation");
    REQUIRE(appendix != std::string::npos);
    const std::string chapters = edition->substr(0, appendix);
    CHECK(chapters.size() > edition->size() / 2);  // the cut is the appendix, not the contents page
    const std::string* text = &chapters;
    std::smatch m;
    const bool found = std::regex_search(*text, m, bare_zero);
    const std::string around =
        found ? text->substr(static_cast<std::size_t>(std::max<long>(0, m.position(0) - 30)), 70) : "";
    INFO("a bare 0 in: \"" << around << "\"");
    CHECK_FALSE(found);
  }
  CHECK(dynlab::workbook::number(0.0) == "0.0000");
  CHECK(dynlab::workbook::number(-1e-9) == "0.0000");
  // The regex flags the old rows.
  CHECK(std::regex_search(std::string("0 31.6399 6.0351 0 0.0283 0"), bare_zero));
  CHECK_FALSE(std::regex_search(std::string("0.0000 31.6399 6.0351 0.0000 0.0283 0.0000"), bare_zero));
}

TEST_CASE("every figure as printed on its page: no overlapping labels, no label over data, nothing off it",
          "[workbook][figures][layout][workbook-editions]") {
  // The figures' own layout test checks each at its natural size; a page prints a figure at the
  // width it has (Fig. 3.1 was designed 520 pt wide for the 463 pt text block, and its labels
  // crowded its boxes there). This is the same geometry check on the layouts as printed.
  for (const auto& w : built().summary["workbooks"]) {
    INFO(w["path"].get<std::string>());
    REQUIRE(w.contains("figure_layout_problems"));
    std::string all;
    for (const auto& p : w["figure_layout_problems"]) all += "\n  " + p.get<std::string>();
    INFO("problems:" << all);
    CHECK(w["figure_layout_problems"].empty());
  }
}

TEST_CASE("Figure 1.1 is on the page of the equations it draws: page 3 is not a third empty",
          "[workbook][pages][workbook-editions]") {
  // The figure had floated to page 4, leaving about a third of page 3 blank under Eq. 1.3; it is
  // designed for the room it prints in now (a page's text is pdftotext -f N -l N).
  for (const fs::path& pdf : {built().student(), built().instructor()}) {
    INFO(pdf.string());
    int equation_page = 0, figure_page = 0;
    for (int p = 1; p <= 8 && (!equation_page || !figure_page); ++p) {
      const std::string text = shell_output("pdftotext -f " + std::to_string(p) + " -l " + std::to_string(p) + " " +
                                   pdf.string() + " -");
      if (!equation_page && text.find("(1.3)") != std::string::npos) equation_page = p;
      if (!figure_page && text.find("Figure 1.1") != std::string::npos &&
          text.find("A point on a rotating body") != std::string::npos)
        figure_page = p;
    }
    REQUIRE(equation_page > 0);
    CHECK(figure_page == equation_page);
  }
}

TEST_CASE("an equation with a relation sign prints whole: Eq. 7.1's 'q̇ < 0, none at rest'",
          "[workbook][math][workbook-editions]") {
  // A raw '<' in an equation's markup opened a tag: the maths path dropped the rest of the line,
  // and the page read "Tc⁻ for q̇" (the leak test passed, as nothing was printed).
  for (const std::string* text : {&built().student_text, &built().instructor_text}) {
    const std::string flat = squeeze(*text);
    CHECK(flat.find("<0,noneatrest") != std::string::npos);
  }
}

TEST_CASE("every table is numbered in the chapter it is printed in",
          "[workbook][pages][workbook-editions]") {
  // Chapter 8's table was typed "Table 7.1". Each page's running header names its chapter.
  const std::regex header(R"(Chapter ([0-9]+) ·)"), table(R"(Table ([0-9]+)\.[0-9]+)");
  for (const std::string* text : {&built().student_text, &built().instructor_text}) {
    std::istringstream pages(*text);
    std::string page;
    int tables = 0;
    while (std::getline(pages, page, '\f')) {
      std::smatch h;
      if (!std::regex_search(page, h, header)) continue;
      for (auto it = std::sregex_iterator(page.begin(), page.end(), table); it != std::sregex_iterator(); ++it) {
        INFO("page of chapter " << h[1] << ": " << (*it)[0]);
        CHECK((*it)[1].str() == h[1].str());
        ++tables;
      }
    }
    CHECK(tables >= 2);
  }
}

// --- Issue 18: the instructor edition knows every student's answers -------------------------

namespace {

namespace ex = dynlab::examples;

/// A course secret file and a roster, written into a folder of the test process's own; the
/// instructor editions written with them (each costs a workbook run) are the fixtures
/// workbook-roster (the roster's class answers) and workbook-student (--both --student: the first
/// roster student's own expected answers, beside that student's cases as make-cases --student
/// writes them, and the student edition of the same run, whose worked examples are that
/// student's), or, run alone, rendered once per test process.
struct Class {
  OwnFolder own{"workbook-class-test"};
  const fs::path& dir = own.dir;
  std::string secret;                                       ///< the key in dir/secret
  std::vector<std::pair<std::string, std::string>> roster;  ///< folder, ID
  Class() {
    std::ofstream(dir / "secret") << "a test course secret for the workbook's class answers\n";
    secret = ex::course_secret((dir / "secret").string()).key;
    // Long enough to run over several pages: two named students, then s1000 ... s1059.
    roster = {{"alice", "s1234567"}, {"bob", "s7654321"}};
    for (int i = 0; i < 60; ++i) roster.emplace_back("student-" + std::to_string(i), "s" + std::to_string(1000 + i));
    std::ofstream csv(dir / "roster.csv");
    csv << "folder,student_id\n# the test's class\n";
    for (const auto& [folder, id] : roster) csv << folder << "," << id << "\n";
  }
  std::string with_secret() const { return " --course-secret " + (dir / "secret").string(); }

  struct Edition {
    int rc = -1;
    fs::path pdf;            ///< the edition
    std::string text;        ///< pdftotext -layout
    nlohmann::json summary;  ///< --json (the roster edition)
    int cases_rc = -1;       ///< make-cases --student (the student edition)
    fs::path cases;          ///< where make-cases wrote them
    std::string student_text;  ///< --student: the student edition's text (pdftotext -layout)
  };
  /// workbook --edition instructor --roster.
  const Edition& roster_edition() const {
    static const Edition e = edition("workbook-roster", render_roster_edition);
    return e;
  }
  /// workbook --both --student s1234567 (the instructor edition is `pdf`, the student edition's
  /// text `student_text`), and make-cases --student s1234567 into cases/.
  const Edition& student_edition() const {
    static const Edition e = edition("workbook-student", render_student_edition);
    return e;
  }

  /// The fixtures' setups: the edition rendered into the fixture's folder.
  void set_up_roster_edition() const { set_up("workbook-roster", render_roster_edition); }
  void set_up_student_edition() const { set_up("workbook-student", render_student_edition); }

 private:
  using Render = void (*)(const fs::path& out);
  void set_up(const std::string& fixture, Render render) const {
    const fs::path out = dynlab::test::fresh_fixture_folder(fixture);
    render_with_inputs(out, render);
    const Edition e = read_edition(out);
    REQUIRE(e.rc == 0);
    if (fs::exists(e.cases)) REQUIRE(e.cases_rc == 0);
  }
  /// The class's inputs copied into `out`, then the edition rendered there with them.
  void render_with_inputs(const fs::path& out, Render render) const {
    for (const char* input : {"secret", "roster.csv"}) fs::copy_file(dir / input, out / input);
    render(out);
  }
  /// The fixture's edition (its setup rendered it with this class's inputs), or our own.
  Edition edition(const std::string& fixture, Render render) const {
    fs::path out = dynlab::test::fixture_folder(fixture);
    if (out.empty()) {
      out = dir / fixture;
      fs::create_directories(out);
      render_with_inputs(out, render);
    }
    for (const char* input : {"secret", "roster.csv"}) {
      INFO(out.string() << ": the fixture's setup renders with the class's " << input);
      REQUIRE(dynlab::test::file_bytes(out / input) == dynlab::test::file_bytes(dir / input));
    }
    return read_edition(out);
  }
  static void render_roster_edition(const fs::path& out) {
    int rc = -1;
    const std::string json = shell_output(binary + " --json --edition instructor --roster " +
                                     (out / "roster.csv").string() + " --course-secret " + (out / "secret").string() +
                                     " --out " + (out / "edition.pdf").string(),
                                 &rc);
    finish(out, rc, -1, json);
  }
  static void render_student_edition(const fs::path& out) {
    int rc = -1, cases_rc = -1;
    const std::string secret = " --course-secret " + (out / "secret").string();
    // Both editions in one run: they share its figures (workbook::Figures), drawn once.
    shell_output(binary + " --quiet --both " + out.string() +
                     " --student s1234567" + secret,
                 &rc);
    if (rc == 0) fs::rename(out / "workbook-instructor.pdf", out / "edition.pdf");
    dynlab::test::write_file_atomically(
        out / "student-edition.txt",
        shell_output("pdftotext -layout " + (out / "workbook-student.pdf").string() + " -"));
    shell_output(std::string(DYNLAB_BINARY_DIR) + "/bin/make-cases --student s1234567" + secret + " --out " +
            (out / "cases").string() + " > /dev/null",
        &cases_rc);
    finish(out, rc, cases_rc, "");
  }
  /// The exit codes, the --json summary and the edition's text, beside the edition.
  static void finish(const fs::path& out, int rc, int cases_rc, const std::string& json) {
    dynlab::test::write_file_atomically(out / "edition.txt", shell_output("pdftotext -layout " + (out / "edition.pdf").string() + " -"));
    if (!json.empty()) dynlab::test::write_file_atomically(out / "summary.json", json);
    dynlab::test::write_file_atomically(out / "exit-codes", std::to_string(rc) + " " + std::to_string(cases_rc) + "\n");
  }
  static Edition read_edition(const fs::path& out) {
    Edition r;
    r.pdf = out / "edition.pdf";
    r.cases = out / "cases";
    std::istringstream(dynlab::test::file_bytes(out / "exit-codes")) >> r.rc >> r.cases_rc;
    r.text = dynlab::test::file_bytes(out / "edition.txt");
    r.student_text = dynlab::test::file_bytes(out / "student-edition.txt");
    if (r.rc == 0 && fs::exists(out / "summary.json"))
      r.summary = nlohmann::json::parse(dynlab::test::file_bytes(out / "summary.json"));
    return r;
  }
};

const Class& a_class() {
  static const Class c;
  return c;
}

void close_to(double actual, double expected) {
  CHECK(std::abs(actual - expected) <= 1e-12 + 1e-12 * std::abs(expected));
}

/// lib's answers for one student, computed here from the student's set (not by the workbook).
std::vector<std::vector<double>> lib_answers(const ex::Examples& e) {
  std::vector<std::vector<double>> out(5);
  const Eigen::Vector3d Q = e.rotating_body.point.position;
  const Eigen::Vector3d a = dynlab::point_acceleration(e.rotating_body.body, e.rotating_body.point).total;
  out[0] = {Q.x(), Q.y(), Q.z(), e.rotating_body.rpy.z() * 180 / M_PI, a.x(), a.y(), a.z()};
  const dynlab::MassProperties box = dynlab::solid_box(e.box.mass, e.box.size.x(), e.box.size.y(), e.box.size.z());
  out[1] = {e.box.mass, e.box.size.x(), e.box.size.y(), e.box.size.z(), box.I_com(0, 0), box.I_com(1, 1), box.I_com(2, 2)};
  const ex::NewtonEulerArm& arm = e.newton_euler_arm;
  const dynlab::VecX tau = dynlab::rne(dynlab::Model(arm.robot()), arm.q, arm.qd, arm.qdd);
  out[2] = {arm.q(0) * 180 / M_PI, arm.q(1) * 180 / M_PI, arm.q(2) * 180 / M_PI, tau(0), tau(1), tau(2)};
  const Eigen::Vector2d t = dynlab::planar_2r_statics(e.statics_arm.l1, e.statics_arm.l2, e.statics_arm.theta(0),
                                                      e.statics_arm.theta(1),
                                                      Eigen::Vector2d(0, -e.statics_arm.load_mass * e.statics_arm.g));
  out[3] = {e.statics_arm.l1, e.statics_arm.l2, e.statics_arm.load_mass, e.statics_arm.theta(0) * 180 / M_PI,
            e.statics_arm.theta(1) * 180 / M_PI, t(0), t(1)};
  // The payload: the joints whose gravity torque the lecture's loaded arm needs at qn (2, 3, 5).
  auto loaded_G = [](const ex::ToolboxSession& s) {
    const dynlab::Model puma(dynlab::load_robot("puma560").robot);
    const dynlab::Model loaded(dynlab::with_payload(puma.robot(), s.payload_mass, s.payload_offset));
    return dynlab::gravload(loaded, *puma.robot().configuration("qn"));
  };
  const dynlab::VecX lecture = loaded_G(ex::lecture_examples().toolbox_session), G = loaded_G(e.toolbox_session);
  out[4] = {e.toolbox_session.payload_mass, e.toolbox_session.payload_offset.z()};
  for (int j = 0; j < 6; ++j)
    if (std::abs(lecture(j)) > 1e-9) out[4].push_back(G(j));
  CHECK(out[4].size() == 5);
  return out;
}

}  // namespace

TEST_CASE("class answers: each student's row is lib's answer for their own numbers, and two students differ",
          "[workbook][roster]") {
  const Class& c = a_class();
  std::vector<dynlab::workbook::RosterStudent> two{{"alice", "s1234567"}, {"bob", "s7654321"}};
  const auto tables = dynlab::workbook::class_answers(two, c.secret);
  REQUIRE(tables.size() == 5);
  const std::vector<std::string> order{"rigid-body-acceleration", "inertia-tensors", "newton-euler", "statics",
                                       "toolbox-dynamics"};
  for (std::size_t s = 0; s < two.size(); ++s) {
    const std::vector<std::vector<double>> expected = lib_answers(ex::student_examples(c.secret, two[s].id));
    for (std::size_t t = 0; t < tables.size(); ++t) {
      INFO(two[s].id << ", table of " << tables[t].assignment);
      CHECK(tables[t].assignment == order[t]);
      REQUIRE(tables[t].rows.size() == 2);
      const auto& row = tables[t].rows[s];
      CHECK(row.folder == two[s].folder);
      CHECK(row.id == two[s].id);
      REQUIRE(row.values.size() == expected[t].size());
      for (std::size_t k = 0; k < expected[t].size(); ++k) close_to(row.values[k], expected[t][k]);
    }
  }
  // The two students' answers differ in every table (their numbers are their own) ...
  for (const auto& t : tables) {
    INFO(t.assignment);
    CHECK(dynlab::workbook::class_answer_cells(t, t.rows[0]) != dynlab::workbook::class_answer_cells(t, t.rows[1]));
  }
  // ... and neither is the lecture's.
  const std::vector<std::vector<double>> lecture = lib_answers(ex::lecture_examples());
  CHECK(tables[3].rows[0].values != lecture[3]);
}

TEST_CASE("workbook --roster: the class answers appendix prints every student's row, over pages that fit",
          "[workbook][roster][workbook-roster]") {
  const Class& c = a_class();
  const Class::Edition& e = c.roster_edition();
  REQUIRE(e.rc == 0);
  const std::string flat = squeeze(e.text);
  std::vector<dynlab::workbook::RosterStudent> roster;
  for (const auto& [folder, id] : c.roster) roster.push_back({folder, id});
  const auto tables = dynlab::workbook::class_answers(roster, c.secret);
  int rows = 0;
  for (const auto& t : tables)
    for (const auto& r : t.rows) {
      std::string cells;
      for (const std::string& cell : dynlab::workbook::class_answer_cells(t, r)) cells += cell;
      INFO(t.assignment << ": " << cells);
      CHECK(flat.find(squeeze(cells)) != std::string::npos);  // the row, on one line, in order
      ++rows;
    }
  CHECK(rows == 5 * 62);
  CHECK(flat.find("AppendixB:classanswers") != std::string::npos);  // in the contents
  // The appendix runs over several pages, each with its running header and the table's header.
  std::istringstream pages(e.text);
  std::string page;
  int class_pages = 0, headed = 0;
  while (std::getline(pages, page, '\f'))
    if (first_line(page).rfind("Appendix B · Class answers", 0) == 0) {
      ++class_pages;
      headed += squeeze(page).find("FolderID") != std::string::npos;
    }
  CHECK(class_pages >= 4);
  CHECK(headed == class_pages);
  // Every word inside the margins; the figures' layout problems still none.
  const std::string html = shell_output("pdftotext -bbox -f 2 " + e.pdf.string() + " -");
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="[0-9.]+" xMax="([0-9.]+)" yMax="[0-9.]+">([^<]*)</word>)re");
  std::vector<std::string> outside;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), word); it != std::sregex_iterator(); ++it)
    if (std::stod((*it)[1].str()) < 66 - 2 || std::stod((*it)[2].str()) > 595.276 - 66 + 2)
      outside.push_back((*it)[3].str());
  if (outside.size() > 10) outside.resize(10);
  CHECK(outside == std::vector<std::string>{});
  CHECK(e.summary.at("workbooks").at(0).at("figure_layout_problems").empty());
}

TEST_CASE("the lecture's editions are unchanged by the roster: the same pages, then the appendix",
          "[workbook][roster][workbook-editions][workbook-roster]") {
  // Without --roster and --student (built()), no class answers and the lecture's expected answers;
  // with a roster, every page but the contents is the same text until the new appendix.
  const Class& c = a_class();
  const Class::Edition& e = c.roster_edition();
  REQUIRE(e.rc == 0);
  CHECK(built().instructor_text.find("Class answers") == std::string::npos);
  CHECK(built().student_text.find("Class answers") == std::string::npos);
  CHECK(squeeze(built().instructor_text).find("editionforstudent") == std::string::npos);
  std::vector<std::string> lecture, with_roster;
  for (auto [text, out] : {std::pair{&built().instructor_text, &lecture}, std::pair{&e.text, &with_roster}}) {
    std::istringstream in(*text);
    std::string page;
    while (std::getline(in, page, '\f')) out->push_back(page);
  }
  REQUIRE(with_roster.size() > lecture.size());
  for (std::size_t p = 0; p < lecture.size(); ++p) {
    INFO("page " << p + 1);
    if (p != 1) CHECK(with_roster[p] == lecture[p]);  // page 2 is the contents
  }
  // A roster on the student edition is refused: it has no answers.
  int rc = -1;
  shell_output(binary + " --roster " + (c.dir / "roster.csv").string() + " --out " + (c.dir / "x.pdf").string() + " 2>&1", &rc);
  CHECK(rc == 2);
}

TEST_CASE("workbook --roster names a bad row by file:line:column and exits 2", "[workbook][roster]") {
  const Class& c = a_class();
  const fs::path bad = c.dir / "bad.csv";
  std::ofstream(bad) << "folder,student_id\nalice,s1234567\nbob,../s7\n";
  int rc = -1;
  const std::string out = shell_output(binary + " --edition instructor --roster " + bad.string() + " --course-secret " +
                                  (c.dir / "secret").string() + " --out " + (c.dir / "bad.pdf").string() + " 2>&1",
                              &rc);
  CHECK(rc == 2);
  CHECK(out.find(bad.string() + ":3:5: error:") != std::string::npos);
  CHECK(std::count(out.begin(), out.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(c.dir / "bad.pdf"));
  std::ofstream(bad) << "folder,student_id\n";
  shell_output(binary + " --edition instructor --roster " + bad.string() + " --out " + (c.dir / "bad.pdf").string() + " 2>&1",
      &rc);
  CHECK(rc == 2);  // no students
}

namespace {
/// A case value printed as the workbook prints it: a number, "(a, b)" or "[a b; c d]".
std::string printed(const nlohmann::json& v) {
  if (v.is_number()) return dynlab::workbook::number(v.get<double>());
  std::string out;
  const bool matrix = !v.empty() && v[0].is_array();
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!matrix) {
      out += (i ? ", " : "") + dynlab::workbook::number(v[i].get<double>());
      continue;
    }
    out += i ? "; " : "";
    for (std::size_t j = 0; j < v[i].size(); ++j) out += (j ? " " : "") + dynlab::workbook::number(v[i][j].get<double>());
  }
  return matrix ? "[" + out + "]" : "(" + out + ")";
}
}  // namespace

TEST_CASE("workbook --student: the instructor edition's expected answers are that student's generated cases",
          "[workbook][roster][workbook-student]") {
  const Class& c = a_class();
  const Class::Edition& e = c.student_edition();
  REQUIRE(e.rc == 0);
  REQUIRE(e.cases_rc == 0);
  const std::string flat = squeeze(e.text);
  int outputs = 0;
  std::map<std::string, int> differ;  ///< per assignment, the outputs that are not the lecture's
  for (const dynlab::grader::Assignment& a : dynlab::grader::assignments()) {
    const fs::path file = e.cases / a.name / "visible.xml";
    if (a.functions.empty() || !fs::exists(file)) continue;
    const dynlab::grader::CaseSet set = dynlab::grader::read_cases(file.string());
    const dynlab::grader::CaseSet stored = dynlab::grader::read_cases(
        std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/" + a.name + "/visible.xml");
    auto first_of = [](const dynlab::grader::CaseSet& cases, const std::string& function) {
      const auto at = std::find_if(cases.cases.begin(), cases.cases.end(),
                                   [&](const dynlab::grader::Case& k) { return k.function == function; });
      REQUIRE(at != cases.cases.end());
      return *at;
    };
    for (const dynlab::grader::FunctionSpec& f : a.functions) {
      const dynlab::grader::Case first = first_of(set, f.name), lecture = first_of(stored, f.name);
      for (const dynlab::grader::OutputSpec& o : f.outputs) {
        INFO(a.name << ": " << f.name << " (case " << first.id << "), output " << o.name);
        const std::string shown = printed(first.expected.at(o.name));
        CHECK(flat.find(squeeze("Expected " + o.name + " = " + shown)) != std::string::npos);
        differ[a.name] += shown != printed(lecture.expected.at(o.name));
        ++outputs;
      }
    }
  }
  CHECK(outputs >= 18);
  // Where the first case is a varied worked example, the student's own numbers, not the lecture's
  // stored ones (the Puma's cases at qn are the same for everyone).
  for (const char* varied : {"statics", "rigid-body-acceleration", "inertia-tensors", "toolbox-dynamics"}) {
    INFO(varied);
    CHECK(differ[varied] >= 1);
  }
  CHECK(flat.find(squeeze("student s1234567's own, as make-cases --student s1234567")) != std::string::npos);
  CHECK(flat.find(squeeze("Instructor edition for student s1234567")) != std::string::npos);  // the cover
}

// --- The suite's fixtures: each render made once per ctest run (cmake/DynlabTestFixtures.cmake;
// registered in workbook/CMakeLists.txt). Hidden: ctest runs each before the tests tagged with its
// fixture's name, which read its folder.

TEST_CASE("setup: the lecture's two editions, rendered once for the suite", "[.][setup]") {
  render_editions(dynlab::test::fresh_fixture_folder("workbook-editions"));
}

TEST_CASE("setup: the class's roster edition, rendered once for the suite", "[.][setup]") {
  a_class().set_up_roster_edition();
}

TEST_CASE("setup: student s1234567's two editions and cases, made once for the suite", "[.][setup]") {
  a_class().set_up_student_edition();
}

dynlab::workbook_test::StudentEdition dynlab::workbook_test::student_edition_of_s1234567() {
  const Class::Edition& e = a_class().student_edition();
  return {e.rc, e.student_text, a_class().secret};
}
