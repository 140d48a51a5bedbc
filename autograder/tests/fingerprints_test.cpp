// Mistake fingerprints: for every assignment with stored wrong variants, each variant graded as a
// submission is recognised by its own sentence, once, and by no other variant's; the model
// answer's outputs never match a variant; a sample with several mistakes at once gets no wrong
// single-mistake claim. Each assignment's variants are built once for the whole test binary, and
// graded as submissions with those builds (GradeOptions::prebuilt), not built a second time, and
// each grading's cases run once, diagnosed by the course's and the bundle's known mistakes. On the
// visible cases the variants' outputs are the ones the build stored (grade --write-variant-outputs,
// the file the student bundle ships), so they are not run a second time either; on the hidden cases
// this test runs them itself. The same builds, graded with the unpacked student bundle's cases and
// known mistakes' outputs, get the course grader's diagnosis (every mistake of every assignment).
// Every assignment keeps variants; the named mistakes (gravity sign, missing centripetal
// term, R for Rᵀ, COM in the wrong frame, degrees, motor inertia, J for Jᵀ) are among them.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/grader/build.hpp"
#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/cases.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/grade.hpp"
#include "dynlab/util/files.hpp"
#include "test_paths.hpp"

using namespace dynlab::grader;
namespace fs = std::filesystem;

namespace {

const std::string source = DYNLAB_SOURCE_DIR;

Limits test_limits() {
  Limits limits;
  limits.drop_privileges = false;
  return limits;
}

CaseSet case_set(const Assignment& a, const std::string& set) {
  return read_cases(toolchain().cases_dir + "/" + a.name + "/" + set + ".xml");
}

/// One cache per assignment for the whole test binary, with the variants' builds the build kept
/// (grade --write-variant-outputs --keep-variant-builds, build/variant-builds): write_variant and
/// build_submission, as a grading's cache builds them, run once per build, not again here.
FingerprintCache& shared_cache(const Assignment& a) {
  static std::map<std::string, std::unique_ptr<FingerprintCache>> caches;
  std::unique_ptr<FingerprintCache>& cache = caches[a.name];
  if (!cache) {
    cache = std::make_unique<FingerprintCache>(a, test_limits());
    cache->use_builds(std::string(DYNLAB_BINARY_DIR) + "/variant-builds/" + a.name);
  }
  return *cache;
}

/// The variants' outputs on the visible cases as the build wrote them (build/variant-outputs), loaded
/// once per assignment: what the Gradescope image and the student bundle diagnose from.
FingerprintCache& stored_visible(const Assignment& a) {
  static std::map<std::string, std::unique_ptr<FingerprintCache>> caches;
  std::unique_ptr<FingerprintCache>& cache = caches[a.name];
  if (!cache) {
    cache = std::make_unique<FingerprintCache>(a, test_limits());
    cache->load(std::string(DYNLAB_BINARY_DIR) + "/variant-outputs/" + a.name + ".visible.json");
  }
  return *cache;
}

/// The assignments that keep variants, with them.
std::vector<std::pair<const Assignment*, std::vector<Fingerprint>>> with_variants() {
  std::vector<std::pair<const Assignment*, std::vector<Fingerprint>>> out;
  for (const Assignment& a : assignments())
    if (auto v = fingerprints(a); !v.empty()) out.emplace_back(&a, std::move(v));
  return out;
}

/// submission graded on `visible` with the known mistakes of `cache`. prebuilt: the submission's
/// build when the cache already made it (a known variant), so it is built once.
GradeResult graded(const Assignment& a, const std::string& submission, const CaseSet& visible,
                   FingerprintCache& cache, const BuildResult* prebuilt) {
  GradeOptions options;
  options.limits = test_limits();
  options.fingerprints = &cache;
  options.prebuilt = prebuilt;
  GradeResult g = grade_submission(a, submission, {visible}, options);
  INFO(g.build.stage << ": " << g.build.message);
  REQUIRE(g.build.ok);
  return g;
}

/// A known variant graded on the visible cases with its build from shared_cache, before any
/// diagnosis: the cases run once per variant for the test binary. The diagnosis is added to copies
/// of it (add_likely_mistakes, the last step of grade_submission) with each grader's known mistakes.
const GradeResult& undiagnosed_grading(const Assignment& a, const Fingerprint& f) {
  static std::map<std::string, GradeResult> gradings;
  static std::map<std::string, std::unique_ptr<FingerprintCache>> no_outputs;  // variants listed, no outputs: no match
  const std::string key = a.name + "/" + f.name;
  if (const auto it = gradings.find(key); it != gradings.end()) return it->second;
  std::unique_ptr<FingerprintCache>& none = no_outputs[a.name];
  if (!none) {
    json names = json::array();
    for (const Fingerprint& v : fingerprints(a)) names.push_back(v.name);
    const ScratchDir dir("dynlab-no-outputs");
    const std::string file = dir.path + "/none.json";
    dynlab::write_file_atomically(file, json({{"assignment", a.name}, {"variants", names}, {"outputs", json::array()}}).dump());
    none = std::make_unique<FingerprintCache>(a, test_limits());
    none->load(file);
  }
  const BuildResult* built = shared_cache(a).build_of(f.name);
  REQUIRE(built);
  REQUIRE(built->ok);
  return gradings[key] = graded(a, f.name, case_set(a, "visible"), *none, built);
}

/// The grading of a known variant diagnosed with `known`'s outputs on `cases` (the cases it ran on,
/// or identical ones), as grade_submission diagnoses.
GradeResult diagnosed(const Assignment& a, const Fingerprint& f, const CaseSet& cases, FingerprintCache& known) {
  GradeResult g = undiagnosed_grading(a, f);
  add_likely_mistakes(a, {cases}, test_limits(), g, &known);
  return g;
}

/// The course grader's grading of a known variant on the visible cases, with the outputs the build
/// stored and the variant's build from shared_cache: made once per variant for the test binary, and
/// asked of by two sections (its sentence; the bundle's grader agreeing with it).
const GradeResult& course_grading(const Assignment& a, const Fingerprint& f) {
  static std::map<std::string, GradeResult> gradings;
  const std::string key = a.name + "/" + f.name;
  if (const auto it = gradings.find(key); it != gradings.end()) return it->second;
  return gradings[key] = diagnosed(a, f, case_set(a, "visible"), stored_visible(a));
}

/// The outputs of harness on each of cases (in one case server, as a grading runs them), by
/// function and case id; a case without outputs fails the test.
std::map<std::pair<std::string, std::string>, json> outputs_of(const std::string& harness, const CaseSet& cases) {
  std::map<std::string, std::vector<const Case*>> by_function;
  for (const Case& c : cases.cases) by_function[c.function].push_back(&c);
  std::vector<const Case*> list;  // grouped by function
  for (const auto& [function, of_function] : by_function) list.insert(list.end(), of_function.begin(), of_function.end());
  const std::vector<CaseOutcome> served = run_cases(harness, list, test_limits());
  REQUIRE(served.size() == list.size());
  std::map<std::pair<std::string, std::string>, json> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    INFO(harness << " " << list[k]->function << ": " << list[k]->id << ": " << served[k].reason);
    REQUIRE(served[k].has_outputs);
    out[{list[k]->function, list[k]->id}] = served[k].outputs;
  }
  return out;
}

std::string details_of(const GradeResult& g) {
  std::string all;
  for (const CaseResult& r : g.cases) all += r.details;
  return all;
}

/// Every case's details, one after another, of submission graded on the visible cases.
std::string graded_details(const Assignment& a, const std::string& submission,
                           const BuildResult* prebuilt = nullptr) {
  return details_of(graded(a, submission, case_set(a, "visible"), stored_visible(a), prebuilt));
}

/// The diagnosis of a grading: each case's id and tags (mistake:..., first-wrong:...) and every
/// "Likely mistake" sentence, in order.
std::vector<std::string> diagnosis(const GradeResult& g) {
  std::vector<std::string> out;
  for (const CaseResult& r : g.cases) {
    std::string line = r.function + " " + r.id + ":";
    for (const std::string& tag : r.tags) line += " " + tag;
    out.push_back(line);
    for (auto at = r.details.find("Likely mistake: "); at != std::string::npos;
         at = r.details.find("Likely mistake: ", at + 1))
      out.push_back(r.details.substr(at, r.details.find('\n', at) - at));
  }
  return out;
}

/// The student bundle's share/dynlab (its visible cases and the known mistakes' outputs on them),
/// unpacked once for the test binary from build/dynlab-student.tar.gz.
std::string unpacked_bundle_share() {
  static const ScratchDir dir("dynlab-bundle-share");  // removed when the test binary ends
  static const std::string share = [] {
    const std::string members = "dynlab-student/build/share/dynlab/cases dynlab-student/build/share/dynlab/variant-outputs";
    const std::string command =
        "tar -xzf " + std::string(DYNLAB_BINARY_DIR) + "/dynlab-student.tar.gz -C " + dir.path + " " + members;
    REQUIRE(std::system(command.c_str()) == 0);
    return dir.path + "/dynlab-student/build/share/dynlab";
  }();
  return share;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace

TEST_CASE("every exercise keeps variants that each name one mistake in a sentence", "[fingerprints]") {
  for (const Assignment& a : assignments()) {
    INFO(a.name);
    const auto variants = fingerprints(a);
    CHECK(variants.size() >= 2);
    for (const Fingerprint& f : variants) {
      INFO(f.name);
      CHECK(f.message.rfind("Your ", 0) == 0);
      CHECK(f.message.back() == '.');
    }
  }
}

TEST_CASE("the issue's named mistakes all have a variant", "[fingerprints]") {
  const std::map<std::string, std::set<std::string>> named = {
      {"newton-euler", {"gravity-sign", "missing-centripetal", "r-not-transpose", "com-wrong-frame", "degrees",
                        "motor-inertia"}},
      {"statics", {"j-not-transpose", "planar-j-not-transpose"}},  // the row/column swap of J
  };
  for (const auto& [assignment, names] : named) {
    std::set<std::string> kept;
    for (const Fingerprint& f : fingerprints(find_assignment(assignment))) kept.insert(f.name);
    for (const std::string& name : names) {
      INFO(assignment << "/" << name);
      CHECK(kept.count(name) == 1);
    }
  }
}

// One test case with sections, so that ctest runs them in one process and each assignment's
// variants are built once (the visible cases' outputs too), not once per section.
TEST_CASE("the fingerprints recognise each variant and never the model answer", "[fingerprints]") {
  SECTION("each variant graded as a submission is recognised by its own sentence") {
    for (const auto& [a, variants] : with_variants()) {
      for (const Fingerprint& f : variants) {
        INFO(a->name << "/" << f.name);
        // The variant as the cache built it (write_variant, build_submission): built once per suite.
        const std::string details = details_of(course_grading(*a, f));
        INFO(details);
        CHECK(occurrences(details, "Likely mistake: " + f.message) == 1);  // once per report
        for (const Fingerprint& other : variants)
          if (other.name != f.name) CHECK(details.find(other.message) == std::string::npos);
      }
    }
  }
  SECTION("each variant graded with the unpacked student bundle's data gets the course grader's diagnosis") {
    // The same build of each variant graded on the same visible cases, diagnosed twice: by the
    // course grader (with the outputs its setup stored: the variants built and run by grade
    // --write-variant-outputs) and as the bundle's grader does, from the bundle's visible cases and
    // the known mistakes' outputs it ships (no change, no solution). Both must name the same
    // mistakes on the same cases with the same sentences. The bundle's grader binary itself is
    // tried on statics' mistakes in student_bundle_test.cpp.
    const std::string share = unpacked_bundle_share();
    std::size_t graded_variants = 0;
    for (const auto& [a, variants] : with_variants()) {
      INFO(a->name);
      const std::string file = share + "/variant-outputs/" + a->name + ".json";
      const json shipped = json::parse(dynlab::read_file(file));
      for (const Fingerprint& f : variants) CHECK(shipped.at("messages").value(f.name, "") == f.message);
      FingerprintCache bundle(*a, test_limits());
      bundle.load(file);
      const CaseSet bundle_visible = read_cases(share + "/cases/" + a->name + "/visible.xml");
      // The bundle's visible cases are the course's, case for case: graded with them, the same
      // build gives the same outputs, so the course's run of them is diagnosed with the bundle's
      // known mistakes rather than run a second time.
      const CaseSet course_visible = case_set(*a, "visible");
      REQUIRE(bundle_visible.cases.size() == course_visible.cases.size());
      for (std::size_t k = 0; k < course_visible.cases.size(); ++k) {
        const Case &ours = course_visible.cases[k], &shipped_case = bundle_visible.cases[k];
        INFO(ours.function << ": " << ours.id);
        CHECK(shipped_case.id == ours.id);
        CHECK(shipped_case.function == ours.function);
        CHECK(shipped_case.weight == ours.weight);
        CHECK(shipped_case.note == ours.note);
        CHECK(shipped_case.inputs == ours.inputs);
        CHECK(shipped_case.expected == ours.expected);
      }
      for (const Fingerprint& f : variants) {
        INFO(f.name);
        const std::vector<std::string> course = diagnosis(course_grading(*a, f));
        const std::vector<std::string> local = diagnosis(diagnosed(*a, f, bundle_visible, bundle));
        CHECK(local == course);
        CHECK(std::count_if(course.begin(), course.end(), [&](const std::string& line) {
                return line.find("mistake:" + f.name) != std::string::npos;
              }) >= 1);
        ++graded_variants;
      }
    }
    CHECK(graded_variants >= 37);  // every known mistake of every assignment
  }
  SECTION("the model answer's outputs match no variant on any case") {
    // What add_likely_mistakes would ask of a failed case, asked of every case with the model
    // answer's outputs (its harness, built with the grader): no variant may claim them. The
    // hidden cases' variant outputs are computed here, by the variants this test built (each
    // variant's case servers, as a batch's prepare runs them).
    for (const auto& [a, variants] : with_variants()) {
      const std::string harness = toolchain().bin_dir + "/harness-" + a->name + "-solution";
      for (const std::string set : {"visible", "hidden"}) {
        const CaseSet cases = case_set(*a, set);
        FingerprintCache& known = set == "visible" ? stored_visible(*a) : shared_cache(*a);
        if (set == "hidden") known.prepare({cases});
        const auto model = outputs_of(harness, cases);
        for (const Case& c : cases.cases) {
          INFO(a->name << " " << set << " " << c.function << ": " << c.id);
          std::string claimed;
          for (const Fingerprint* f : known.matches(c, model.at({c.function, c.id}))) claimed += f->name + " ";
          CHECK(claimed.empty());
        }
      }
    }
  }
  SECTION("a sample with three mistakes gets no false single-mistake claim") {
    const Assignment& a = find_assignment("newton-euler");
    const std::string details = graded_details(a, std::string(DYNLAB_BINARY_DIR) + "/samples/newton-euler/typical-mistakes");
    INFO(details);
    // Its mistakes: gravity's sign, the missing ω×(ω×P) term, R for Rᵀ in the inward pass. Only the
    // first two have variants (the R variant is the outward pass's), so any claim must be one of them.
    for (const Fingerprint& f : fingerprints(a))
      if (f.name != "gravity-sign" && f.name != "missing-centripetal") CHECK(details.find(f.message) == std::string::npos);
  }
}

TEST_CASE("the variants' builds are kept only in a new folder, and a missing one is no build", "[fingerprints]") {
  const Assignment& a = find_assignment("statics");
  const ScratchDir dir("dynlab-kept-builds");
  FingerprintCache keeping(a, test_limits());
  CHECK_THROWS_WITH(keeping.keep_builds(dir.path), Catch::Contains(dir.path) && Catch::Contains("already there"));
  FingerprintCache using_none(a, test_limits());
  using_none.use_builds(dir.path);
  const BuildResult* built = using_none.build_of(fingerprints(a).front().name);
  REQUIRE(built);
  CHECK_FALSE(built->ok);
}

TEST_CASE("the known mistakes' outputs, saved once, diagnose without building a variant", "[fingerprints]") {
  const Assignment& a = find_assignment("statics");
  const std::vector<Fingerprint> variants = fingerprints(a);
  REQUIRE(variants.size() >= 2);
  const CaseSet visible = case_set(a, "visible");
  const Case& c = visible.cases.front();
  // A file as save() writes it, but with made-up outputs for the first variant: a match can come
  // only from the file, since the variant itself, if built and run, would give its own outputs.
  json made_up = c.expected;
  for (auto& [key, value] : made_up.items())
    if (value.is_array())
      for (json& x : value) x = x.get<double>() + 1000;
  json names = json::array();
  for (const Fingerprint& f : variants) names.push_back(f.name);
  const json file = {{"assignment", a.name},
                     {"variants", names},
                     {"outputs", {{{"variant", variants[0].name}, {"function", c.function}, {"case", c.id}, {"outputs", made_up}}}}};
  const fs::path path = fs::temp_directory_path() / ("dynlab-known-mistakes-" + std::to_string(::getpid()) + ".json");
  dynlab::write_file_atomically(path.string(), file.dump());
  FingerprintCache cache(a, test_limits());
  cache.load(path.string());
  const auto found = cache.matches(c, made_up);
  REQUIRE(found.size() == 1);
  CHECK(found[0]->name == variants[0].name);
  CHECK(cache.matches(c, c.expected).empty());  // the right answer is no mistake
  SECTION("a file for other variants, or another assignment, is refused naming the file") {
    json other = file;
    other["variants"] = json::array({"no-such-variant"});
    dynlab::write_file_atomically(path.string(), other.dump());
    FingerprintCache fresh(a, test_limits());
    CHECK_THROWS_WITH(fresh.load(path.string()), Catch::Contains(path.string()) && Catch::Contains("other variants"));
    other = file;
    other["assignment"] = "newton-euler";
    dynlab::write_file_atomically(path.string(), other.dump());
    CHECK_THROWS_WITH(fresh.load(path.string()), Catch::Contains("not the variants' outputs for statics"));
  }
  fs::remove(path);
}
