// One number formatter: no source of the rooms or of lib formats a floating-point number by
// itself (printf's "%.4f"/"%g", fmt's "{:.4f}"/"{:g}", std::fixed, setprecision) outside
// dynlab/util/number_format. The exceptions are listed below, each with its reason; a listed
// exception that matches nothing any more is stale and fails too, so the list only shrinks.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

struct Allowed {
  std::string path;  ///< a file, or a folder (ending in '/') of the source tree
  std::string line;  ///< text the line contains; empty: any line of the path
  std::string reason;
};

// Keep each reason true: when a file is switched to format_number, remove its entry.
const std::vector<Allowed> allowed = {
    {"lib/src/util/number_format.cpp", "", "the one formatter itself"},
    {"figures/plot2d/", "",
     "plot typography: axis ticks pick their decimals from the tick step and share a power of ten, and "
     "charts take a validated printf label format (plot2d::format_number, with the same zero rule); "
     "a plotting concern, not a second display policy for quantities"},
    {"figures/generator/src/registry.cpp", "%g",
     "the figures' shorthand for a style (num(x, \"%g\")), translated to NumberStyle in registry.cpp"},
    {"figures/generator/src/common.hpp", "",
     "declares num(), whose format is the figures' shorthand translated to NumberStyle (registry.cpp)"},
    {"figures/generator/src/fig_", "",
     "figure labels call num(x, \"%.2f\") with the shorthand that registry.cpp translates to NumberStyle"},
    {"autograder/grader/src/report.cpp", "value_format = \"%.1f\"", "a plot2d bar chart's label format"},
    {"autograder/grader/src/class_report.cpp", "value_format = \"%.0f\"", "a plot2d bar chart's label format"},
    {"ethics/src/summary.cpp", "value_format = \"%.0f\"", "a plot2d bar chart's label format"},
    {"ethics/src/arm_figure.cpp", "format_number(", "a figure label through plot2d::format_number"},
    {"lib/src/model/diagnostics.cpp", "", "diagnostics quote the offending number as typed (%g)"},
    {"lib/src/dynamics/inertia_tensor.cpp", "", "error messages name the failing value (%g)"},
    {"bench/", "", "the benchmark's own timing table, not courseware output"},
    {"lib/src/examples/variant_check.cpp", "cond(M) = {:.4g}", "error messages name the failing value (%g)"},
    {"lib/src/examples/student_variant.cpp", "strtod(fmt::format(\"{:.9g}\"",
     "a variant's grid value rounded to 9 digits so it reads as its decimal; not printed"},
};

// fmt: {:.4f} {:>10.4f} {:g} {:.{}f} {:+.4f}; printf: %.4f %g %8.2e %.*f; iostream manipulators.
const std::regex fmt_float(R"(\{[0-9]*:[^{}"]*(\{\})?[^{}"]*[fFeEgG]\})");
const std::regex printf_float(R"((^|[^%])%[-+ #0]*[0-9]*(\.([0-9]+|\*))?[fFeEgG]($|[^A-Za-z]))");
const std::regex stream_float(R"(std::fixed|std::scientific|setprecision\s*\()");

/// The line without a // comment (a "//" inside a string literal is kept).
std::string code_of(const std::string& line) {
  bool in_string = false;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (line[i] == '\\' && in_string) {
      ++i;
      continue;
    }
    if (line[i] == '"') in_string = !in_string;
    if (!in_string && line[i] == '/' && line[i + 1] == '/') return line.substr(0, i);
  }
  return line;
}

bool formats_a_number(const std::string& code) {
  return std::regex_search(code, fmt_float) || std::regex_search(code, printf_float) ||
         std::regex_search(code, stream_float);
}

bool within(const std::string& relative, const std::string& path) {
  return relative.compare(0, path.size(), path) == 0;
}

struct Hit {
  std::string where, text;
};

std::vector<Hit> unlisted_hits(std::set<std::size_t>& used) {
  const fs::path root = DYNLAB_SOURCE_DIR;
  std::vector<Hit> out;
  for (const char* top : {"lib", "tools", "lessons", "figures", "workbook", "autograder", "ethics", "exercises",
                          "solutions", "bench"}) {
    if (!fs::exists(root / top)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      const std::string relative = fs::relative(entry.path(), root).generic_string();
      if (relative.find("/tests/") != std::string::npos) continue;  // tests build their expectations
      std::ifstream in(entry.path());
      std::string line;
      for (int number = 1; std::getline(in, line); ++number) {
        if (!formats_a_number(code_of(line))) continue;
        bool listed = false;
        for (std::size_t k = 0; k < allowed.size(); ++k)
          if (within(relative, allowed[k].path) &&
              (allowed[k].line.empty() || line.find(allowed[k].line) != std::string::npos)) {
            used.insert(k);
            listed = true;
          }
        if (!listed) out.push_back({relative + ":" + std::to_string(number), line});
      }
    }
  }
  return out;
}

}  // namespace

TEST_CASE("the patterns find the ways of formatting a number by hand", "[number_format][one_formatter]") {
  for (const char* line : {R"(fmt::format("{:.4f}", x))", R"(fmt::format("{:>10.4f}", x))", R"(fmt::format("{:g}", x))",
                           R"(fmt::format("{:.{}f}", x, d))", R"(std::snprintf(b, n, "%.4f", x))",
                           R"(std::snprintf(b, n, "%g", x))", R"(printf("%8.2e\n", x))", "out << std::fixed << x",
                           "out << std::setprecision(4)"}) {
    INFO(line);
    CHECK(formats_a_number(code_of(line)));
  }
  for (const char* line : {R"(fmt::format("{}: {}", a, b))", R"(fmt::format("{:>10}", text))",
                           R"(fmt::format("{:3d}", i))", R"(format_number(x, NumberStyle::decimals(2)))",
                           R"(x = 1; // was fmt::format("{:.4f}", x))", R"("100%")", R"("%%f")"}) {
    INFO(line);
    CHECK_FALSE(formats_a_number(code_of(line)));
  }
}

TEST_CASE("no second number formatter: every hand-made number format is a listed exception",
          "[number_format][one_formatter]") {
  std::set<std::size_t> used;
  const std::vector<Hit> hits = unlisted_hits(used);
  for (const Hit& h : hits) {
    INFO(h.where << ": " << h.text);
    FAIL_CHECK("format the number with dynlab::format_number (dynlab/util/number_format.hpp), or list the "
                   "line with its reason in one_number_formatter_test.cpp");
  }
  for (std::size_t k = 0; k < allowed.size(); ++k) {
    INFO(allowed[k].path << " \"" << allowed[k].line << "\": " << allowed[k].reason);
    CHECK(used.count(k) == 1);  // an exception that matches nothing is stale: remove it
  }
}
