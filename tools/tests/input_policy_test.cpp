// The calculator's one input policy (issue 16): a non-finite result, an unbounded count, an
// empty or conflicting option and an unreadable number are each refused with one line and exit 2.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdio>
#include <string>

#include "dynlab/cli/cli.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "run_support.hpp"

using dynlab::test::run;

namespace {

/// Lines of text (a final line without '\n' counts).
int line_count(const std::string& text) {
  int lines = 0;
  for (const char c : text) lines += c == '\n';
  return lines + (!text.empty() && text.back() != '\n');
}

/// dynlab with the arguments is refused: exit 2, nothing on stdout, one error line naming `named`.
/// The Puma's data warning is printed only with show or --verbose, so the error is the only line.
void check_refused(const std::string& args, const std::string& named) {
  INFO("dynlab " << args);
  const auto r = run("dynlab", args);
  INFO("stderr: " << r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(line_count(r.err) == 1);
  CHECK_THAT(r.err, Catch::Contains("error:") && Catch::Contains(named));
}

std::string temp_file(const std::string& name, const std::string& contents) {
  const std::string path = "/tmp/dynlab-input-policy-" + name;
  std::FILE* f = std::fopen(path.c_str(), "w");
  REQUIRE(f);
  std::fputs(contents.c_str(), f);
  std::fclose(f);
  return path;
}

}  // namespace

TEST_CASE("a finite but huge input giving a non-finite result is refused, naming the input", "[input]") {
  check_refused("rne --robot twolink --qd 1e200,0", "--qd");
  check_refused("friction --robot puma560 --qd 1e308,0,0,0,0,0", "--qd holds 1e+308");  // no data warning first
  check_refused("gravload --robot twolink --gravity 0,0,1e308 --json", "--gravity");
  check_refused("gravload --robot twolink --gravity 0,0,1e308", "--gravity");
  check_refused("rne --robot twolink --payload 1e300,0,0,0", "mass m = 1e+300");  // the model's range
  // The same commands with ordinary numbers still answer.
  CHECK(run("dynlab", "rne --robot twolink --qd 1e2,0").exit_code == 0);
  CHECK(run("dynlab", "gravload --robot twolink --gravity 0,0,9.81 --json").exit_code == 0);
}

TEST_CASE("require_finite_result names the largest input given, and only a large one", "[input]") {
  using dynlab::MatX;
  dynlab::cli::note_input("--small", MatX::Constant(1, 2, 0.5));
  CHECK_THROWS_WITH(dynlab::cli::require_finite_result(MatX::Constant(1, 1, NAN)),
                    !Catch::Contains("--small") && Catch::Contains("robot's parameters"));
  dynlab::cli::note_input("--big", MatX::Constant(1, 2, -1e250));
  CHECK_THROWS_WITH(dynlab::cli::require_finite_result(MatX::Constant(1, 1, INFINITY)),
                    Catch::Contains("--big") && Catch::Contains("1e+250"));
  CHECK_NOTHROW(dynlab::cli::require_finite_result(MatX::Constant(2, 2, 1e300)));
}

TEST_CASE("every count has a maximum, checked before any work", "[input]") {
  const auto start = std::chrono::steady_clock::now();
  check_refused("jtraj --robot twolink --steps 100000000", std::to_string(dynlab::cli::max_samples));
  check_refused("jtraj --robot twolink --time 0,1,1e12", std::to_string(dynlab::cli::max_samples));
  check_refused("jtraj --robot twolink --time 0,1,2.5", "whole number");
  check_refused("jtraj --robot twolink --steps 1", "at least 2");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(seconds < 10.0);  // four refusals; the unbounded run took more than 15 s alone
  CHECK(run("dynlab", "jtraj --robot twolink --from 0,0 --to 1,1 --steps " +
                          std::to_string(dynlab::cli::max_samples)).exit_code == 0);
  CHECK_THAT(run("dynlab", "jtraj --help").out, Catch::Contains(std::to_string(dynlab::cli::max_samples)));
  CHECK_THROWS_AS(dynlab::cli::checked_count(dynlab::cli::max_samples + 1.0, "N"), dynlab::cli::UsageError);
  CHECK(dynlab::cli::checked_count(2, "N") == 2);
}

TEST_CASE("an empty value, a stray comma and conflicting options are refused", "[input]") {
  check_refused("rne --robot twolink --q ''", "--q");
  check_refused("rne --robot twolink --q ' '", "--q");
  check_refused("rne --robot twolink --q 0,0,", "trailing comma");
  check_refused("rne --robot twolink --q ,0,0", "--q");
  check_refused("rne --robot twolink --q 0,,0", "stray comma");
  check_refused("jtraj --robot twolink --from 0,0 --to 1,1 --time 0,1,5 --steps 4", "--steps");
  const std::string q = temp_file("rows.txt", "0 0\n0.1 0.2\n");
  check_refused("rne --robot twolink --q 0,0 --q-file " + q, "--q-file");
  check_refused("rne --robot twolink --qd 1,0 --q-file " + q, "--q-file");
  check_refused("rne --robot twolink --qd-file " + q, "--q-file");
  check_refused("rne --robot twolink --base link1", "--base");
  CHECK(run("dynlab", "rne --robot twolink --q-file " + q + " --qd-file " + q).exit_code == 0);
  CHECK(run("dynlab", "rne --robot twolink --q '0, 0'").exit_code == 0);  // commas and spaces mix
  const std::string trailing = temp_file("trailing.txt", "0,0,\n");
  check_refused("rne --robot twolink --q-file " + trailing, "trailing.txt:1");
  std::remove(q.c_str());
  std::remove(trailing.c_str());
}

TEST_CASE("a number no double holds and a folder as robot read as what they are", "[input]") {
  const std::string huge = temp_file("huge.json", "[[1e400, 0]]");
  check_refused("rne --robot twolink --q-file " + huge, "too large");
  CHECK_THAT(run("dynlab", "rne --robot twolink --q-file " + huge).err, !Catch::Contains("json.exception"));
  const std::string broken = temp_file("broken.json", "[[0, 0");
  check_refused("rne --robot twolink --q-file " + broken, "not valid JSON");
  CHECK_THAT(run("dynlab", "rne --robot twolink --q-file " + broken).err, !Catch::Contains("json.exception"));
  check_refused("rne --robot /tmp", "folder");
  check_refused("rne --robot /tmp/", "folder");
  std::remove(huge.c_str());
  std::remove(broken.c_str());
}

TEST_CASE("the Puma's data warning is printed only by show and --verbose, and --help says so", "[input]") {
  const auto quiet = run("dynlab", "rne --robot puma560");
  CHECK(quiet.exit_code == 0);
  CHECK(quiet.err.empty());
  const auto verbose = run("dynlab", "rne --robot puma560 --verbose");
  CHECK(verbose.exit_code == 0);
  CHECK(line_count(verbose.err) == 1);
  CHECK_THAT(verbose.err, Catch::Contains("warning: puma560: physically unrealisable data"));
  const auto show = run("dynlab", "show --robot puma560");
  CHECK(show.exit_code == 0);
  CHECK_THAT(show.err, Catch::Contains("warning: puma560"));
  CHECK(run("dynlab", "show --robot twolink").err.empty());  // twolink's data has no warning
  check_refused("rne --robot puma560 --q 1,2", "--q has 2 values");  // one line: the refusal alone
  CHECK_THAT(run("dynlab", "rne --help").out, Catch::Contains("--verbose") && Catch::Contains("Puma 560"));
  // The lessons say the same (lessons_tests: a lib;tools build has no lessons to run).
}

TEST_CASE("cinertia near a singularity warns in one line with J's condition number, and answers", "[input]") {
  const auto near = run("dynlab", "cinertia --robot puma560 --q 0,0.5,0.5,0,1e-9,0");
  INFO(near.err);
  CHECK(near.exit_code == 0);
  CHECK_THAT(near.out, Catch::Contains("Mx ="));
  CHECK(line_count(near.err) == 1);
  CHECK_THAT(near.err, Catch::Contains("warning: cinertia: J is near singular") && Catch::Contains("condition number"));
  const auto fine = run("dynlab", "cinertia --robot puma560 --q qn");
  CHECK(fine.exit_code == 0);
  CHECK(fine.err.empty());
}

TEST_CASE("a --q-file's rows are counted as it is read, and reading stops at the maximum", "[input]") {
  // max_samples + 1 rows and then a line that is not numbers: the count refuses first, so the
  // file was not read whole before its rows were counted.
  std::string text;
  text.reserve(static_cast<std::size_t>(dynlab::cli::max_samples + 2) * 4);
  for (int k = 0; k <= dynlab::cli::max_samples; ++k) text += "0 0\n";
  text += "not numbers\n";
  const std::string many = temp_file("many.txt", text);
  check_refused("rne --robot twolink --q-file " + many, "more than " + std::to_string(dynlab::cli::max_samples) + " rows");
  text.resize(text.size() - std::string("not numbers\n").size() - 2 * 4);  // max_samples - 1 rows
  const std::string enough = temp_file("enough.txt", text + "# a comment is no row\n0 0 # the last\n");
  const auto r = run("dynlab", "rne --robot twolink --json --q-file " + enough);
  CHECK(r.exit_code == 0);
  check_refused("rne --robot twolink --q-file /dev/null", "not a regular file");
  std::remove(many.c_str());
  std::remove(enough.c_str());
}
