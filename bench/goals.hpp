// The goals the presentation benchmarks measure against (issues 9, 13, 20): each benchmark records
// its row, what it measured and the goal; bench_main.cpp prints them as one table after the run,
// each with met or MISSED, as bench/run's table does for lib's dynamics.
#pragma once

#include <string>

namespace dynlab::bench {

/// Records a row of the goal table: measured and goal as they should read ("27.3 s", "< 30 s").
void record_goal(const std::string& row, const std::string& measured, const std::string& goal, bool met);

/// Prints the recorded rows (nothing when none was recorded) with the machine's load average.
void print_goals();

}  // namespace dynlab::bench
