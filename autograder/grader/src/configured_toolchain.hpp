// The toolchain CMake configured for this build tree (see configured_toolchain.cpp).
#pragma once

#include "dynlab/grader/build.hpp"

namespace dynlab::grader {

/// The source tree's toolchain as CMake configured it: the compiler and its flags, the exercises,
/// cases, solutions, programs and archives, the headers, the precompiled header when it was built,
/// and the link libraries (not the link flags, which toolchain() adds).
Toolchain configured_toolchain();

/// Eigen's include folder as CMake found it (a student bundle's toolchain searches it too).
const char* configured_eigen_include();

}  // namespace dynlab::grader
