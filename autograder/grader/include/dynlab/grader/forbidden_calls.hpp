// The calls of lib an assignment's submission may not make beyond lib's dynamics, kept as data
// in autograder/forbidden-calls.txt: "<assignment> <qualified function> <why>" a line, '#'
// comments. The grader refuses an object file that calls one (build.hpp, forbidden_symbols).
#pragma once

#include <string>
#include <vector>

namespace dynlab::grader {

struct ForbiddenCall {
  std::string assignment;  ///< "toolbox-dynamics"
  std::string function;    ///< "dynlab::with_payload": every overload of it
  std::string reason;      ///< "is the payload() this assignment asks you to write"
};

/// Reads a forbidden-calls file. Throws std::runtime_error naming file:line:column for a line
/// without the three fields, an unknown assignment, or a name that is not a qualified dynlab::
/// function.
std::vector<ForbiddenCall> read_forbidden_calls(const std::string& path);

/// The course's file: forbidden-calls.txt beside the cases folder.
std::string forbidden_calls_file();

/// The calls the course's file forbids to `assignment` (none when the file is absent, as in a
/// student bundle, which ships none).
std::vector<ForbiddenCall> forbidden_calls(const std::string& assignment);

}  // namespace dynlab::grader
