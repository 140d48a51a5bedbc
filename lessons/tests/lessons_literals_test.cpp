// No number typed into a lesson's prose (issue 14, "Done when"): every string literal of the
// lessons' sources is scanned for numerals, and each one must be bound to a computed value (a
// {} field of fmt::format) or fall under one of the rules or the explicit exceptions below, each
// with its reason. A second test runs the lessons with other options and checks that the numbers
// of their prose follow.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

#include "dynlab/model/robot_file.hpp"
#include "lesson_runs.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

/// A literal that contains a numeral on purpose: where, what, and why it is not a computed value.
struct Exception {
  const char* file;      ///< the source's name, e.g. "newton_euler.cpp"
  const char* fragment;  ///< a piece of the literal that identifies it
  const char* reason;
};

const Exception exceptions[] = {
    {"lagrange.cpp", "Dormand-Prince 5(4)", "the integrator's name: order 5 with an order-4 error estimate"},
    {"lagrange.cpp", "\"1,0.5\"", "the --qd option's default in Args; prose prints it through {} fields"},
    {"lagrange.cpp", "\"0.5,-1\"", "the --qdd option's default in Args; prose prints it through {} fields"},
    {"newton_euler.cpp", "The lecture's Q = p560.rne(qn, qz, qz):",
     "the lecture's printout quoted as printed, beside the lesson's own computed τ (Puma, qn, at rest only)"},
};

/// Rules that make a numeral not a value (applied to each literal before the numerals are read):
///  - a {} field: fmt::format binds it to a computed value;
///  - an equation number "(7)" or "(7.45)": a reference into the lecture or the lesson's list;
///  - "Lesson 2", "Step 3": ordinals of the text itself;
///  - "--option 0,0,0.2": a suggested input the reader types, whose effect is said in words;
///  - a numeral attached to a letter or a symbol ("m1", "puma560", "2z²", "6×n", "θ̇₁"): part of a
///    name, a subscript, a matrix shape or a coefficient written into a formula;
///  - a numeral beside "/" ("m(b² + c²)/12", "2/5", "1/N²"): a constant of a closed formula;
///  - 0, 1 and 2 standing alone: identities and coefficients of the lecture's formulas ("= 0",
///    "[1 0 … 0]", "2 ᴬΩ_B × ᴮV_Q").
std::string without_rules(std::string text) {
  static const std::regex field(R"(\{[^{}]*\})");
  static const std::regex equation_number(R"(\(\d+(\.\d+)?\))");
  static const std::regex ordinal(R"(\b(lesson|step)s? \d+)", std::regex::icase);
  static const std::regex suggested_input(R"(--[a-z0-9-]+[ =][-0-9.,e]+)");
  for (const std::regex* r : {&field, &equation_number, &ordinal, &suggested_input})
    text = std::regex_replace(text, *r, " ");
  return text;
}

bool letter_or_symbol(unsigned char c) { return std::isalpha(c) || c == '_' || c >= 0x80; }

/// The character beside position i, skipping spaces, in direction step (+1 or -1); ' ' at an end.
char neighbour(const std::string& s, long i, int step) {
  for (long k = i; k >= 0 && k < static_cast<long>(s.size()); k += step)
    if (s[static_cast<std::size_t>(k)] != ' ') return s[static_cast<std::size_t>(k)];
  return ' ';
}

/// The numerals of a literal that no rule explains.
std::vector<std::string> bare_numerals(const std::string& literal) {
  const std::string s = without_rules(literal);
  static const std::regex numeral(R"(\d+(\.\d+)?(e[-+]?\d+)?)");
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), numeral); it != std::sregex_iterator(); ++it) {
    const long begin = it->position(), end = begin + it->length();
    const auto before = static_cast<unsigned char>(begin > 0 ? s[static_cast<std::size_t>(begin - 1)] : ' ');
    const auto after = static_cast<unsigned char>(end < static_cast<long>(s.size()) ? s[static_cast<std::size_t>(end)] : ' ');
    if (letter_or_symbol(before) || letter_or_symbol(after)) continue;
    if (neighbour(s, begin - 1, -1) == '/' || neighbour(s, end, +1) == '/') continue;
    const std::string n = it->str();
    if (n == "0" || n == "1" || n == "2") continue;
    out.push_back(n);
  }
  return out;
}

struct Literal {
  int line = 0;
  std::string text;
};

/// The string literals of C++ source, outside comments and character literals.
std::vector<Literal> string_literals(const std::string& src) {
  std::vector<Literal> out;
  int line = 1;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const char c = src[i];
    if (c == '\n') ++line;
    if (src.compare(i, 2, "//") == 0) {
      i = std::min(src.find('\n', i), src.size()) - 1;
    } else if (src.compare(i, 2, "/*") == 0) {
      const std::size_t end = src.find("*/", i);
      line += static_cast<int>(std::count(src.begin() + static_cast<long>(i), src.begin() + static_cast<long>(end), '\n'));
      i = end + 1;
    } else if (c == '\'' || c == '"') {
      std::string text;
      std::size_t j = i + 1;
      for (; j < src.size() && src[j] != c; ++j) {
        if (src[j] == '\\') text += src[j++];
        text += src[j];
      }
      if (c == '"') out.push_back({line, text});
      i = j;
    }
  }
  return out;
}

std::vector<fs::path> lesson_sources() {
  const fs::path lessons = fs::path(DYNLAB_SOURCE_DIR) / "lessons";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(lessons))
    if (entry.path().extension() == ".cpp") files.push_back(entry.path());
  files.push_back(lessons / "common" / "commentary.cpp");  // the sentences derived from results
  std::sort(files.begin(), files.end());
  return files;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const Exception* exception_for(const std::string& file, const std::string& literal) {
  for (const Exception& e : exceptions)
    if (file == e.file && ("\"" + literal + "\"").find(e.fragment) != std::string::npos) return &e;
  return nullptr;
}

}  // namespace

TEST_CASE("the scanner finds a typed number and passes the rules' cases", "[lessons][literals]") {
  CHECK(bare_numerals("the axis at the end of a 0.4 m link") == std::vector<std::string>{"0.4"});
  CHECK(bare_numerals("(12 triangles)") == std::vector<std::string>{"12"});
  CHECK(bare_numerals("ending in the lecture's 31.6399 N·m") == std::vector<std::string>{"31.6399"});
  for (const char* fine : {"{:.4f} N", "(7.45)", "Lesson 5 — Step 3", "--about 0,0,0.2 puts", "m1 lc2 puma560",
                           "Ixx = m(b² + c²)/12", "Ixy = m a b / 4", "J is 6×n", "θ₁ = θ₂ = 0", "2 ᴬΩ_B"})
    CHECK(bare_numerals(fine).empty());
  const std::vector<Literal> lits = string_literals("a(\"x 3\"); // \"y 4\"\nb('\"', \"z 5\");");
  REQUIRE(lits.size() == 2);
  CHECK(lits[1].line == 2);
  CHECK(lits[1].text == "z 5");
}

TEST_CASE("no lesson sentence holds a number that is not bound to a computed value", "[lessons][literals]") {
  const std::vector<fs::path> files = lesson_sources();
  REQUIRE(files.size() >= 7);  // six lessons and the commentary
  std::vector<const Exception*> used;
  std::string report;
  for (const fs::path& path : files) {
    const std::string name = path.filename().string();
    for (const Literal& lit : string_literals(read(path))) {
      const std::vector<std::string> bare = bare_numerals(lit.text);
      if (bare.empty()) continue;
      if (const Exception* e = exception_for(name, lit.text)) {
        used.push_back(e);
        continue;
      }
      report += name + ":" + std::to_string(lit.line) + ": " + bare.front() + " in \"" + lit.text + "\"\n";
    }
  }
  INFO("numbers typed into prose (bind them to the computed value, or add an exception with its reason):\n"
       << report);
  CHECK(report.empty());
  // Every exception still matches something: a stale one would hide the next typed number.
  for (const Exception& e : exceptions) {
    INFO(e.file << ": " << e.fragment);
    CHECK(std::find(used.begin(), used.end(), &e) != used.end());
  }
}

TEST_CASE("the numbers of the lessons' prose follow their options", "[lessons][literals]") {
  using dynlab::test::text_of;
  // A number bound to the state changes with the option that changes the state.
  CHECK_THAT(text_of("lesson-inertia-tensors", "--height 0.6"),
             Catch::Contains("end of a 0.6 m link") && !Catch::Contains("end of a 0.4 m link"));
  CHECK_THAT(text_of("lesson-inertia-tensors", "--solid cylinder"), !Catch::Contains("triangles)"));
  CHECK_THAT(text_of("lesson-inertia-tensors"), Catch::Contains("(12 triangles)"));  // box_mesh's count
  CHECK_THAT(text_of("lesson-equations-of-motion", "--payload-effect 1,0,0,0.3"),
             Catch::Contains("--payload-effect 2,0,0,0.6 doubles"));
  // The help's numbers are computed: the default run's τ, which is the lecture's.
  CHECK_THAT(text_of("lesson-newton-euler", "--help"),
             Catch::Contains("puma560 at qn at rest") && Catch::Contains("τ₂ = 31.6399") &&
                 Catch::Contains("τ₃ = 6.0351"));
}

TEST_CASE("no room types a robot's display name: lessons, figures and workbook print the model's title",
          "[lessons][literals][title]") {
  // The display names of the shipped models ("Puma 560"), from their files' title attributes.
  std::vector<std::string> titles;
  for (const std::string& name : dynlab::shipped_models()) {
    const dynlab::Robot robot = dynlab::load_robot(name).robot;
    if (!robot.title.empty()) titles.push_back(robot.title);
  }
  REQUIRE_FALSE(titles.empty());
  const fs::path root(DYNLAB_SOURCE_DIR);
  std::vector<fs::path> files = lesson_sources();
  for (const char* dir : {"figures/generator/src", "workbook/src", "workbook/src/chapters"})
    for (const auto& entry : fs::directory_iterator(root / dir))
      if (entry.path().extension() == ".cpp" || entry.path().extension() == ".hpp") files.push_back(entry.path());
  REQUIRE(files.size() >= 30);
  std::string report;
  for (const fs::path& path : files)
    for (const Literal& lit : string_literals(read(path)))
      for (const std::string& title : titles)
        if (lit.text.find(title) != std::string::npos)
          report += path.lexically_relative(root).string() + ":" + std::to_string(lit.line) + ": \"" + lit.text + "\"\n";
  INFO("a robot's name typed into a room (print the model's display_name() instead):\n" << report);
  CHECK(report.empty());
  // The scanner sees a typed name.
  CHECK(string_literals("f(\"the " + titles.front() + " at qn\");").front().text.find(titles.front()) != std::string::npos);
}
