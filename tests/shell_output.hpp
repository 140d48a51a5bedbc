// The standard output of a shell command, for the tests that read what a tool printed (pdftotext,
// a program's listing, an unpacked bundle's grader): one helper, not a popen loop in every file.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace dynlab::test {

/// The command's standard output (empty when it could not be started); its exit code in *status,
/// -1 when it did not exit normally, when status is given.
inline std::string shell_output(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    if (status) *status = -1;
    return out;
  }
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, got);
  const int rc = ::pclose(pipe);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

}  // namespace dynlab::test
