// The dynlab calculator end to end: the lecture's toolbox session, the JSON contract, and every
// kind of bad input giving one line and exit code 2.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "run_support.hpp"

using dynlab::test::run;
using nlohmann::json;

namespace {

json result_of(const std::string& args) {
  const auto r = run("dynlab", args + " --json");
  INFO("dynlab " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  return json::parse(r.out);
}

/// Every element within half a unit of the 4th decimal of the lecture's printed value.
void check_rows(const json& actual, const std::vector<std::vector<double>>& lecture) {
  REQUIRE(actual.size() == lecture.size());
  for (std::size_t i = 0; i < lecture.size(); ++i) {
    REQUIRE(actual[i].size() == lecture[i].size());
    for (std::size_t j = 0; j < lecture[i].size(); ++j) {
      INFO("row " << i << " column " << j);
      CHECK(actual[i][j].get<double>() == Approx(lecture[i][j]).margin(0.5e-4 + 1e-12));
    }
  }
}

}  // namespace

TEST_CASE("dynlab rne --q qn --qd qz --qdd qz prints the lecture's numbers", "[dynlab]") {
  check_rows(result_of("rne --robot puma560 --q qn --qd qz --qdd qz")["result"],
             {{-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0}});
  const auto text = run("dynlab", "rne --robot puma560 --q qn --qd qz --qdd qz");
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("31.6399") && Catch::Contains("6.0351") && Catch::Contains("0.0283"));
}

TEST_CASE("dynlab jtraj prints the lecture's table", "[dynlab]") {
  const auto text = run("dynlab", "jtraj --robot puma560 --from qz --to qr --steps 10");
  REQUIRE(text.exit_code == 0);
  for (const char* v : {"0.0181", "0.1200", "0.3297", "0.6231", "0.9477", "1.2411", "1.4508", "1.5527", "1.5708", "-1.5708"})
    CHECK_THAT(text.out, Catch::Contains(v));
  const json j = result_of("jtraj --robot puma560 --from qz --to qr --steps 10");
  CHECK(j["result"].size() == 10);
  CHECK(j["result"][4][1].get<double>() == Approx(0.6231).margin(0.5e-4));
  CHECK(j.contains("qd"));
  CHECK(j.contains("qdd"));
}

TEST_CASE("dynlab replays the rest of the toolbox session", "[dynlab]") {
  check_rows(result_of("rne --q qn --qd 0,0,0,0,0,0 --qdd qz --gravity 0,0,0")["result"], {{0, 0, 0, 0, 0, 0}});
  check_rows(result_of("rne --q qn --qd 1,0,0,0,0,0 --qdd qz --gravity 0,0,0")["result"],
             {{30.5332, 0.6280, -0.3607, -0.0003, -0.0000, 0}});
  check_rows(result_of("gravload --q qn")["result"], {{-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0}});
  const json M = result_of("inertia --q qn")["result"];
  for (int i = 0; i < 6; ++i)
    CHECK(M[i][i].get<double>() == Approx(std::vector<double>{3.6594, 4.4137, 0.9378, 0.1925, 0.1713, 0.1941}[i]).margin(0.5e-4));
  check_rows(json::array({result_of("coriolis --q qn --qd 0,0,1,0,0,0")["result"][0]}),
             {{0.3607, -0.0957, -0.0957, 0.0005, -0.0004, 0.0000}});
  check_rows(json::array({result_of("inertia --q qn --payload 2.5,0,0,0.1")["result"][0]}),
             {{4.8902, -0.3992, 0.2162, -0.1243, 0.0000, -0.0000}});
  const json w = result_of("rne --q qn --base-wrench --payload 2.5,0,0,0.1");
  check_rows(w["base_wrench"], {{-0.0000, 0.0000, 253.6866, -51.9499, -48.1620, 0}});
  check_rows(result_of("statics --robot twolink --q 0,0 --force 0,0,-98")["result"], {{-196, -98}});
}

TEST_CASE("trajectory mode reads a file of rows", "[dynlab]") {
  const std::string path = "/tmp/dynlab-cli-test-q.json";
  {
    const auto tr = run("dynlab", "jtraj --from qz --to qr --steps 10 --json");
    REQUIRE(tr.exit_code == 0);
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(tr.out.c_str(), f);
    std::fclose(f);
  }
  const json Q = result_of("rne --q-file " + path)["result"];
  REQUIRE(Q.size() == 10);
  CHECK(Q[4][1].get<double>() == Approx(29.8883).margin(0.5e-4));
  CHECK(Q[9][1].get<double>() == Approx(-0.7752).margin(0.5e-4));
  std::remove(path.c_str());
}

TEST_CASE("dynlab show prints the link dyn display", "[dynlab]") {
  const auto r = run("dynlab", "show --robot puma560 --link 1");
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("Revolute(std)") && Catch::Contains("0.35") &&
                        Catch::Contains("0.00148") && Catch::Contains("0.395") &&
                        Catch::Contains("-0.435") && Catch::Contains("-62.61\n") &&
                        Catch::Contains("-2.792527 to 2.792527"));
  const json j = result_of("show --robot puma560");
  CHECK(j["result"]["total_mass"].get<double>() == Approx(23.45));
  CHECK(j["result"]["links"].size() == 6);
}

/// The words and numbers of a display, its spacing ignored.
std::vector<std::string> tokens(const std::string& text) {
  std::istringstream in(text);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

TEST_CASE("dynlab show --link 1 prints what the lecture's p560.links(1).dyn prints", "[dynlab]") {
  // The lecture's printout (slide "Rigid-Body Equations of Motions - Friction"), quoted as printed:
  // 4 significant digits (G = -62.61 of the model's -62.6111), qlim with 6 decimals.
  const std::string lecture =
      "Revolute(std): theta=q, d=0, a=0, alpha=1.5708, offset=0\n"
      "    m      = 0\n"
      "    r      = 0          0          0\n"
      "    I      = |  0          0          0\n"
      "              |  0          0.35       0\n"
      "              |  0          0          0\n"
      "    Jm     = 0.0002\n"
      "    Bm     = 0.00148\n"
      "    Tc     = 0.395      (+) -0.435     (-)\n"
      "    G      = -62.61\n"
      "    qlim  = -2.792527 to 2.792527\n";
  const auto r = run("dynlab", "show --robot puma560 --link 1");
  REQUIRE(r.exit_code == 0);
  const std::string display = r.out.substr(r.out.find("Revolute"));
  CHECK(tokens(display) == tokens(lecture));
  CHECK(display.substr(0, lecture.size()) == lecture);  // the columns too
}

TEST_CASE("bad input: one line, exit code 2", "[dynlab][errors]") {
  for (const char* args : {"rne --robot nosuchbot", "rne --q 1,2,3", "rne --q nan,0,0,0,0,0",
                           "rne --q qx", "rne --qd 0,0,inf,0,0,0", "rne --gravity 0,0", "rne --bogus",
                           "jtraj --steps 1", "rne --q-file /nonexistent", "show --link 9",
                           "statics --q qn", "rne --payload 1,2"}) {
    INFO(args);
    const auto r = run("dynlab", args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("error:"));
    CHECK(r.out.empty());
  }
  const auto help = run("dynlab", "rne --help");
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--base-wrench"));
}

TEST_CASE("a malformed model file is named FILE:LINE:COLUMN with one error:, exit code 2", "[dynlab][errors]") {
  char name[] = "/tmp/dynlab-malformed-XXXXXX.xml";
  const int fd = mkstemps(name, 4);
  REQUIRE(fd >= 0);
  const std::string text = "<robot name=\"x\">\n<link\n";
  REQUIRE(write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
  close(fd);
  const auto r = run("dynlab", std::string("rne --robot ") + name);
  std::remove(name);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::StartsWith(std::string("dynlab: ") + name + ":2:"));
  const auto first = r.err.find("error:");
  REQUIRE(first != std::string::npos);
  CHECK(r.err.find("error:", first + 1) == std::string::npos);  // once, not "error: FILE:L:C: error:"
}
