// Where the test programs' sources and build tree are (tests/test_paths.cpp).
//
// DYNLAB_SOURCE_DIR and DYNLAB_BINARY_DIR read them from one small file compiled with the two
// paths, not from a definition on every test file's command line: with the paths there, no test
// file (nor the shared precompiled header) was ever a ccache hit in another clone.
#pragma once

namespace dynlab::test {

/// The source tree this test program was built from.
const char* source_dir();

/// The build tree it was built in.
const char* binary_dir();

}  // namespace dynlab::test

#define DYNLAB_SOURCE_DIR (::dynlab::test::source_dir())
#define DYNLAB_BINARY_DIR (::dynlab::test::binary_dir())
