// The running test case, run again alone in a fresh copy of its test program: for the checks that
// need a process in which nothing ran before (what is mapped before anything drew, what a library
// that cannot be loaded does), whatever ran earlier in this one, and for an environment the
// loader reads only at process start (LD_LIBRARY_PATH). The copy has DYNLAB_FRESH_PROCESS set.
//   if (dynlab::test::in_fresh_process()) { ...check and print...; return; }
//   int status;
//   const std::string out = dynlab::test::run_in_fresh_process("LD_LIBRARY_PATH=/x", &status);
#pragma once

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "shell_output.hpp"

namespace dynlab::test {

/// True in the copy run_in_fresh_process started.
inline bool in_fresh_process() {
  return std::getenv("DYNLAB_FRESH_PROCESS") != nullptr;
}

/// `s` as one shell word.
inline std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

/// `name` as a Catch2 test spec that matches that one test case only (its special characters
/// escaped).
inline std::string exact_test_spec(const std::string& name) {
  std::string spec;
  for (char c : name) {
    if (c == '\\' || c == ',' || c == '[' || c == ']' || c == '*' || c == '"' || c == '~')
      spec += '\\';
    spec += c;
  }
  return spec;
}

/// Runs the current test case alone in a fresh copy of this program, its environment with
/// DYNLAB_FRESH_PROCESS=1 and `environment` (VAR=value words, shell-quoted by the caller) added;
/// its standard output and error, and its exit code in *status.
inline std::string run_in_fresh_process(const std::string& environment, int* status) {
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string spec = exact_test_spec(Catch::getResultCapture().getCurrentTestName());
  return shell_output("env DYNLAB_FRESH_PROCESS=1 " + environment + " " + shell_quoted(self) + " " +
                          shell_quoted(spec) + " 2>&1",
                      status);
}

}  // namespace dynlab::test
