// The one input policy of every dynlab executable: what the command line and the files it names
// may hold, and what a result must be before it is printed. Everything refused here is a
// UsageError (one line on stderr, exit code 2).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "dynlab/types.hpp"

namespace dynlab::cli {

/// The most points a command computes: --steps, the N of --time, the rows of a --q-file.
/// 100,000 rows of a 6-joint trajectory print in about a second; more is refused before any work.
constexpr int max_samples = 100000;

/// A count of points given as a number: a whole number from 2 to max_samples.
int checked_count(double value, const std::string& what);

/// Remembers the numbers an input held, so that a non-finite result can name what overflowed.
void note_input(const std::string& what, const MatX& values);

/// Refuses a result holding NaN or infinity: names the largest input given (finite but too large
/// to compute with). Every printer of tools/common calls it before printing anything.
void require_finite_result(const MatX& result);

/// Refuses a number list with an empty field: a leading or trailing comma, or ",,".
void require_no_empty_field(const std::string& text, const std::string& what);

/// Refuses an option given with an empty value (--q ""): it would read as the default.
/// Checks the app and every subcommand that was parsed.
void refuse_empty_values(const CLI::App& app);

}  // namespace dynlab::cli
