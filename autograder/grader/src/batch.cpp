#include "dynlab/grader/batch.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "dynlab/grader/build.hpp"
#include "dynlab/grader/confinement.hpp"
#include "dynlab/grader/fingerprints.hpp"
#include "dynlab/grader/render_cache.hpp"
#include "dynlab/grader/report.hpp"
#include "dynlab/grader/sandbox.hpp"
#include "dynlab/html/page.hpp"
#include "dynlab/plot2d/plot2d.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace fs = std::filesystem;

namespace dynlab::grader {

namespace {

/// A score in dynlab's number policy: `decimals` decimals.
std::string number(double v, int decimals = 3) { return format_number(v, NumberStyle::decimals(decimals)); }

std::string first_grader_failure(const GradeResult& g) {
  for (const CaseResult& c : g.cases)
    if (c.grader_failed) return c.reason;
  return "grader overloaded";
}

/// Grades one student (in a child process): unpacks a zip, grades, writes the reports.
int grade_one(const Assignment& a, const std::vector<CaseSet>& sets, const Student& s, const BatchOptions& o) {
  const fs::path out = fs::path(o.out_dir) / s.name;
  std::string scratch, folder = s.path;
  GradeResult g;
  try {
    if (s.zipped) {
      scratch = make_scratch_dir("dynlab-unzip", false);
      unpack_zip(s.path, scratch);
      folder = find_submission_folder(scratch, a.files().front());
      if (folder.empty()) folder = scratch;  // grade_submission reports the missing file
    }
    GradeOptions options = o.grade;
    options.quiet = true;
    g = grade_submission(a, fs::absolute(folder).string(), o.sets_for ? o.sets_for(s) : sets, options);
    g.submission = s.name;
    if (g.grader_failed)  // not the student's result: no results.json, so a rerun grades again
      throw std::runtime_error("the grader could not run some cases (" + first_grader_failure(g) + "): regrade this student");
    write_reports(g, out.string());
  } catch (const Interrupted&) {
    if (!scratch.empty()) remove_tree(scratch);
    return 3;
  } catch (const std::exception& e) {
    if (!scratch.empty()) remove_tree(scratch);
    std::error_code ec;
    fs::create_directories(out, ec);
    write_file_atomically((out / "error.txt").string(), std::string(e.what()) + "\n");
    return 2;
  }
  if (!scratch.empty()) remove_tree(scratch);
  return 0;
}

/// A private scratch folder that is removed however the batch ends: by this object when it goes
/// out of scope (also when an exception or an interrupt passes), and, should the batch be killed
/// (SIGKILL, which no handler sees), by a small process of its own session (a kill of the batch's
/// process group does not reach it) that waits for the end of a pipe only the batch and its
/// grading processes hold open, then removes every folder still announced to it: this one, and
/// each grading process's scratch (announce_scratch_dirs_to). The guard is started first and each
/// name is announced before the folder is made, so no kill finds a folder it does not know.
class FolderRemovedAtEnd {
 public:
  explicit FolderRemovedAtEnd(const std::string& prefix) : path(guarded_folder(prefix)) {}
  ~FolderRemovedAtEnd() {
    remove_tree(path);
    if (write_end_ >= 0) ::close(write_end_);
    if (guard_ > 0)
      while (::waitpid(guard_, nullptr, 0) < 0 && errno == EINTR) {
      }
  }
  FolderRemovedAtEnd(const FolderRemovedAtEnd&) = delete;
  FolderRemovedAtEnd& operator=(const FolderRemovedAtEnd&) = delete;
  /// The guard's pipe: a forked grading process announces its own scratch folders on it
  /// (announce_scratch_dirs_to); -1 without a guard.
  int guard_pipe() const { return write_end_; }

 private:
  pid_t guard_ = -1;
  int write_end_ = -1;

  /// Starts the guard (none if a pipe or the fork fails: the destructor still removes the folder),
  /// and returns once it has left the batch's process group and session: a kill of the group
  /// that came before its setsid() would take the guard with it.
  void start_guard() {
    int fds[2], ready[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    if (::pipe2(ready, O_CLOEXEC) != 0) return (void)(::close(fds[0]), ::close(fds[1]));
    const pid_t pid = ::fork();
    if (pid == 0) {  // only async-signal-safe calls until the exec
      ::setsid();  // then close_range closes ready[1]: the batch reads the end of that pipe
      ::dup2(fds[0], 0);  // the copy is not closed by the exec
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::close_range(3, ~0U, 0);
      // "+path" adds a path, "-path" takes it back (a name that was another's); at the end of the
      // pipe the paths still added are removed.
      ::execl("/bin/sh", "sh", "-c",
              "awk '/^[+]/ { p[substr($0, 2)] = 1 } /^-/ { delete p[substr($0, 2)] } END { for (d in p) print d }'"
              " | xargs -r -d '\\n' rm -rf --",
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[0]);
    ::close(ready[1]);
    if (pid < 0) return (void)(::close(fds[1]), ::close(ready[0]));
    char byte;
    while (::read(ready[0], &byte, 1) < 0 && errno == EINTR) {
    }
    ::close(ready[0]);
    guard_ = pid;
    write_end_ = fds[1];
  }

  /// A new 0700 folder, announced to the guard before it exists (make_scratch_dir's "+path").
  std::string guarded_folder(const std::string& prefix) {
    start_guard();
    announce_scratch_dirs_to(write_end_);
    try {
      const std::string folder = make_scratch_dir(prefix, false);
      announce_scratch_dirs_to(-1);  // the batch's own folders after this one are its business
      return folder;
    } catch (...) {
      announce_scratch_dirs_to(-1);
      if (write_end_ >= 0) ::close(write_end_);  // the guard ends, removing nothing
      if (guard_ > 0) ::waitpid(guard_, nullptr, 0);
      throw;
    }
  }

 public:
  const std::string path;
};

}  // namespace

std::vector<Student> list_students(const std::string& dir) {
  std::vector<Student> out;
  for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    const fs::file_type type = e.symlink_status().type();  // a link is never followed
    if (type == fs::file_type::directory) out.push_back({name, e.path().string(), false, ""});
    else if (type == fs::file_type::regular && e.path().extension() == ".zip")
      out.push_back({e.path().stem().string(), e.path().string(), true, ""});
    else if (type == fs::file_type::symlink)
      out.push_back({name, e.path().string(), false, "a symbolic link, not a submission: not followed"});
  }
  std::sort(out.begin(), out.end(), [](const Student& x, const Student& y) { return x.name < y.name; });
  for (std::size_t i = 1; i < out.size(); ++i)
    if (out[i].name == out[i - 1].name)
      throw std::runtime_error("two submissions for " + out[i].name + " (a folder and a .zip?)");
  return out;
}

std::string find_submission_folder(const std::string& root, const std::string& file) {
  std::error_code ec;
  // Links are never followed: neither a linked file nor a linked folder is a submission.
  if (fs::symlink_status(fs::path(root) / file, ec).type() != fs::file_type::not_found) return root;
  std::string best;
  std::size_t best_depth = ~std::size_t(0);
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::none, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (it.depth() > 8) it.disable_recursion_pending();
    if (it->path().filename() == file && it->symlink_status(ec).type() != fs::file_type::directory &&
        static_cast<std::size_t>(it.depth()) < best_depth) {
      best = it->path().parent_path().string();
      best_depth = static_cast<std::size_t>(it.depth());
    }
  }
  return best;
}

bool already_graded(const std::string& dir) {
  try {
    const json j = json::parse(read_file((fs::path(dir) / "results.json").string()));
    return j.contains("score") && j["score"].is_number() && j.contains("tests") && j["tests"].is_array() &&
           fs::exists(fs::path(dir) / "report.html");
  } catch (const std::exception&) {
    return false;
  }
}

BatchSummary grade_batch(const Assignment& a, const std::vector<CaseSet>& sets, const BatchOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  const std::vector<Student> students = list_students(o.submissions_dir);
  fs::create_directories(o.out_dir);
  BatchSummary summary;
  summary.students = students.size();
  BatchProgress p;
  p.total = students.size();
  std::vector<const Student*> todo;
  for (const Student& s : students) {
    const fs::path dir = fs::path(o.out_dir) / s.name;
    if (!o.force && already_graded(dir.string())) {
      ++summary.skipped;
      ++p.skipped;
      ++p.done;
      p.student = s.name;
      p.what = "skipped (already graded)";
      p.elapsed = elapsed();
      if (o.progress) o.progress(p);
      continue;
    }
    std::error_code ec;
    fs::remove(dir / "error.txt", ec);
    if (!s.refused.empty()) {  // never graded: say why, beside the others' results
      fs::create_directories(dir);
      write_file_atomically((dir / "error.txt").string(), s.name + " is " + s.refused + "\n");
      ++summary.errors;
      ++p.failed;
      ++p.done;
      p.student = s.name;
      p.what = "error: " + s.refused;
      p.elapsed = elapsed();
      if (o.progress) o.progress(p);
      continue;
    }
    todo.push_back(&s);
  }
  write_class_files(students, o.out_dir, a.title);
  const int jobs = std::max(1, o.jobs);
  // The known wrong variants, built and run once here, before the fork: every grading process
  // inherits them rather than rebuilding them for its first failing case.
  FingerprintCache shared_fingerprints(a, o.grade.limits);
  BatchOptions run = o;
  if (todo.size() > 1 && !o.grade.fingerprints) {
    if (o.message)
      o.message("building the known mistakes to compare against, once for the class (taking the builds the build "
                "kept, where current)");
    const double prepare_start = elapsed();
    shared_fingerprints.prepare(sets);
    summary.mistakes_seconds = elapsed() - prepare_start;
    summary.mistakes_builds_taken = shared_fingerprints.builds_taken();
    run.grade.fingerprints = &shared_fingerprints;
  }
  read_symbol_checks();  // lib's dynamics' symbols, read once here rather than by nm in every grading process
  // The report pictures, made once for the class (issue 20): each grading process is forked, so
  // what one renders reaches the others through a private folder, by content (render_cache.hpp),
  // removed however the batch ends, even killed.
  const FolderRemovedAtEnd pictures("dynlab-pictures");
  set_shared_render_folder(pictures.path);
  struct Unshare {
    ~Unshare() { set_shared_render_folder(""); }
  } const unshare;
  std::map<pid_t, const Student*> running;
  std::size_t next = 0, finished = 0;
  const double grading_start = elapsed();
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < jobs && !stop_requested()) {
      const Student* s = todo[next++];
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error("cannot fork a grading process");
      if (pid == 0) {
        announce_scratch_dirs_to(pictures.guard_pipe());  // a kill of this process leaves no scratch either
        int code = 2;
        try {
          code = grade_one(a, sets, *s, run);
        } catch (...) {
        }
        ::_exit(code);
      }
      running[pid] = s;
    }
    int status = 0;
    const pid_t pid = stop_requested() ? -1 : ::waitpid(-1, &status, 0);
    if (stop_requested()) {  // SIGINT/SIGTERM: the students in flight stop their sandboxes and clean up
      for (const auto& [child, student] : running) ::kill(child, stop_signal());
      for (const auto& [child, student] : running)
        while (::waitpid(child, nullptr, 0) < 0 && errno == EINTR) {
        }
      write_class_files(students, o.out_dir, a.title);
      throw Interrupted();
    }
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Student* s = it->second;
    running.erase(it);
    ++finished;
    ++p.done;
    p.student = s->name;
    const fs::path dir = fs::path(o.out_dir) / s->name;
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0 && already_graded(dir.string())) {
      ++summary.graded;
      const json r = json::parse(read_file((dir / "results.json").string()));
      double max = 0;
      for (const json& t : r["tests"]) max += t.value("max_score", 0.0);
      p.what = number(r.value("score", 0.0), 1) + " / " + number(max, 1);
    } else {
      ++summary.errors;
      ++p.failed;
      std::string why = "grading process failed";
      std::error_code ec;
      if (fs::exists(dir / "error.txt", ec)) {
        why = read_file((dir / "error.txt").string());
        while (!why.empty() && why.back() == '\n') why.pop_back();
      }
      p.what = "error: " + why;
    }
    write_class_files(students, o.out_dir, a.title);
    p.elapsed = elapsed();
    const double per = (p.elapsed - grading_start) / static_cast<double>(finished);
    p.eta = per * static_cast<double>(todo.size() - finished);  // per: wall seconds per student at this parallelism
    if (o.progress) o.progress(p);
  }
  summary.seconds = elapsed();
  return summary;
}

}  // namespace dynlab::grader
