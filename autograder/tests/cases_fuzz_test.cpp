// The grader's cases reader fed mutated valid files (issue 16's fuzz test, the reader that no
// command line reaches: grade reads its cases from its own toolchain folder). Seeded and bounded:
// each mutant is read, and gives a case set or one exception with a one-line message, never a
// crash or a hang. The command lines and the other readers are fuzzed by scripts/fuzz-inputs.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/cases.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// One mutation of text: a byte changed, the text cut short, a number made huge, a line doubled.
std::string mutated(std::string text, std::mt19937& random) {
  if (text.empty()) return text;
  std::uniform_int_distribution<std::size_t> at(0, text.size() - 1);
  switch (random() % 5) {
    case 0:
      text[at(random)] = static_cast<char>(random() % 256);
      break;
    case 1:
      text.resize(at(random));
      break;
    case 2: {
      const auto digit = text.find_first_of("0123456789", at(random));
      if (digit != std::string::npos) text.replace(digit, 1, "1e308");
      break;
    }
    case 3: {
      const auto start = text.rfind('\n', at(random));
      const auto begin = start == std::string::npos ? 0 : start + 1;
      const auto end = text.find('\n', begin);
      text.insert(begin, text.substr(begin, end == std::string::npos ? std::string::npos : end - begin + 1));
      break;
    }
    default:
      text.erase(at(random), 1 + random() % 16);
  }
  return text;
}

}  // namespace

TEST_CASE("the cases reader gives a case set or one one-line error for any mutant of a stored file",
          "[autograder][fuzz]") {
  std::mt19937 random(16);  // seeded: every run reads the same mutants
  const fs::path dir = fs::temp_directory_path() / ("dynlab-cases-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  int read = 0, refused = 0;
  for (const auto& a : dynlab::grader::assignments()) {
    const std::string original =
        contents(fs::path(DYNLAB_SOURCE_DIR) / "autograder" / "cases" / a.name / "visible.xml");
    REQUIRE(!original.empty());
    for (int k = 0; k < 40; ++k) {
      const std::string text = mutated(original, random);
      const fs::path path = dir / "visible.xml";
      std::ofstream(path, std::ios::binary) << text;
      INFO(a.name << " mutant " << k);
      try {
        dynlab::grader::read_cases(path.string());
        ++read;
      } catch (const std::exception& e) {
        const std::string message = e.what();
        CHECK(!message.empty());
        CHECK(message.find('\n') == std::string::npos);
        ++refused;
      }
    }
  }
  fs::remove_all(dir);
  CHECK(read + refused == 40 * static_cast<int>(dynlab::grader::assignments().size()));
  CHECK(refused > 0);  // the mutations do break files
}
