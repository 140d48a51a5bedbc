// The autograder's tests grade the model answers, the stubs and the samples again and again: every
// grading they make, in this process or in the grade processes they start (which inherit the
// environment), shares the suite's build cache (build_cache.hpp), so each distinct submission is
// compiled once per ctest run (issue 20). A test of the cache itself names its own folder. An
// environment that already sets DYNLAB_GRADER_BUILD_CACHE wins: set it empty to build every time.
#include <cstdlib>

namespace {

const bool suite_cache_named = [] { return ::setenv("DYNLAB_GRADER_BUILD_CACHE", DYNLAB_SUITE_BUILD_CACHE, 0) == 0; }();

}  // namespace
