// Every lesson runs with no arguments and prints the lecture's numbers to the digits the lecture
// shows, in its --json output and in its text; bad input gives one line and exit code 2.
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lesson_figures.hpp"
#include "lesson_runs.hpp"

using dynlab::test::json_of;
using dynlab::test::run;
using dynlab::test::text_of;
using nlohmann::json;

namespace {

void check_vector(const json& actual, const std::vector<double>& lecture, double digits = 4) {
  REQUIRE(actual.size() == lecture.size());
  for (std::size_t j = 0; j < lecture.size(); ++j) {
    INFO("element " << j);
    CHECK(actual[j].get<double>() == Approx(lecture[j]).margin(0.5 * std::pow(10.0, -digits) + 1e-12));
  }
}

}  // namespace

TEST_CASE("lesson-newton-euler ends in the lecture's torques", "[lessons]") {
  const json j = json_of("lesson-newton-euler");
  check_vector(j["tau"], {-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0});
  check_vector(j["base_wrench"], {-0.0000, 0.0000, 230.0445, -48.4024, -31.6399, 0});
  CHECK(j["outward"].size() == 6);
  CHECK(j["inward"].size() == 6);
  const std::string text = text_of("lesson-newton-euler");
  CHECK_THAT(text, Catch::Contains("31.6399") && Catch::Contains("6.0351") && Catch::Contains("0.0283") &&
                       Catch::Contains("Outward iterations") && Catch::Contains("Inward iterations") &&
                       Catch::Contains("Try this"));
}

TEST_CASE("lesson-equations-of-motion replays the toolbox session", "[lessons]") {
  const json j = json_of("lesson-equations-of-motion");
  check_vector(j["rne_rest"], {-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0});
  check_vector(j["rne_rest_no_gravity"], {0, 0, 0, 0, 0, 0});
  check_vector(j["rne_spin"], {30.5332, 0.6280, -0.3607, -0.0003, -0.0000, 0});
  check_vector(j["gravload"], {-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0});
  const std::vector<double> column2 = {37.4837, 37.4590, 37.0931, 35.1470, 29.8883,
                                       21.1462, 11.3341, 3.6906, -0.1006, -0.7752};
  for (std::size_t k = 0; k < 10; ++k)
    CHECK(j["jtraj_rne"][k][1].get<double>() == Approx(column2[k]).margin(0.5e-4));
  for (int i = 0; i < 6; ++i)
    CHECK(j["inertia"][i][i].get<double>() ==
          Approx(std::vector<double>{3.6594, 4.4137, 0.9378, 0.1925, 0.1713, 0.1941}[i]).margin(0.5e-4));
  check_vector(j["coriolis"][0], {0.3607, -0.0957, -0.0957, 0.0005, -0.0004, 0.0000});
  check_vector(j["inertia_loaded"][0], {4.8902, -0.3992, 0.2162, -0.1243, 0.0000, -0.0000});
  check_vector(j["base_wrench"], {-0.0000, 0.0000, 253.6866, -51.9499, -48.1620, 0});
  CHECK(j["total_mass_loaded"].get<double>() == Approx(25.86).margin(0.5e-2));
  CHECK(j["friction_e1"][0].get<double>() == Approx(-30.5332).margin(0.5e-4));
  const std::string text = text_of("lesson-equations-of-motion");
  for (const char* n : {"31.6399", "29.8883", "30.5332", "3.6594", "0.3607", "4.8902", "253.6866", "25.8600"})
    CHECK_THAT(text, Catch::Contains(n));
}

TEST_CASE("lesson-statics: the two-link arm holding 10 kg", "[lessons]") {
  const json j = json_of("lesson-statics");
  check_vector(j["tau_zero"], {-196, -98});
  check_vector(j["tau_model"], {-196, -98});
  const json bent = json_of("lesson-statics", "--angles 0.3,0.4 --l1 0.5 --l2 0.7");
  const double s1 = std::sin(0.3), c1 = std::cos(0.3), s12 = std::sin(0.7), c12 = std::cos(0.7);
  check_vector(bent["tau"], {(0.5 * c1 + 0.7 * c12) * -98, 0.7 * c12 * -98}, 9);
  (void)s1;
  (void)s12;
  CHECK_THAT(text_of("lesson-statics"), Catch::Contains("-196.0000") && Catch::Contains("-98.0000") &&
                                            Catch::Contains("n×1"));
}

TEST_CASE("every lesson has --help and refuses bad input with exit code 2", "[lessons][errors]") {
  for (const char* lesson : {"lesson-newton-euler", "lesson-equations-of-motion", "lesson-statics",
                             "lesson-trajectory-torques"}) {
    INFO(lesson);
    const auto help = run(lesson, "--help");
    CHECK(help.exit_code == 0);
    CHECK_THAT(help.out, Catch::Contains("Usage"));
  }
  for (const char* bad : {"lesson-newton-euler --robot nosuch", "lesson-newton-euler --q 1,2",
                          "lesson-newton-euler --qd nan,0,0,0,0,0", "lesson-equations-of-motion --q qx",
                          "lesson-statics --angles 1,inf", "lesson-statics --l1 -1", "lesson-statics --bogus"}) {
    INFO(bad);
    const std::string s = bad;
    const auto r = run(s.substr(0, s.find(' ')), s.substr(s.find(' ') + 1));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error:"));
  }
}

TEST_CASE("lesson output fits a 100-column terminal", "[lessons]") {
  for (const char* lesson : {"lesson-newton-euler", "lesson-equations-of-motion", "lesson-statics"}) {
    const std::string text = text_of(lesson);
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      const std::string line = text.substr(start, end - start);
      std::size_t width = 0;  // code points, not counting combining marks
      for (std::size_t i = 0; i < line.size(); ++i) {
        const auto c = static_cast<unsigned char>(line[i]);
        if ((c & 0xC0) == 0x80) continue;
        if (c == 0xCC || (c == 0xCD && i + 1 < line.size() && static_cast<unsigned char>(line[i + 1]) < 0xB0)) continue;
        ++width;
      }
      INFO(lesson << ": " << line);
      CHECK(width <= 100);
      if (end == std::string::npos) break;
      start = end + 1;
    }
  }
}

TEST_CASE("lessons write their diagrams as PNG and SVG into the --figures folder",
          "[lessons][figures][lesson-figures]") {
  const std::vector<std::pair<const char*, const char*>> lessons = {
      {"lesson-newton-euler", "newton-euler-flow"}, {"lesson-statics", "two-link-statics"},
      {"lesson-rigid-body-acceleration", "rigid-body"}, {"lesson-lagrange", "ne-vs-lagrange"}};
  for (const auto& [lesson, figure] : lessons) {
    INFO(lesson);
    const dynlab::test::FiguresRun& r = dynlab::test::lesson_default_figures(lesson);  // --figures DIR
    CHECK(r.exit_code == 0);
    for (const char* ext : {".png", ".svg"}) {
      std::FILE* f = std::fopen((r.folder / (std::string(figure) + ext)).c_str(), "rb");
      CHECK(f != nullptr);
      if (f) {
        std::fseek(f, 0, SEEK_END);
        CHECK(std::ftell(f) > 1000);
        std::fclose(f);
      }
    }
  }
  const auto bad = run("lesson-statics", "--figures /proc/no-such-folder");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--figures"));
  // --figure NAME: only that diagram of the lesson's, in both formats; a name the run does not
  // draw, or --figure without --figures, is refused with 2.
  const std::string dir = "/tmp/dynlab-lessons-figure-" + std::to_string(::getpid());
  const auto one = run("lesson-equations-of-motion", "--figures " + dir + " --figure coriolis-qn");
  CHECK(one.exit_code == 0);
  std::vector<std::string> written;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    written.push_back(entry.path().filename().string());
  std::sort(written.begin(), written.end());
  CHECK(written == std::vector<std::string>{"coriolis-qn.png", "coriolis-qn.svg"});
  std::filesystem::remove_all(dir);
  const auto foreign =
      run("lesson-equations-of-motion", "--figures " + dir + " --figure rigid-body");
  CHECK(foreign.exit_code == 2);
  CHECK_THAT(foreign.err, Catch::Contains("--figure rigid-body"));
  CHECK_FALSE(std::filesystem::exists(dir / std::filesystem::path("rigid-body.png")));
  CHECK(run("lesson-statics", "--figure two-link-statics").exit_code == 2);
  std::filesystem::remove_all(dir);
}

TEST_CASE("every lesson refuses a finite but huge input with one line and exit code 2, naming it", "[lessons][errors]") {
  // Each overflows to NaN or infinity somewhere in the lesson's numbers (lesson 4's huge --qd only
  // gives a huge finite C); the shared result check
  // of lessons/common (Page, cell, the document) refuses it before anything is printed.
  const std::vector<std::pair<std::string, std::string>> huge = {
      {"lesson-newton-euler", "--qd 1e200,0,0,0,0,0"},
      {"lesson-newton-euler", "--gravity 0,0,1e308"},
      {"lesson-lagrange", "--qd 1e200,0"},
      {"lesson-rigid-body-acceleration", "--omega 1e200,0,0"},
      {"lesson-inertia-tensors", "--mass 1e308"},
      {"lesson-statics", "--mass 1e308"},
  };
  for (const auto& [lesson, args] : huge) {
    const std::string option = args.substr(0, args.find(' '));
    for (const char* json : {"", " --json"}) {
      INFO(lesson << " " << args << json);
      const auto r = run(lesson, args + json);
      INFO("stderr: " << r.err);
      CHECK(r.exit_code == 2);
      CHECK(r.out.empty());
      CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
      CHECK_THAT(r.err, Catch::Contains("error:") && Catch::Contains(option));
    }
  }
}

TEST_CASE("the lessons print the Puma's data warning only with --verbose", "[lessons][input]") {
  for (const char* lesson : {"lesson-newton-euler", "lesson-equations-of-motion"}) {
    INFO(lesson);
    CHECK(run(lesson, "").err.empty());
    CHECK_THAT(run(lesson, "--verbose").err, Catch::Contains("warning: puma560"));
  }
}
