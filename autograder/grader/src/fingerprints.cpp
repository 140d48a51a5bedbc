#include "dynlab/grader/fingerprints.hpp"

#include "dynlab/grader/case_server.hpp"
#include "dynlab/grader/confinement.hpp"
#include "dynlab/grader/build_stamp.hpp"
#include "dynlab/grader/variant_change.hpp"
#include "dynlab/util/files.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>
#include <tuple>

namespace fs = std::filesystem;

namespace dynlab::grader {

std::string fingerprints_dir() {
  return (fs::path(toolchain().cases_dir).parent_path() / "fingerprints").string();
}

std::string bundled_variant_outputs(const Assignment& a) {
  const fs::path file = fs::path(toolchain().cases_dir).parent_path() / "variant-outputs" / (a.name + ".json");
  std::error_code ec;
  return fs::is_regular_file(file, ec) ? file.string() : std::string();
}

std::vector<Fingerprint> fingerprints(const Assignment& a) {
  std::vector<Fingerprint> out;
  std::error_code ec;
  const fs::path root = fs::path(fingerprints_dir()) / a.name;
  if (!fs::is_directory(root, ec)) return out;
  for (const auto& entry : fs::directory_iterator(root, ec)) {
    if (entry.path().extension() != ".change") continue;
    const VariantChange change = read_variant_change(entry.path().string());
    out.push_back({entry.path().stem().string(), entry.path().string(), change.message});
  }
  std::sort(out.begin(), out.end(), [](const Fingerprint& x, const Fingerprint& y) { return x.name < y.name; });
  return out;
}

void write_variant(const Assignment& a, const Fingerprint& f, const std::string& dir) {
  write_changed_solution(a, f.change, dir);
}

std::map<std::string, std::string> changed_solution(const Assignment& a, const std::string& change_path) {
  const VariantChange change = read_variant_change(change_path);
  for (const auto& [file, hunks] : change.files)
    if (std::find(a.files().begin(), a.files().end(), file) == a.files().end())
      throw std::runtime_error(change_path + ": changes " + file + ", which is not a file of " + a.name);
  std::map<std::string, std::string> out;
  for (const std::string& file : a.files()) {
    const std::string model = read_file((fs::path(toolchain().solutions_dir) / a.name / file).string());
    const auto it = change.files.find(file);
    out[file] = it == change.files.end() ? model : apply_hunks(model, it->second, change_path);
  }
  return out;
}

void write_changed_solution(const Assignment& a, const std::string& change_path, const std::string& dir) {
  const std::map<std::string, std::string> files = changed_solution(a, change_path);
  fs::create_directories(dir);
  for (const auto& [file, text] : files) write_file_atomically((fs::path(dir) / file).string(), text);
}

std::string kept_variant_builds(const Assignment& a) {
  return (fs::path(toolchain().bin_dir).parent_path() / "variant-builds" / a.name).string();
}

struct FingerprintCache::State {
  const Assignment& assignment;
  Limits limits;
  std::vector<Fingerprint> variants;
  bool built = false;
  bool loaded = false;  // the outputs came from a file (load): nothing is built or run
  std::vector<BuildResult> builds;  // parallel to variants
  std::vector<std::string> scratch;  // the folders this object made and removes
  std::string kept;  // keep_builds: the builds stay in kept/<variant>, not removed with the object
  // prefer_builds (by default the build's own, kept_variant_builds): each variant's build is taken
  // from preferred/<variant> while its stamp is current, else built as without it.
  std::string preferred;
  std::size_t taken = 0;  // of builds: taken from preferred, not compiled
  // (variant, function, case id) -> outputs or null: an assignment's functions share case ids
  // ("puma560-qn" is an outward_pass, an inward_pass and an rne case).
  std::map<std::tuple<std::size_t, std::string, std::string>, json> outputs;

  State(const Assignment& a, const Limits& l) : assignment(a), limits(l), variants(fingerprints(a)) {
    std::error_code ec;
    if (!variants.empty() && fs::is_directory(kept_variant_builds(a), ec)) preferred = kept_variant_builds(a);
  }

  /// Variant k's build kept in dir/<variant>, when its stamp is that of the current model answer,
  /// change and toolchain; else a result that is not ok, saying why.
  BuildResult kept_build(std::size_t k, const std::string& dir) const {
    BuildResult b;
    const fs::path folder = fs::path(dir) / variants[k].name;
    b.binary = (folder / "harness").string();
    const std::string stamp_file = (folder / build_stamp_file).string();
    std::error_code ec;
    if (!fs::is_regular_file(b.binary, ec) || !fs::is_regular_file(stamp_file, ec)) {
      b.message = b.binary + ": not built (grade --write-variant-outputs --keep-variant-builds)";
      return b;
    }
    const std::string now =
        build_stamp(assignment, changed_solution(assignment, variants[k].change), folder.string());
    if (read_file(stamp_file) != now) {
      b.message = folder.string() + ": built from another model answer, change or toolchain than the current one";
      return b;
    }
    b.ok = true;
    return b;
  }

  /// Builds variant k in work_dir (its stamp written beside it when the build is kept).
  void build_one(std::size_t k, const std::string& work_dir) {
    const std::string source = work_dir + "/source";  // inside the 0700 folder
    write_variant(assignment, variants[k], source);
    builds[k] = build_submission(assignment, source, work_dir);
    if (!kept.empty() && builds[k].ok)
      write_file_atomically(work_dir + "/" + build_stamp_file,
                            build_stamp(assignment, changed_solution(assignment, variants[k].change), work_dir));
  }

  void build_all() {
    if (built || loaded) return;
    built = true;
    builds.resize(variants.size());
    std::vector<std::size_t> todo;  // the variants to compile
    std::vector<std::string> work_dirs(variants.size());
    for (std::size_t k = 0; k < variants.size(); ++k) {
      if (!preferred.empty()) {
        try {
          builds[k] = kept_build(k, preferred);
        } catch (const std::exception&) {
          builds[k] = BuildResult();  // an unreadable kept build is built again
        }
        if (builds[k].ok) {
          ++taken;
          continue;
        }
      }
      todo.push_back(k);
      if (kept.empty()) {
        work_dirs[k] = make_scratch_dir("dynlab-fingerprint", false);
        scratch.push_back(work_dirs[k]);
      } else {
        work_dirs[k] = kept + "/" + variants[k].name;
        fs::create_directory(work_dirs[k]);
      }
    }
    // Two builders: the variants are independent, and the machine is usually shared.
    std::atomic<std::size_t> next{0};
    const auto worker = [&] {
      for (std::size_t i; (i = next++) < todo.size();) {
        const std::size_t k = todo[i];
        try {
          build_one(k, work_dirs[k]);
        } catch (const Interrupted&) {
          builds[k].ok = false;
          next = todo.size();  // stop both builders; prepare() rethrows
        } catch (const std::exception&) {
          builds[k].ok = false;
        }
      }
    };
    std::thread helper(worker);
    worker();
    helper.join();
    if (stop_requested()) throw Interrupted();
  }

  const json& outputs_of(std::size_t k, const Case& c) {
    const auto key = std::make_tuple(k, c.function, c.id);
    const auto it = outputs.find(key);
    if (it != outputs.end()) return it->second;
    json out;  // null when the variant cannot run this case
    if (!loaded && builds[k].ok) {
      try {
        out = run_case(builds[k].binary, c, limits);
      } catch (const std::runtime_error&) {
      }
    }
    return outputs[key] = std::move(out);
  }

  /// Variant k's outputs on every case not known yet, in one case server (run_cases).
  void serve_all(std::size_t k, const std::vector<CaseSet>& sets) {
    if (loaded || !builds[k].ok) return;
    std::map<std::string, std::vector<const Case*>> by_function;
    for (const CaseSet& set : sets)
      for (const Case& c : set.cases)
        if (!outputs.count(std::make_tuple(k, c.function, c.id))) by_function[c.function].push_back(&c);
    std::vector<const Case*> cases;  // grouped by function
    for (const auto& [function, of_function] : by_function) cases.insert(cases.end(), of_function.begin(), of_function.end());
    std::vector<CaseOutcome> served;
    try {
      served = run_cases(builds[k].binary, cases, limits);
    } catch (const GraderOverloaded&) {
      return;  // outputs_of runs these cases one by one when they are asked for
    }
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (!served[i].grader_failed)
        outputs[std::make_tuple(k, cases[i]->function, cases[i]->id)] = served[i].has_outputs ? served[i].outputs : json();
  }
};

void FingerprintCache::prepare(const std::vector<CaseSet>& sets) {
  State& s = *state_;
  if (s.variants.empty()) return;
  s.build_all();
  // One variant's case server at a time: bubblewrap's inner process outlives its monitor as a zombie that the
  // machine's init reaps (slowly, in a container), and those zombies count against nobody's
  // process limit; from two threads they piled up until bubblewrap failed with EAGAIN.
  for (std::size_t k = 0; k < s.variants.size(); ++k) s.serve_all(k, sets);
}

const BuildResult* FingerprintCache::build_of(const std::string& variant_name) {
  State& s = *state_;
  s.build_all();
  for (std::size_t k = 0; k < s.variants.size(); ++k)
    if (s.variants[k].name == variant_name) return &s.builds[k];
  return nullptr;
}

void FingerprintCache::keep_builds(const std::string& dir) {
  if (!fs::path(dir).parent_path().empty()) fs::create_directories(fs::path(dir).parent_path());
  if (!fs::create_directory(dir))  // not ours to replace: refused as bad input (exit code 2)
    throw std::invalid_argument(dir + ": already there (the variants' builds go into a new folder)");
  fs::permissions(dir, fs::perms::owner_all);  // a variant is the model answer with one change
  state_->kept = fs::absolute(dir).string();  // the sandboxed compiler runs in each build folder
  state_->preferred.clear();  // every variant is built here
}

void FingerprintCache::use_builds(const std::string& dir) {
  State& s = *state_;
  s.built = true;
  s.builds.assign(s.variants.size(), BuildResult());
  for (std::size_t k = 0; k < s.variants.size(); ++k) {
    try {
      s.builds[k] = s.kept_build(k, dir);
    } catch (const std::exception& e) {  // unreadable: no build
      s.builds[k] = BuildResult();
      s.builds[k].message = e.what();
    }
    s.taken += s.builds[k].ok ? 1 : 0;
  }
}

void FingerprintCache::prefer_builds(const std::string& dir) { state_->preferred = dir; }

std::size_t FingerprintCache::builds_taken() const { return state_->taken; }

void FingerprintCache::save(const std::vector<CaseSet>& sets, const std::string& path) {
  prepare(sets);
  State& s = *state_;
  json outputs = json::array();
  for (const auto& [key, value] : s.outputs) {
    const auto& [k, function, id] = key;
    if (!value.is_null())
      outputs.push_back({{"variant", s.variants[k].name}, {"function", function}, {"case", id}, {"outputs", value}});
  }
  json names = json::array(), messages = json::object();
  for (const Fingerprint& f : s.variants) {
    names.push_back(f.name);
    messages[f.name] = f.message;  // the diagnosis a student reads, so a bundle needs no .change file
  }
  const json file = {
      {"assignment", s.assignment.name}, {"variants", names}, {"messages", messages}, {"outputs", outputs}};
  write_file_atomically(path, file.dump() + "\n");
}

void FingerprintCache::load(const std::string& path) {
  State& s = *state_;
  json file;
  try {
    file = json::parse(read_file(path));
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not the variants' outputs (" + e.what() + ")");
  }
  if (!file.is_object() || file.value("assignment", std::string()) != s.assignment.name)
    throw std::runtime_error(path + ": not the variants' outputs for " + s.assignment.name);
  try {  // a file of the right assignment whose parts have the wrong types is refused naming it too
    const json messages = file.value("messages", json::object());  // kept: items() refers to it
    if (s.variants.empty())  // the student bundle: no variant's change, only its name and sentence
      for (const auto& [name, message] : messages.items()) s.variants.push_back({name, "", message.get<std::string>()});
    std::map<std::string, std::size_t> index;
    for (std::size_t k = 0; k < s.variants.size(); ++k) index[s.variants[k].name] = k;
    std::size_t listed = 0;
    for (const json& name : file.value("variants", json::array())) listed += index.count(name.get<std::string>());
    if (listed != s.variants.size())
      throw std::runtime_error(path + ": written for other variants than autograder/fingerprints/" + s.assignment.name +
                               " holds; write it again (grade --write-variant-outputs)");
    for (const json& o : file.value("outputs", json::array())) {
      const auto it = index.find(o.value("variant", std::string()));
      if (it != index.end())
        s.outputs[std::make_tuple(it->second, o.value("function", std::string()), o.value("case", std::string()))] =
            o.at("outputs");
    }
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": not the variants' outputs (" + e.what() + ")");
  }
  s.loaded = true;
}

FingerprintCache::FingerprintCache(const Assignment& a, const Limits& limits)
    : state_(std::make_unique<State>(a, limits)) {}

FingerprintCache::~FingerprintCache() {
  for (const std::string& dir : state_->scratch) remove_tree(dir);
}

std::vector<const Fingerprint*> FingerprintCache::matches(const Case& c, const json& actual) {
  std::vector<const Fingerprint*> out;
  State& s = *state_;
  if (s.variants.empty() || actual.is_null()) return out;
  s.build_all();
  const FunctionSpec& function = s.assignment.function(c.function);
  for (std::size_t k = 0; k < s.variants.size(); ++k) {
    const json& variant = s.outputs_of(k, c);
    if (variant.is_null()) continue;
    bool complete = true;  // every output the function has, so compare_outputs can look each up
    for (const OutputSpec& o : function.outputs) complete = complete && variant.contains(o.name);
    if (!complete) continue;
    CaseResult same, differs;
    compare_outputs(function, variant, actual, same);      // the submission's outputs are the variant's
    compare_outputs(function, c.expected, variant, differs);  // and the variant is wrong on this case
    if (same.passed && !differs.passed) out.push_back(&s.variants[k]);
  }
  return out;
}

void add_likely_mistakes(const Assignment& a, const std::vector<CaseSet>& sets, const Limits& limits,
                         GradeResult& g, FingerprintCache* shared) {
  if (!g.build.ok) return;
  if (std::all_of(g.cases.begin(), g.cases.end(), [](const CaseResult& r) { return r.passed; })) return;
  std::unique_ptr<FingerprintCache> own;
  if (!shared) own = std::make_unique<FingerprintCache>(a, limits);
  FingerprintCache& cache = shared ? *shared : *own;
  std::set<std::string> said;  // each sentence once per report
  std::size_t index = 0;
  for (const CaseSet& s : sets) {
    for (const Case& c : s.cases) {
      if (index >= g.cases.size()) return;
      CaseResult& r = g.cases[index++];
      if (r.passed || r.id != c.id || r.actual.is_null()) continue;
      const auto found = cache.matches(c, r.actual);
      if (found.empty()) continue;
      // The diagnosis speaks for this case: a remark from the values alone could contradict it.
      for (std::size_t at; (at = r.details.find(sign_remark)) != std::string::npos;)
        r.details.erase(at, std::string(sign_remark).size());
      for (const Fingerprint* f : found) r.tags.insert(r.tags.begin(), "mistake:" + f->name);
      for (const Fingerprint* f : found)
        if (said.insert(f->name).second) r.details += "Likely mistake: " + f->message + "\n";
    }
  }
}

}  // namespace dynlab::grader
