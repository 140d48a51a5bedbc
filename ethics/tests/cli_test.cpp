#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "dynlab/ethics/reflection.hpp"
#include "support.hpp"

using namespace dynlab::ethics;
using dynlab::ethics::test::catalogue;
using dynlab::ethics::test::quote;
using dynlab::ethics::test::run_tool;

namespace {

namespace fs = std::filesystem;

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("ethics-reflection --help, --list and --template", "[cli]") {
  const test::Run help = run_tool("--help");
  CHECK(help.exit_code == 0);
  for (const char* option : {"--scenario", "--session", "--answers", "--template", "--export",
                             "--summary", "--list", "--json"})
    CHECK(help.out.find(option) != std::string::npos);
  CHECK(help.out.find("\".\"") != std::string::npos);  // how an answer ends
  const test::Run list = run_tool("--list");
  CHECK(list.exit_code == 0);
  for (const Scenario& s : catalogue().scenarios)
    CHECK(list.out.find(s.id + "  " + s.title) != std::string::npos);
  const test::Run t = run_tool("--template --scenario handover");
  CHECK(t.exit_code == 0);
  CHECK(t.out == render_template(catalogue(), catalogue().scenario("handover")));
}

TEST_CASE("ethics-reflection --answers checks a file and prints the checks", "[cli]") {
  const std::string sample = test::source("samples/handover-complete.md");
  const test::Run text = run_tool("--answers " + quote(sample));
  CHECK(text.exit_code == 0);
  CHECK(text.out.find("automatic checks: 20 of 20 points") != std::string::npos);
  const test::Run json = run_tool("--answers " + quote(sample) + " --json");
  CHECK(json.exit_code == 0);
  const auto j = nlohmann::json::parse(json.out);
  CHECK(j["automatic"]["points"] == 20);
  const std::string dir = test::scratch_dir();
  const test::Run exported =
      run_tool("--answers " + quote(sample) + " --export " + quote(dir + "/x"));
  CHECK(exported.exit_code == 0);
  CHECK(std::filesystem::exists(dir + "/x/handover.pdf"));
}

TEST_CASE("bad input gives one-line errors and exit code 2, nothing lost", "[cli][errors]") {
  const std::string dir = test::scratch_dir();
  const auto expect_error = [&](const std::string& args, const std::string& message) {
    const test::Run r = run_tool(args);
    INFO(args << " -> " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find("ethics-reflection: error: ") == 0);
    CHECK(r.err.find(message) != std::string::npos);
    CHECK(r.out.empty());
  };
  test::write(dir + "/empty.md", "");
  expect_error("--answers " + quote(dir + "/empty.md"), "the file is empty");
  std::string t = render_template(catalogue(), catalogue().scenario("handover"));
  const std::string no_heading = t.replace(t.find("## Q2:"), 6, "Q2:");
  test::write(dir + "/no-heading.md", no_heading);
  expect_error("--answers " + quote(dir + "/no-heading.md"), "missing heading '## Q2: ");
  test::write(dir + "/latin1.md", "scenario: handover\n\nr\xE9ponse\n");
  expect_error("--answers " + quote(dir + "/latin1.md"),
               "latin1.md:3:2: not valid UTF-8 (byte 0xE9)");
  expect_error("--answers " + quote(dir + "/missing.md"), "cannot read");
  expect_error("--scenario nope", "unknown scenario 'nope' (known: ");
  expect_error("--template --scenario nope", "unknown scenario 'nope'");
  expect_error("--template", "--scenario ID is needed");
  expect_error("--bogus", "bogus");
  expect_error("--list --template", "excludes");
  // Files that are not regular files are refused at once, and nothing is waited for or read.
  expect_error("--answers /dev/zero", "not a regular file");
  const std::string fifo = dir + "/fifo.md";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  expect_error("--answers " + quote(fifo), "not a regular file");
  // A session file that cannot be one: refused before anything is asked.
  expect_error("--scenario handover --session " + quote(dir), "folder");
  expect_error("--scenario handover --session " + quote(fifo), "FIFO");
  expect_error("--scenario handover --session /proc/self/no-such-folder/s.md", "cannot create the folder");
  test::write(dir + "/readonly.md", "");
  fs::permissions(dir + "/readonly.md", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  expect_error("--scenario handover --session " + quote(dir + "/readonly.md"), "read-only");
  fs::create_symlink(dir + "/empty.md", dir + "/link.md");
  expect_error("--scenario handover --session " + quote(dir + "/link.md"), "symbolic link");
  // The files given are never changed.
  CHECK(test::read(dir + "/no-heading.md") == no_heading);
  CHECK(test::read(dir + "/empty.md").empty());
  // The session's default file is reflections/<scenario>.md in the working folder.
  const test::Run r = run_tool("--scenario puma-retrofit", "307\n:quit\n", dir);
  CHECK(r.exit_code == 0);
  CHECK(test::read(dir + "/reflections/puma-retrofit.md").find("force along u [N]: 307") !=
        std::string::npos);
}
