// Where the shipped models are when neither DYNLAB_MODELS_DIR nor a share/dynlab/models folder
// beside the running binary says: one answer per build of this file (lib/CMakeLists.txt), the
// source folder for the build tree, the install prefix for an installed copy.
#pragma once

namespace dynlab::detail {

/// The last place load_robot looks for the shipped models.
const char* fallback_models_dir();

}  // namespace dynlab::detail
