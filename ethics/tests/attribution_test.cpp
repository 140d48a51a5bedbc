// Who chose what: the lecture gives the statics example's 10 kg and pose but leaves the link
// lengths symbolic; l₁ = l₂ = 1 m and the 1 kg links are the courseware's choice. Every sentence
// of the shipped scenarios and data that names the arm's 1 m links says so.
#include <catch2/catch.hpp>
#include <filesystem>
#include <regex>
#include <string>

#include "support.hpp"

namespace fs = std::filesystem;
using dynlab::ethics::test::read;
using dynlab::ethics::test::source;

TEST_CASE("the statics arm's 1 m links are credited to the courseware, not the lecture", "[ethics][content]") {
  int checked = 0;
  for (const char* folder : {"scenarios", "data"}) {
    for (const fs::directory_entry& f : fs::directory_iterator(source(folder))) {
      if (f.path().extension() != ".xml") continue;
      const std::string text = read(f.path().string());
      // A sentence: up to ". ", a closing tag or the end of an element's text.
      const std::regex sentence("[^.<>]*\\b1 m\\b[^<>]*?(?:\\. |<|$)");
      for (auto it = std::sregex_iterator(text.begin(), text.end(), sentence); it != std::sregex_iterator(); ++it) {
        const std::string s = (*it)[0].str();
        if (s.find("link") == std::string::npos && s.find("l₁") == std::string::npos) continue;
        INFO(f.path().filename().string() << ": " << s);
        CHECK(s.find("courseware") != std::string::npos);
        ++checked;
      }
    }
  }
  CHECK(checked >= 2);  // handover.xml and torque-limits.xml
}
