// Where the shipped models are found: DYNLAB_MODELS_DIR first, then beside the running binary
// (<prefix>/share/dynlab/models), then this build's fallback.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dynlab/model/robot_file.hpp"

namespace fs = std::filesystem;
using namespace dynlab;

namespace {

/// Sets an environment variable for one scope and restores the previous value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
    else unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

}  // namespace

TEST_CASE("DYNLAB_MODELS_DIR names the folder of the shipped models", "[models_dir]") {
  const fs::path dir = fs::temp_directory_path() / ("dynlab-models-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  fs::copy_file(fs::path(models_dir()) / "twolink.xml", dir / "elsewhere.xml",
                fs::copy_options::overwrite_existing);
  {
    ScopedEnv env("DYNLAB_MODELS_DIR", dir.string());
    CHECK(models_dir() == dir.string());
    CHECK(shipped_models() == std::vector<std::string>{"elsewhere"});
    CHECK(load_robot("elsewhere").robot.n() == 2);
    CHECK_THROWS_WITH(load_robot("puma560"), Catch::Contains("unknown robot 'puma560'") &&
                                                 Catch::Contains("shipped models: elsewhere"));
  }
  fs::remove_all(dir);
  // Unset, the build's own models are found again.
  CHECK(models_dir() != dir.string());
  CHECK(load_robot("puma560").robot.n() == 6);
}

TEST_CASE("an empty DYNLAB_MODELS_DIR counts as unset", "[models_dir]") {
  const std::string found = models_dir();
  ScopedEnv env("DYNLAB_MODELS_DIR", "");
  CHECK(models_dir() == found);
  CHECK(fs::is_regular_file(fs::path(models_dir()) / "puma560.xml"));
}
