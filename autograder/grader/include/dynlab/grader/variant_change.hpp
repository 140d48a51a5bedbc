// A known mistake stored as its one change against the model answer: a unified diff of the
// solution's file(s) (`diff -U2`), after a `Message:` line (the sentence a matching submission
// gets) and a `Mistake:` line (what was changed, for people reading the file). Line numbers in
// the hunks are ignored: each hunk's old lines must appear exactly once in the model answer, so
// a change elsewhere in the solution leaves the variant intact, and an edit that breaks it is
// reported, naming the file and hunk.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace dynlab::grader {

struct Hunk {
  std::vector<std::string> before, after;  ///< the lines it replaces, and with what (context in both)
  int line = 0;                            ///< where the hunk starts in the .change file
};

struct VariantChange {
  std::string message;                               ///< "Your results match ..."
  std::string mistake;                               ///< "gravity's sign flipped."
  std::map<std::string, std::vector<Hunk>> files;   ///< by file name ("newton_euler.cpp")
};

/// Reads a .change file; throws std::runtime_error("FILE:LINE: why") when it is malformed.
VariantChange read_variant_change(const std::string& path);

/// The text with each hunk applied; throws std::runtime_error naming `what` and the hunk's line
/// when a hunk's old lines are not found exactly once.
std::string apply_hunks(const std::string& text, const std::vector<Hunk>& hunks, const std::string& what);

}  // namespace dynlab::grader
