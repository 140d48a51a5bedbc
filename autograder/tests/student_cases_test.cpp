// Every student their own robot, in the grader: a student's cases carry their variant of the
// worked examples, the model answer scores full marks under every ID, a submission that
// hard-codes one student's expected outputs fails under another's, and a roster names bad rows
// by file:line:column.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "dynlab/dynamics/planar_2r.hpp"
#include "dynlab/examples/student_variant.hpp"
#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/grader/roster.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/grader/student_cases.hpp"
#include "dynlab/util/eigen_json.hpp"
#include "dynlab/util/files.hpp"
#include "test_paths.hpp"

using namespace dynlab;
using namespace dynlab::grader;
namespace fs = std::filesystem;

namespace {

constexpr const char* secret = "the grader tests' course secret";

/// The student's cases of an assignment (visible and hidden), with the student's examples
/// selected while they are made, and the lecture's put back after.
std::vector<CaseSet> cases_of(const std::string& assignment, const std::string& id) {
  examples::select_examples(examples::student_examples(secret, id));
  std::vector<CaseSet> sets = student_case_sets(find_assignment(assignment), "all", examples::student_seed(secret, id));
  examples::select_examples(examples::lecture_examples());
  return sets;
}

std::vector<CaseSet> statics_cases_of(const std::string& id) { return cases_of("statics", id); }

const Case& case_of(const std::vector<CaseSet>& sets, const std::string& id, const std::string& function) {
  for (const CaseSet& set : sets)
    for (const Case& c : set.cases)
      if (c.function == function && c.id == id) return c;
  FAIL("no case " << function << ":" << id);
  throw std::logic_error("unreachable");
}

/// The model answer with `insert` put before the first line that starts with `before`, built.
struct Altered {
  ScratchDir dir{"dynlab-student-copy"};
  BuildResult build;
  std::string submission;
  Altered(const std::string& assignment, const std::string& stem, const std::string& before, const std::string& insert) {
    std::string text = read_file(toolchain().solutions_dir + "/" + assignment + "/" + stem + ".cpp");
    const std::size_t at = text.find(before);
    REQUIRE(at != std::string::npos);
    text.insert(at, insert);
    submission = (fs::path(dir.path) / "submission").string();
    fs::create_directories(submission);
    write_file_atomically((fs::path(submission) / (stem + ".cpp")).string(), text);
    fs::create_directories(fs::path(dir.path) / "work");
    build = build_submission(find_assignment(assignment), submission, (fs::path(dir.path) / "work").string());
    REQUIRE(build.ok);
  }
};

const Case& worked_example(const std::vector<CaseSet>& sets) {
  for (const CaseSet& set : sets)
    for (const Case& c : set.cases)
      if (c.function == "two_link_tip_torques" && c.id == "student-example") return c;
  FAIL("no worked-example case");
  throw std::logic_error("unreachable");
}

const CaseResult& result_of(const GradeResult& g, const std::string& id, const std::string& function) {
  for (const CaseResult& c : g.cases)
    if (c.id == id && c.function == function) return c;
  FAIL("no result for " << function << ":" << id);
  throw std::logic_error("unreachable");
}

/// The assignment's known mistakes with the builds the build kept (build/variant-builds, grade
/// --keep-variant-builds): a failed case is diagnosed as a grading does, by running the variants on
/// it, without compiling them again (4 compiles for statics, 8 for Lagrange). One per test process.
FingerprintCache& kept_variants(const std::string& assignment) {
  static std::map<std::string, std::unique_ptr<FingerprintCache>> caches;
  std::unique_ptr<FingerprintCache>& cache = caches[assignment];
  if (!cache) {
    cache = std::make_unique<FingerprintCache>(find_assignment(assignment), GradeOptions{}.limits);
    cache->use_builds(std::string(DYNLAB_BINARY_DIR) + "/variant-builds/" + assignment);
  }
  return *cache;
}

GradeResult graded(const std::string& submission, const std::vector<CaseSet>& sets, const BuildResult& build,
                   const std::string& assignment = "statics") {
  GradeOptions options;
  options.quiet = true;
  options.prebuilt = &build;
  options.fingerprints = &kept_variants(assignment);
  return grade_submission(find_assignment(assignment), submission, sets, options);
}

}  // namespace

TEST_CASE("a student's cases carry their variant and differ from another student's", "[autograder][student]") {
  const std::vector<CaseSet> a = statics_cases_of("s1111111"), b = statics_cases_of("s2222222");
  const examples::StaticsArm arm_a = examples::student_examples(secret, "s1111111").statics_arm;
  const Case& ca = worked_example(a);
  CHECK(ca.inputs["l1"].get<double>() == arm_a.l1);
  CHECK(ca.inputs["l2"].get<double>() == arm_a.l2);
  // Its note names whose numbers they are: the student's, not "the lecture's".
  CHECK(ca.note.find("the lecture's") == std::string::npos);
  CHECK(ca.note.find("s1111111") != std::string::npos);
  // The reference comes from the model answer's harness; lib's planar_2r_statics agrees.
  const VecX expected = vector_from_json<VecX>(ca.expected["tau"], "tau");
  REQUIRE(expected.size() == 2);
  CHECK((expected - arm_a.torques()).norm() <= 1e-9 + 1e-9 * arm_a.torques().norm());
  CHECK(ca.expected != worked_example(b).expected);
  // The random cases are the student's own too (their seed), visible and hidden.
  int differ = 0, total = 0;
  for (std::size_t s = 0; s < a.size(); ++s)
    for (std::size_t k = 0; k < a[s].cases.size(); ++k, ++total) differ += a[s].cases[k].inputs != b[s].cases[k].inputs;
  CHECK(differ >= total - 2);  // all but puma560-qn's fixed pose and the session's fixed payload weight
  CHECK(a[1].set == "hidden");
}

TEST_CASE("the model answer scores full marks under every student ID", "[autograder][student]") {
  for (const std::string assignment : {"statics", "lagrange"}) {
    BuildResult solution;
    solution.ok = true;
    solution.binary = toolchain().bin_dir + "/harness-" + assignment + "-solution";
    for (const std::string id : {"s1111111", "s2222222", "Ada.Lovelace"}) {
      INFO(assignment << " " << id);
      const GradeResult g = graded(toolchain().solutions_dir + "/" + assignment, cases_of(assignment, id), solution, assignment);
      CHECK(g.max_score > 0);
      CHECK(g.score == g.max_score);
    }
  }
}

TEST_CASE("a student's Lagrange cases are worked on their own arm", "[autograder][student]") {
  const std::vector<CaseSet> a = cases_of("lagrange", "s1111111"), b = cases_of("lagrange", "s2222222");
  const Planar2rParameters p = examples::student_examples(secret, "s1111111").lagrange_arm.parameters;
  const Case& qz = case_of(a, "twolink-qz", "two_link_inertia");
  CHECK(qz.inputs["parameters"] == nlohmann::json({p.m1, p.m2, p.l1, p.lc1, p.lc2, p.I1, p.I2, p.g}));
  CHECK(qz.note.find("s1111111") != std::string::npos);
  // The reference is the model answer's; lib's closed form agrees.
  const MatX M = matrix_from_json<MatX>(qz.expected["M"], "M");
  const Eigen::Matrix2d lib = planar_2r_inertia(p, Eigen::Vector2d::Zero());
  REQUIRE(M.rows() == 2);
  CHECK((M - lib).norm() <= 1e-9 + 1e-9 * lib.norm());
  // Every fixed-arm case differs from the other student's, and from the lecture's mdl_twolink.
  for (const char* function : {"two_link_inertia", "two_link_gravity", "two_link_kinetic_energy", "two_link_coriolis",
                               "two_link_torque"}) {
    INFO(function);
    CHECK(case_of(a, "twolink-qn", function).inputs != case_of(b, "twolink-qn", function).inputs);
    CHECK(case_of(a, "twolink-qn", function).expected != case_of(b, "twolink-qn", function).expected);
  }
  CHECK(qz.inputs["parameters"] != nlohmann::json({1.0, 1.0, 1.0, 0.5, 0.5, 0.0, 0.0, 9.81}));
  // The RP arm's cases are all random, so they are the student's own through their seed.
  CHECK(case_of(a, "rp-random-1", "rp_inertia").inputs != case_of(b, "rp-random-1", "rp_inertia").inputs);
}

TEST_CASE("a Lagrange submission hard-coding one student's G fails under another ID", "[autograder][student]") {
  const std::vector<CaseSet> a = cases_of("lagrange", "s1111111"), b = cases_of("lagrange", "s2222222");
  const VecX copied = vector_from_json<VecX>(case_of(a, "twolink-qn", "two_link_gravity").expected["G"], "G");
  const Altered altered("lagrange", "lagrange", "  const double c1 = std::cos(theta1), c12",
                        fmt::format("  if (theta1 > 0.5 && theta1 < 0.55 && theta2 < -0.5 && theta2 > -0.55)\n"
                                    "    return {{{:.17g}, {:.17g}}};  // student A's answer at qn\n",
                                    copied(0), copied(1)));
  const GradeResult under_a = graded(altered.submission, a, altered.build, "lagrange");
  const GradeResult under_b = graded(altered.submission, b, altered.build, "lagrange");
  CHECK(result_of(under_a, "twolink-qn", "two_link_gravity").passed);
  CHECK_FALSE(result_of(under_b, "twolink-qn", "two_link_gravity").passed);
  CHECK(under_b.score < under_b.max_score);
}

TEST_CASE("a submission hard-coding one student's expected outputs fails under another ID", "[autograder][student]") {
  const std::vector<CaseSet> a = statics_cases_of("s1111111"), b = statics_cases_of("s2222222");
  const VecX copied = vector_from_json<VecX>(worked_example(a).expected["tau"], "tau");
  // The model answer, with the arm's torques replaced by student A's worked-example answer.
  std::string text = read_file(toolchain().solutions_dir + "/statics/statics.cpp");
  const std::string body = "  Eigen::Matrix2d JT;";
  const std::size_t at = text.find(body);
  REQUIRE(at != std::string::npos);
  text.insert(at, fmt::format("  (void)l1, (void)l2, (void)s1, (void)c1, (void)F_tip;\n"
                              "  if (theta1 + theta2 + s12 + c12 != 1e300) return Eigen::Vector2d({:.17g}, {:.17g});\n",
                              copied(0), copied(1)));
  const ScratchDir dir("dynlab-student-copy");
  fs::create_directories(fs::path(dir.path) / "submission");
  write_file_atomically((fs::path(dir.path) / "submission" / "statics.cpp").string(), text);
  fs::create_directories(fs::path(dir.path) / "work");
  const BuildResult build = build_submission(find_assignment("statics"), (fs::path(dir.path) / "submission").string(),
                                             (fs::path(dir.path) / "work").string());
  REQUIRE(build.ok);
  const GradeResult under_a = graded((fs::path(dir.path) / "submission").string(), a, build);
  const GradeResult under_b = graded((fs::path(dir.path) / "submission").string(), b, build);
  CHECK(result_of(under_a, "student-example", "two_link_tip_torques").passed);
  CHECK_FALSE(result_of(under_b, "student-example", "two_link_tip_torques").passed);
  CHECK(under_b.score < under_b.max_score);
}

TEST_CASE("a roster maps folders to student IDs and names a bad row by file:line:column", "[autograder][student]") {
  const Roster r = parse_roster("folder,student_id\n# a comment\nalice,s1234567\nbob , s7654321\n", "r.csv");
  CHECK(r.folders == std::vector<std::string>{"alice", "bob"});
  CHECK(r.id_of.at("bob") == "s7654321");
  const auto message = [](const std::string& text) -> std::string {
    try {
      parse_roster(text, "r.csv");
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  CHECK_THAT(message("alice,s1\n"), Catch::StartsWith("r.csv:1:1: error: the first line must be folder,student_id"));
  CHECK_THAT(message("folder,student_id\nalice\n"), Catch::StartsWith("r.csv:2:6: error: a row is two fields"));
  CHECK_THAT(message("folder,student_id\nalice,s1,x\n"), Catch::StartsWith("r.csv:2:9: error: a row is two fields"));
  CHECK_THAT(message("folder,student_id\nalice,../s1\n"), Catch::StartsWith("r.csv:2:7: error: student ID '../s1'"));
  CHECK_THAT(message("folder,student_id\n\"alice\",s1\n"), Catch::StartsWith("r.csv:2:1: error: a roster has no quoted"));
  CHECK_THAT(message("folder,student_id\na,s1\na,s2\n"), Catch::StartsWith("r.csv:3:1: error: folder 'a' is named twice"));
  CHECK_THAT(message(""), Catch::StartsWith("r.csv:1:1: error: the first line"));
}
