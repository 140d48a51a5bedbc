// Shell completion generated from an executable's own CLI11 definition, never a hand-written list:
// `PROGRAM --completion bash` prints the script the build installs to
// share/bash-completion/completions/PROGRAM.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace dynlab::cli {

/// A bash script that completes app's subcommands (at any depth) and each one's visible options,
/// and falls back to file names for option values. It registers itself with `complete -F` for
/// app.get_name().
std::string bash_completion(const CLI::App& app);

}  // namespace dynlab::cli
