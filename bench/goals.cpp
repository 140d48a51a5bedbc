#include "goals.hpp"

#include <cstdio>
#include <fstream>
#include <vector>

namespace dynlab::bench {

namespace {

struct Row {
  std::string row, measured, goal;
  bool met;
};

std::vector<Row>& rows() {
  static std::vector<Row> r;
  return r;
}

/// The 1-, 5- and 15-minute load averages (the machine is shared: every number needs its load).
std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one.empty() ? "unknown" : one + " " + five + " " + fifteen;
}

}  // namespace

void record_goal(const std::string& row, const std::string& measured, const std::string& goal, bool met) {
  rows().push_back({row, measured, goal, met});
}

void print_goals() {
  if (rows().empty()) return;
  std::printf("\nGoals (the issues); load average %s\n", load_average().c_str());
  std::printf("%-28s %14s  %-16s %s\n", "", "measured", "goal", "");
  for (const Row& r : rows())
    std::printf("%-28s %14s  %-16s %s\n", r.row.c_str(), r.measured.c_str(), r.goal.c_str(),
                r.met ? "met" : "MISSED");
}

}  // namespace dynlab::bench
