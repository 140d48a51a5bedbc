#include "run_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include "test_paths.hpp"

namespace dynlab::test {

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

Run run(const std::string& program, const std::string& arguments) {
  char dir[] = "/tmp/dynlab-run-XXXXXX";
  const std::string tmp = ::mkdtemp(dir);
  const std::string cmd = std::string(DYNLAB_BINARY_DIR) + "/bin/" + program + " " + arguments +
                          " </dev/null >" + tmp + "/out 2>" + tmp + "/err";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(tmp + "/out");
  r.err = slurp(tmp + "/err");
  std::remove((tmp + "/out").c_str());
  std::remove((tmp + "/err").c_str());
  ::rmdir(tmp.c_str());
  return r;
}

}  // namespace dynlab::test
