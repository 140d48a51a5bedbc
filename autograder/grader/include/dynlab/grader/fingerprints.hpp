// Mistake fingerprints: known wrong variants of a model answer, each the model answer with one
// typical mistake, kept as that one change under autograder/fingerprints/<assignment>/<variant>.change
// (see variant_change.hpp) and applied to solutions/<assignment> when built. When a submission
// fails a case, its outputs are compared with each variant's outputs for the same case; a match
// (within the function's tolerances) names the likely mistake in the case's feedback.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dynlab/grader/grade.hpp"

namespace dynlab::grader {

struct Fingerprint {
  std::string name;     ///< the variant's name ("gravity-sign")
  std::string change;   ///< its .change file
  std::string message;  ///< one sentence, from the change's "Message: " line
};

/// The variants stored for an assignment (empty when it has none, as in the student bundle).
std::vector<Fingerprint> fingerprints(const Assignment& assignment);

/// Writes the variant's files (the model answer with its change applied) into dir (created).
/// Throws std::runtime_error when the change no longer applies to the model answer.
void write_variant(const Assignment& assignment, const Fingerprint& variant, const std::string& dir);

/// The assignment's model answer with the .change file at change_path applied: file name -> text.
/// Throws std::runtime_error when the change no longer applies to the model answer.
std::map<std::string, std::string> changed_solution(const Assignment& assignment, const std::string& change_path);

/// Writes the assignment's model answer with the .change file at change_path applied into dir
/// (created): a fingerprint's variant, or a sample submission (autograder/samples).
void write_changed_solution(const Assignment& assignment, const std::string& change_path, const std::string& dir);

/// Where the build keeps the variants' builds (build/variant-builds/<assignment>, written by
/// grade --write-variant-outputs --keep-variant-builds); a cache takes them from there by default.
std::string kept_variant_builds(const Assignment& assignment);

/// Where the variants live: autograder/fingerprints beside the cases folder.
std::string fingerprints_dir();

/// The student bundle's copy of the variants' outputs on the visible cases
/// (share/dynlab/variant-outputs/<assignment>.json), or "" when there is none.
std::string bundled_variant_outputs(const Assignment& assignment);

/// The variants' builds and outputs for one grading run: nothing is built until a failing case
/// needs it; the build folders are removed with the object. A variant's build that the build kept
/// (kept_variant_builds) is taken instead of compiled while its stamp (build_stamp.hpp) is
/// that of the current model answer, change and toolchain; a stale or missing one is built.
class FingerprintCache {
 public:
  FingerprintCache(const Assignment& assignment, const Limits& limits);
  ~FingerprintCache();
  FingerprintCache(const FingerprintCache&) = delete;
  FingerprintCache& operator=(const FingerprintCache&) = delete;

  /// The variants whose outputs for c match actual within the function's tolerances (and
  /// differ from the expected outputs).
  std::vector<const Fingerprint*> matches(const Case& c, const json& actual);

  /// Builds every variant and runs it on every case now: a batch does this once before it forks
  /// its grading processes, which then share the results instead of each rebuilding the
  /// variants for its first failing case.
  void prepare(const std::vector<CaseSet>& sets);

  /// The named variant's build (every variant is built first, if not yet); null for a name that
  /// is no variant. A test grading the variants themselves passes it as GradeOptions::prebuilt
  /// rather than building each variant a second time.
  const BuildResult* build_of(const std::string& variant_name);

  /// Writes every variant's outputs on the cases (prepare() first) to path, atomically: a
  /// Gradescope or PrairieLearn image computes them once at setup, and every grading loads them.
  void save(const std::vector<CaseSet>& sets, const std::string& path);

  /// Builds the variants in dir/<variant> (dir created here, 0700; an existing one is refused) and
  /// keeps them there: the build keeps its builds for the tests that grade the variants (use_builds).
  void keep_builds(const std::string& dir);

  /// Takes the variants' builds from a folder keep_builds filled: nothing is compiled afterwards.
  /// A build that is missing there or stale (its stamp not that of the current model answer,
  /// change and toolchain) is no build: not ok, its message says which.
  void use_builds(const std::string& dir);

  /// Takes each variant's build from dir/<variant> while it is current, and builds the others
  /// as without it (a new cache prefers kept_variant_builds when that folder is there).
  void prefer_builds(const std::string& dir);

  /// How many of the variants' builds were taken from a kept folder rather than compiled.
  std::size_t builds_taken() const;

  /// Takes the variants' outputs from a file save() wrote: nothing is built or run afterwards.
  /// Throws std::runtime_error naming the file when it is not for this assignment's variants.
  void load(const std::string& path);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Appends "Likely mistake: ..." to the details of each failed case whose outputs match a variant's, each sentence at most once per report. Does
/// nothing (builds nothing) when every case passed, the build failed or there are no variants.
/// shared: a cache of the same assignment's variants to reuse (null: a fresh one).
void add_likely_mistakes(const Assignment& assignment, const std::vector<CaseSet>& sets, const Limits& limits,
                         GradeResult& result, FingerprintCache* shared = nullptr);

}  // namespace dynlab::grader
