// Finding a robot by name or path: the shipped models, dynlab XML files, URDF files.
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "dynlab/model/robot_file.hpp"
#include "models_location.hpp"

namespace fs = std::filesystem;

namespace dynlab {

namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// The folders of the binaries running this code: the shared object or executable that holds it
/// (dladdr; the executable when lib is linked statically, a Python module when it is loaded as
/// one), and the executable itself.
std::vector<fs::path> binary_dirs() {
  std::vector<fs::path> dirs;
  std::error_code ec;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&models_dir), &info) != 0 && info.dli_fname && *info.dli_fname) {
    const fs::path object = fs::weakly_canonical(fs::absolute(info.dli_fname, ec), ec);
    if (!ec) dirs.push_back(object.parent_path());
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path());
  return dirs;
}

/// <prefix>/share/dynlab/models for a binary in <prefix>/bin, <prefix>/lib or a folder below
/// <prefix>/lib (lib/python3/dist-packages); empty when there is none.
std::string installed_models_dir() {
  std::error_code ec;
  for (const fs::path& dir : binary_dirs()) {
    fs::path prefix = dir;
    for (int up = 0; up < 3 && prefix.has_parent_path() && prefix != prefix.root_path(); ++up) {
      prefix = prefix.parent_path();
      const fs::path models = prefix / "share" / "dynlab" / "models";
      if (fs::is_directory(models, ec)) return models.string();
    }
  }
  return {};
}

}  // namespace

// First DYNLAB_MODELS_DIR, then a relocatable install (or the student bundle) beside the running
// binary, then this build's fallback: the install prefix it was configured for, or in the build
// tree the source folder.
std::string models_dir() {
  if (const char* env = std::getenv("DYNLAB_MODELS_DIR"); env && *env) return env;
  if (std::string installed = installed_models_dir(); !installed.empty()) return installed;
  return detail::fallback_models_dir();
}

std::vector<std::string> shipped_models() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(models_dir(), ec))
    if (entry.path().extension() == ".xml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

LoadedRobot load_robot(const std::string& name_or_path, const LoadOptions& options) {
  const bool is_path = name_or_path.find('/') != std::string::npos || ends_with(name_or_path, ".xml") ||
                       ends_with(name_or_path, ".urdf");
  if (!is_path) {
    const fs::path shipped = fs::path(models_dir()) / (name_or_path + ".xml");
    std::error_code ec;
    if (!fs::exists(shipped, ec)) {
      std::string known;
      for (const std::string& n : shipped_models()) known += (known.empty() ? "" : ", ") + n;
      throw ModelError("unknown robot '" + name_or_path + "' (shipped models: " + known +
                       "; or give a path to a .xml or .urdf file)");
    }
    return load_robot_xml(shipped.string(), options);
  }
  if (ends_with(name_or_path, ".urdf")) return load_urdf(name_or_path, options);
  return load_robot_xml(name_or_path, options);
}

}  // namespace dynlab
