// The autograder end to end: cases and references, the model answers, the stubs, every sample
// submission (mistakes, compile errors, crashes, endless loops, forbidden calls), the result
// formats, and the grader's own exit codes.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/variant_change.hpp"
#include "dynlab/util/files.hpp"
#include "run_support.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using dynlab::test::run;
using nlohmann::json;

namespace {

const std::string samples = std::string(DYNLAB_BINARY_DIR) + "/samples/";

json grade_json(const std::string& args) {
  const std::string out = "/tmp/dynlab-grade-test-" + std::to_string(std::hash<std::string>{}(args));
  const auto r = run("grade", args + " --json --out " + out);
  INFO("grade " << args << "\nstderr: " << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(out + "/results.json"));
  CHECK(fs::exists(out + "/report.html"));
  fs::remove_all(out);
  return json::parse(r.out);
}

/// --variant-outputs with the known mistakes' outputs on the visible cases, as the build writes them
/// (grade --write-variant-outputs): a grading that is not about the diagnosis then builds no
/// variant. "a known mistake's diagnosis is in the terminal" keeps building them on demand.
std::string known_visible(const std::string& assignment) {
  return " --variant-outputs " + std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/" + assignment + ".visible.json";
}

const json* test_named(const json& results, const std::string& name) {
  for (const json& t : results["tests"])
    if (t["name"] == name) return &t;
  return nullptr;
}


}  // namespace

TEST_CASE("the stored cases are exactly what make-cases generates", "[autograder]") {
  const auto r = run("make-cases", "--check");
  INFO(r.err);
  CHECK(r.exit_code == 0);
}

TEST_CASE("every assignment has visible and hidden cases for every function", "[autograder]") {
  for (const auto& a : dynlab::grader::assignments()) {
    for (const char* set : {"visible", "hidden"}) {
      INFO(a.name << " " << set);
      const auto cases = dynlab::grader::read_cases(std::string(DYNLAB_SOURCE_DIR) + "/autograder/cases/" + a.name +
                                                    "/" + set + ".xml");
      CHECK(cases.assignment == a.name);
      for (const auto& f : a.functions) {
        INFO(f.name);
        CHECK(std::any_of(cases.cases.begin(), cases.cases.end(), [&](const auto& c) { return c.function == f.name; }));
      }
    }
  }
}

TEST_CASE("the model answers get full marks on every assignment", "[autograder]") {
  for (const auto& a : dynlab::grader::assignments()) {
    INFO(a.name);
    const json r = grade_json("--assignment " + a.name + " --solution");
    double max = 0;
    for (const json& t : r["tests"]) {
      CHECK(t["status"] == "passed");
      max += t["max_score"].get<double>();
    }
    CHECK(r["score"].get<double>() == Approx(max).margin(0.01));  // per-test scores are rounded to 0.001
    CHECK(max > 0);
  }
}

TEST_CASE("the exercise stubs compile, run and fail every case as not done yet", "[autograder]") {
  const json r = grade_json("--assignment newton-euler");  // student mode: exercises/, visible cases
  CHECK(r["score"].get<double>() == 0);
  REQUIRE(r["tests"].size() > 0);
  for (const json& t : r["tests"]) {
    CHECK(t["status"] == "failed");
    CHECK_THAT(t["output"].get<std::string>(), Catch::Contains("not done yet"));
    CHECK(t["visibility"] == "visible");
  }
}

TEST_CASE("the stubs of Lagrange in full, the toolbox session and the trajectory torques fail every case as not done yet", "[autograder]") {
  for (const char* assignment : {"lagrange", "toolbox-dynamics", "trajectory-torques"}) {
    INFO(assignment);
    const json r = grade_json(std::string("--assignment ") + assignment);
    CHECK(r["score"].get<double>() == 0);
    REQUIRE(r["tests"].size() > 0);
    std::set<std::string> functions;
    for (const json& t : r["tests"]) {
      CHECK(t["status"] == "failed");
      CHECK_THAT(t["output"].get<std::string>(), Catch::Contains("not done yet"));
      functions.insert(t["name"].get<std::string>().substr(0, t["name"].get<std::string>().find(':')));
    }
    CHECK(functions.size() == dynlab::grader::find_assignment(assignment).functions.size());  // each function's stub ran
  }
}

TEST_CASE("typical mistakes: the first wrong link and quantity, with the lecture equation", "[autograder]") {
  const json r = grade_json("--assignment newton-euler --submission " + samples + "newton-euler/typical-mistakes" +
                            known_visible("newton-euler"));
  CHECK(r["score"].get<double>() < 10);
  const json* rne = test_named(r, "rne: puma560-qn-rest");
  REQUIRE(rne);
  CHECK((*rne)["status"] == "failed");
  const std::string out = (*rne)["output"];
  CHECK_THAT(out, Catch::Contains("The first wrong value is v̇ of link 1, z (v_dot)") &&
                      Catch::Contains("ⁱ⁺¹v̇ᵢ₊₁ = ⁱ⁺¹ᵢR"));
  // Everything a student reads names elements as the lecture does, from 1: never v_dot[0][2].
  for (const json& t : r["tests"]) {
    INFO(t["output"]);
    CHECK_THAT(t["output"].get<std::string>(), !Catch::Contains("[0]") && !Catch::Contains("[1]"));
  }
  // inward_pass gets correct F and N as inputs, so its own mistake (R for Rᵀ) shows alone.
  const json* inward = test_named(r, "inward_pass: puma560-qn-rest");
  REQUIRE(inward);
  CHECK((*inward)["status"] == "failed");
}

TEST_CASE("a submission that does not compile gets the compiler's errors with file:line", "[autograder]") {
  const json r = grade_json("--assignment newton-euler --submission " + samples + "newton-euler/does-not-compile");
  CHECK(r["score"].get<double>() == 0);
  CHECK_THAT(r["output"].get<std::string>(), Catch::Contains("did not build (compile)") &&
                                                 Catch::Contains("newton_euler.cpp:22:") && Catch::Contains("error:"));
  CHECK_THAT(r["output"].get<std::string>(), !Catch::Contains("/tmp/"));
}

TEST_CASE("a crash fails each case with its signal and the grader goes on", "[autograder]") {
  const json r = grade_json("--assignment newton-euler --cases visible --submission " + samples + "newton-euler/crashes");
  const json* outward = test_named(r, "outward_pass: puma560-qn-rest");
  REQUIRE(outward);
  CHECK_THAT((*outward)["output"].get<std::string>(), Catch::Contains("signal 11"));
  // inward_pass does not crash in this sample: it is graded normally.
  const json* inward = test_named(r, "inward_pass: puma560-qn-rest");
  REQUIRE(inward);
  CHECK((*inward)["status"] == "passed");
}

TEST_CASE("an endless loop is stopped by the time limit", "[autograder]") {
  const json r = grade_json("--assignment newton-euler --cases visible --wall 0.3 --submission " + samples +
                            "newton-euler/loops-forever");
  const json* outward = test_named(r, "outward_pass: twolink-random");
  REQUIRE(outward);
  CHECK_THAT((*outward)["output"].get<std::string>(), Catch::Contains("timed out") || Catch::Contains("CPU time"));
  CHECK(test_named(r, "inward_pass: twolink-random")->at("status") == "passed");
}

TEST_CASE("calling lib's dynamics or system() is refused at link time", "[autograder]") {
  const json lib = grade_json("--assignment newton-euler --submission " + samples + "newton-euler/calls-lib-rne");
  CHECK(lib["score"].get<double>() == 0);
  CHECK_THAT(lib["output"].get<std::string>(), Catch::Contains("dynlab::rne") && Catch::Contains("lib's dynamics"));
  const json sys = grade_json("--assignment newton-euler --submission " + samples + "newton-euler/hostile-system");
  CHECK_THAT(sys["output"].get<std::string>(), Catch::Contains("system()"));
}

TEST_CASE("NaN never passes and a sign error is never within tolerance", "[autograder]") {
  const std::string dir = "/tmp/dynlab-statics-sample";
  fs::create_directories(dir);
  std::ofstream(dir + "/statics.cpp") << R"(#include <limits>
#include "statics.hpp"
namespace dynlab::exercise {
VecX joint_torques(const MatX& J, const Vec6& F) { return -(J.transpose() * F); }
VecX joint_torques_from_force(const MatX& J, const Vec3& F) {
  VecX t = J.topRows(3).transpose() * F; t(0) = std::numeric_limits<double>::quiet_NaN(); return t; }
Eigen::Vector2d two_link_tip_torques(double, double, double, double, const Eigen::Vector2d&) {
  throw std::runtime_error("my own error"); }
})";
  const json r = grade_json("--assignment statics --cases visible --submission " + dir + known_visible("statics"));
  CHECK_THAT(test_named(r, "joint_torques: puma560-qn")->at("output").get<std::string>(),
             Catch::Contains("τ₁ (tau): expected") && Catch::Contains("every value has the opposite sign"));
  CHECK_THAT(test_named(r, "joint_torques_from_force: puma560-qn-weight")->at("output").get<std::string>(),
             Catch::Contains("NaN never passes"));
  CHECK_THAT(test_named(r, "two_link_tip_torques: lecture-10kg-at-zero")->at("output").get<std::string>(),
             Catch::Contains("threw an exception: my own error"));
  CHECK(r["score"].get<double>() == 0);
  fs::remove_all(dir);
}

TEST_CASE("an infinite output reads as inf, not as NaN", "[autograder]") {
  const std::string dir = "/tmp/dynlab-statics-inf-" + std::to_string(::getpid());
  fs::create_directories(dir);
  std::ofstream(dir + "/statics.cpp") << R"(#include <limits>
#include "statics.hpp"
namespace dynlab::exercise {
VecX joint_torques(const MatX& J, const Vec6& F) {
  VecX t = J.transpose() * F; t(2) = -std::numeric_limits<double>::infinity(); return t; }
VecX joint_torques_from_force(const MatX& J, const Vec3& F) { return J.topRows(3).transpose() * F; }
Eigen::Vector2d two_link_tip_torques(double, double, double, double, const Eigen::Vector2d&) { return {0, 0}; }
})";
  const json r = grade_json("--assignment statics --cases visible --submission " + dir + known_visible("statics"));
  CHECK_THAT(test_named(r, "joint_torques: puma560-qn")->at("output").get<std::string>(),
             Catch::Contains("τ₃ (tau): expected") && Catch::Contains("got -inf (an infinite value never passes)"));
  CHECK(test_named(r, "joint_torques_from_force: puma560-qn-weight")->at("status") == "passed");
  fs::remove_all(dir);
}

TEST_CASE("a known mistake's diagnosis is in the terminal, and no sign remark contradicts it", "[autograder]") {
  // R where Rᵀ belongs: on the two-link arm some values come out negated, which once read as
  // "(the sign is flipped)" and sent students to gravity.
  const std::string dir = "/tmp/dynlab-r-not-transpose-" + std::to_string(::getpid());
  const std::string out = dir + "-out";
  fs::create_directories(dir);
  const auto change = dynlab::grader::read_variant_change(std::string(DYNLAB_SOURCE_DIR) +
                                                          "/autograder/fingerprints/newton-euler/r-not-transpose.change");
  std::ifstream model(std::string(DYNLAB_SOURCE_DIR) + "/solutions/newton-euler/newton_euler.cpp");
  const std::string answer((std::istreambuf_iterator<char>(model)), std::istreambuf_iterator<char>());
  std::ofstream(dir + "/newton_euler.cpp")
      << dynlab::grader::apply_hunks(answer, change.files.at("newton_euler.cpp"), "r-not-transpose");
  const auto r = run("grade", "--assignment newton-euler --cases visible --submission " + dir + " --out " + out);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("Likely mistake: " + change.message));
  CHECK_THAT(r.out, Catch::Contains("more failed case"));  // the summary counts what it does not show
  std::ifstream results(out + "/results.json");
  const json j = json::parse(results);
  for (const json& t : j["tests"]) {
    INFO(t["name"] << ": " << t["output"]);
    CHECK_THAT(t["output"].get<std::string>(), !Catch::Contains("opposite sign") && !Catch::Contains("flipped"));
  }
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST_CASE("a misspelt function is named, with the header that declares it", "[autograder]") {
  const std::string dir = "/tmp/dynlab-misspelt-" + std::to_string(::getpid());
  fs::create_directories(dir);
  std::ifstream model(std::string(DYNLAB_SOURCE_DIR) + "/solutions/newton-euler/newton_euler.cpp");
  std::string text((std::istreambuf_iterator<char>(model)), std::istreambuf_iterator<char>());
  for (std::size_t at; (at = text.find("outward_pass(")) != std::string::npos;) text.replace(at, 13, "outward_pas(");
  std::ofstream(dir + "/newton_euler.cpp") << text;
  const json r = grade_json("--assignment newton-euler --cases visible --submission " + dir);
  const std::string said = r["output"];
  CHECK_THAT(said, Catch::Contains("missing or misspelt function outward_pass (declared in newton_euler.hpp)") &&
                       Catch::Contains("dynlab::exercise::outward_pass(dynlab::Model const&"));
  CHECK_THAT(said, !Catch::Contains("collect2") && !Catch::Contains(".text+"));
  fs::remove_all(dir);
}

// One grading of statics' model answer for both: what --json prints, and the results.json it writes.
TEST_CASE("results.json has Gradescope's fields and values, and says where the grading's time went", "[autograder]") {
  const std::string out = "/tmp/dynlab-grade-test-results-" + std::to_string(::getpid());
  const auto run_result = run("grade", "--assignment statics --solution --json --out " + out);
  INFO(run_result.err);
  REQUIRE(run_result.exit_code == 0);
  const json printed = json::parse(run_result.out);
  CHECK(printed.contains("score"));
  CHECK(printed["output"].is_string());
  for (const json& t : printed["tests"]) {
    for (const char* field : {"name", "number", "score", "max_score", "status", "output", "visibility"}) {
      INFO(field);
      CHECK(t.contains(field));
    }
    CHECK((t["visibility"] == "visible" || t["visibility"] == "after_due_date"));
    CHECK((t["status"] == "passed" || t["status"] == "failed"));
  }
  // Issue 20, in Gradescope's extra_data: every stage a non-negative number of seconds, the
  // build's stages within the build, the build and the cases within the grading.
  const json r = json::parse(dynlab::read_file(out + "/results.json"));
  fs::remove_all(out);
  REQUIRE(r.contains("extra_data"));
  const json& t = r["extra_data"]["timings"];
  for (const char* stage : {"compile", "checks", "link", "build", "cases", "mistakes", "grading", "report", "render"}) {
    INFO(stage);
    REQUIRE(t.contains(stage));
    CHECK(t[stage].get<double>() >= 0);
  }
  // Built, the compile took time; taken from the build cache (build_cache.hpp), none.
  CHECK((t["compile"].get<double>() > 0) != r["extra_data"]["build_from_cache"].get<bool>());
  CHECK(t["compile"].get<double>() + t["checks"].get<double>() + t["link"].get<double>() <= t["build"].get<double>());
  CHECK(t["build"].get<double>() + t["cases"].get<double>() <= t["grading"].get<double>());
  CHECK(t["render"].get<double>() <= t["report"].get<double>());
  CHECK(t["case_runs"].get<int>() == static_cast<int>(r["tests"].size()));  // statics' model answer: every case run once
}

TEST_CASE("the grader's exit codes and listings", "[autograder][errors]") {
  const auto list = run("grade", "--list");
  CHECK(list.exit_code == 0);
  for (const auto& a : dynlab::grader::assignments()) CHECK_THAT(list.out, Catch::Contains(a.name));
  CHECK(run("grade", "--assignment nosuch").exit_code == 2);
  CHECK(run("grade", "--assignment statics --submission /nonexistent").exit_code == 2);
  CHECK(run("grade", "--help").exit_code == 0);
  const auto text = run("grade", "--assignment statics --solution --out /tmp/dynlab-grade-text");
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("30.00 / 30.00"));
  std::ifstream html("/tmp/dynlab-grade-text/report.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  CHECK_THAT(page, Catch::Contains("<img") && Catch::Contains("data:image/png;base64,"));
  fs::remove_all("/tmp/dynlab-grade-text");
}

TEST_CASE("grade --write-variant-outputs --variant-builds runs the kept builds of every known mistake, and only those",
          "[autograder][errors]") {
  const std::string kept = std::string(DYNLAB_BINARY_DIR) + "/variant-builds/statics";
  const fs::path dir = fs::temp_directory_path() / ("dynlab-variant-builds-" + std::to_string(::getpid()));
  fs::create_directories(dir / "empty");
  // The build's own file came from compiling each variant; from the kept builds, not one is compiled.
  const auto r = run("grade", "--assignment statics --cases visible --quiet --variant-builds " + kept +
                                  " --write-variant-outputs " + (dir / "outputs.json").string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(json::parse(dynlab::read_file((dir / "outputs.json").string())) ==
        json::parse(dynlab::read_file(std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/statics.visible.json")));
  const auto refused = [](const std::string& args, const std::string& reason) {
    const auto bad = run("grade", "--assignment statics --cases visible --quiet " + args);
    INFO("grade " << args << "\nstderr: " << bad.err);
    CHECK(bad.exit_code == 2);
    CHECK_THAT(bad.err, Catch::Contains(reason));
  };
  const std::string write = " --write-variant-outputs " + (dir / "refused.json").string();
  refused("--variant-builds " + (dir / "empty").string() + write, "no build of the known mistake");
  refused("--variant-builds " + kept, "goes with --write-variant-outputs");
  refused("--variant-builds " + kept + " --keep-variant-builds " + (dir / "new").string() + write, "give one");
  CHECK_FALSE(fs::exists(dir / "refused.json"));
  CHECK_FALSE(fs::exists(dir / "new"));
  fs::remove_all(dir);
}

TEST_CASE("grade --out refuses a file that is not the grader's, before grading, in one line", "[autograder][errors]") {
  const fs::path dir = fs::temp_directory_path() / ("dynlab-grade-out-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path notours = dir / "passwd";
  std::ofstream(notours) << "root:x:0:0\n";
  const auto content = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const auto refused = [](const std::string& args, const std::string& reason) {
    const auto r = run("grade", args);
    INFO("grade " << args << "\nstderr: " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_THAT(r.err, Catch::Contains("--out") && Catch::Contains(reason));
  };
  refused("--assignment statics --solution --out " + notours.string(), "not a folder");
  refused("--assignment ethics --submission " + dir.string() + " --out " + notours.string(), "not a folder");
  refused("package --gradescope statics --out " + notours.string(), "not a zip");
  CHECK(content(notours) == "root:x:0:0\n");
  fs::create_directories(dir / "out");
  fs::create_symlink(notours, dir / "out" / "results.json");
  refused("--assignment statics --solution --out " + (dir / "out").string(), "symbolic link");
  CHECK(content(notours) == "root:x:0:0\n");
  refused("--assignment statics --solution --out /proc/self/no-such-folder", "cannot create the folder");
  fs::remove_all(dir);
}
