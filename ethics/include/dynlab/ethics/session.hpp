// The interactive session: presents a scenario, asks for the safety values and each question,
// and keeps every line typed, so an interrupted session (Ctrl-C, a closed terminal, the end of
// input) resumes where it stopped and loses nothing already typed. The reflection file is saved
// whenever a value or an answer is complete; the lines of an answer still being typed are
// appended to "<file>.journal" (one short write each), which the next save folds in and removes.
// A line that is not UTF-8 text (binary input, control characters, over 64 KiB) is refused at the
// prompt and the session goes on. The file is locked for the session (".<file>.lock" beside it):
// a second session on it is refused.
//
// Answers span any number of lines; a line containing only "." ends one. Commands, on a line of
// their own: ":edit N" (change the answer to question N), ":edit safety", ":show", ":skip",
// ":quit", ":help"; a line starting with "::" is text starting with ":". Editing keeps the old
// answer until the new one is ended with "." (an empty new answer keeps it too).
#pragma once

#include <iosfwd>
#include <string>

#include "dynlab/ethics/catalogue.hpp"

namespace dynlab::ethics {

struct SessionOptions {
  std::string path;     ///< the session file (a reflection file; see reflection.hpp)
  std::string student;  ///< sets the file's student line when not empty
  bool color = false;   ///< ANSI styles in prompts
};

/// "reflections/<scenario>.md": the default session file, relative to the working folder.
std::string default_session_path(const Scenario& scenario);

/// Runs a session reading `in` and writing prompts to `out`; returns 0. An existing session file
/// that is not a reflection of this scenario (not UTF-8, headings missing, ...) is a
/// ReflectionError before anything is written; a file changed by someone else during the session
/// is never overwritten (the session's text goes to "<file>.recovered", or ".recovered.2", ...:
/// an earlier rescue is never replaced, and a ReflectionError is thrown). A path that cannot be a
/// session file (a folder, device, link, read-only file, an unwritable place) and a file another
/// session holds are ReflectionErrors before anything is asked.
int run_session(const Catalogue& catalogue, const Scenario& scenario, const SessionOptions& options,
                std::istream& in, std::ostream& out);

}  // namespace dynlab::ethics
