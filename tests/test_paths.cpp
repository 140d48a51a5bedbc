// The two paths of tests/test_paths.hpp, given by cmake/DynlabTesting.cmake to this file alone.
#include "test_paths.hpp"

namespace dynlab::test {

const char* source_dir() { return DYNLAB_TEST_SOURCE_DIR; }

const char* binary_dir() { return DYNLAB_TEST_BINARY_DIR; }

}  // namespace dynlab::test
