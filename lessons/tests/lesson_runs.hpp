// Running a lesson from its tests: its --json document or its text, with the exit code required
// to be 0 and stderr shown when it is not.
#pragma once

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "run_support.hpp"

namespace dynlab::test {

inline std::string text_of(const std::string& lesson, const std::string& args = "") {
  const auto r = run(lesson, args);
  INFO(lesson << " " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return r.out;
}

inline nlohmann::json json_of(const std::string& lesson, const std::string& args = "") {
  return nlohmann::json::parse(text_of(lesson, args + " --json"));
}

}  // namespace dynlab::test
