#include "support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include "test_paths.hpp"

namespace dynlab::ethics::test {

namespace fs = std::filesystem;

namespace {

struct Cleanup {
  std::vector<std::string> dirs;
  ~Cleanup() {
    std::error_code ec;
    for (const auto& d : dirs) fs::remove_all(d, ec);
  }
};
Cleanup& cleanup() {
  static Cleanup c;
  return c;
}

}  // namespace

std::string source(const std::string& relative) {
  return std::string(DYNLAB_SOURCE_DIR) + "/ethics/" + relative;
}

const Catalogue& catalogue() {
  static const Catalogue c = load_catalogue(std::string(DYNLAB_SOURCE_DIR) + "/ethics");
  return c;
}

std::string scratch_dir() {
  char dir[] = "/tmp/dynlab-ethics-XXXXXX";
  const std::string d = ::mkdtemp(dir);
  cleanup().dirs.push_back(d);
  return d;
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Run run_tool(const std::string& arguments, const std::string& input, const std::string& cwd) {
  const std::string tmp = scratch_dir();
  write(tmp + "/in", input);
  std::string cmd;
  if (!cwd.empty()) cmd += "cd " + quote(cwd) + " && ";
  cmd += "NO_COLOR=1 " + std::string(DYNLAB_BINARY_DIR) + "/bin/ethics-reflection " + arguments +
         " <" + tmp + "/in >" + tmp + "/out 2>" + tmp + "/err";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read(tmp + "/out");
  r.err = read(tmp + "/err");
  return r;
}

}  // namespace dynlab::ethics::test
