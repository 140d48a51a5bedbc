#include "dynlab/ethics/session.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "checks.hpp"
#include "dynlab/ethics/grading.hpp"
#include "dynlab/ethics/reflection.hpp"
#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/util/files.hpp"

namespace dynlab::ethics {

namespace fs = std::filesystem;

namespace {

/// The most bytes one typed line may hold; a longer one (binary input) is refused, not kept.
constexpr std::size_t max_line_bytes = 64 * 1024;

/// An exclusive lock on a session file, so that two sessions never write one file: flock on a
/// hidden ".NAME.lock" beside it (the file itself is replaced on every save, so it cannot carry
/// the lock). The lock file is removed at the end; a session killed leaves it unlocked.
class SessionLock {
 public:
  explicit SessionLock(const std::string& session_path) : path_(lock_path(session_path)) {
    for (int attempt = 0; attempt < 5; ++attempt) {
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
      if (fd_ < 0)
        throw ReflectionError(fmt::format("cannot write {}: cannot create its lock file {}: {}", session_path,
                                          path_, std::strerror(errno)));
      if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(fd_);
        fd_ = -1;
        throw ReflectionError(fmt::format("{} is open in another ethics-reflection session; finish that "
                                          "session (or use another --session file) first",
                                          session_path));
      }
      // The previous holder may have removed the file between our open and our lock: then the
      // lock is on a file nobody else will see, and we take the one at the path anew.
      struct stat held {}, at_path {};
      if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &at_path) == 0 && held.st_ino == at_path.st_ino &&
          held.st_dev == at_path.st_dev)
        return;
      ::close(fd_);
      fd_ = -1;
    }
    throw ReflectionError("cannot lock " + session_path + ": its lock file keeps changing");
  }
  ~SessionLock() {
    if (fd_ < 0) return;
    ::unlink(path_.c_str());  // while still holding the lock (see the constructor)
    ::close(fd_);
  }
  SessionLock(const SessionLock&) = delete;
  SessionLock& operator=(const SessionLock&) = delete;

 private:
  static std::string lock_path(const std::string& session_path) {
    const fs::path p(session_path);
    return (p.parent_path() / ("." + p.filename().string() + ".lock")).string();
  }
  std::string path_;
  int fd_ = -1;
};

/// The lines of an answer being typed, appended as they come ("<question> <line>" per record) to
/// "<file>.journal", so that a long answer costs one short write a line, not a rewrite and flush
/// of the whole file. A full save of the file folds the journal in and removes it; a session
/// killed leaves it, and the next session replays it.
class Journal {
 public:
  explicit Journal(std::string session_path) : path_(std::move(session_path) + ".journal") {}
  ~Journal() { close(); }
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  const std::string& path() const { return path_; }

  /// The records left by a session that was killed: (question index, line).
  std::vector<std::pair<std::size_t, std::string>> replay() const {
    std::vector<std::pair<std::size_t, std::string>> records;
    std::error_code ec;
    if (!fs::exists(path_, ec)) return records;
    std::string text;
    try {
      text = read_file(path_);
    } catch (const std::runtime_error& e) {
      throw ReflectionError(e.what());
    }
    if (const auto bad = find_invalid_utf8(text))
      throw ReflectionError(fmt::format("{}:{}:{}: not valid UTF-8 (byte 0x{:02X}); remove the file to start "
                                        "the unfinished answer again", path_, bad->line, bad->column, bad->byte));
    std::size_t at = 0;
    for (std::size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1) {  // a torn last record is dropped
      const std::string record = text.substr(at, end - at);
      const auto space = record.find(' ');
      std::size_t question = 0;
      const auto [ptr, err] = std::from_chars(record.data(), record.data() + std::min(space, record.size()), question);
      if (space == std::string::npos || err != std::errc() || ptr != record.data() + space)
        throw ReflectionError(fmt::format("{}: not a session journal; remove it to start the unfinished answer again",
                                          path_));
      records.emplace_back(question, record.substr(space + 1));
    }
    return records;
  }

  void append(std::size_t question, const std::string& line) {
    if (fd_ < 0) fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0600);
    const std::string record = std::to_string(question) + " " + line + "\n";
    if (fd_ < 0 || ::write(fd_, record.data(), record.size()) != static_cast<ssize_t>(record.size()))
      throw ReflectionError(fmt::format("cannot write {}: {}", path_, std::strerror(errno)));
  }

  /// After a full save: the file holds everything the journal did.
  void remove() {
    close();
    ::unlink(path_.c_str());
  }

 private:
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  std::string path_;
  int fd_ = -1;
};

/// "<path>.recovered", or ".recovered.2", ... : the first name not taken, so a rescue never
/// replaces an earlier one.
std::string free_rescue_name(const std::string& path) {
  std::string rescue = path + ".recovered";
  std::error_code ec;
  for (int k = 2; fs::exists(fs::symlink_status(rescue, ec)); ++k) rescue = fmt::format("{}.recovered.{}", path, k);
  return rescue;
}

/// The session file on disk: saved atomically, and never over someone else's changes.
class SessionFile {
 public:
  explicit SessionFile(std::string path) : path_(std::move(path)) {}

  /// Refuses, before anything is asked, a path that cannot be a session file: a folder, a
  /// device, a link, a read-only file, or a place where no file can be created.
  void check_usable() const {
    try {
      check_writable_target(path_);
    } catch (const WriteError& e) {
      throw ReflectionError(e.what());
    }
    const fs::path parent = fs::path(path_).parent_path();
    std::error_code ec;
    if (!parent.empty()) fs::create_directories(parent, ec);
    if (ec) throw ReflectionError(fmt::format("cannot write {}: cannot create the folder {}: {}", path_, parent.string(),
                                              ec.message()));
  }

  /// The current content, or nullopt when there is no file.
  std::optional<std::string> read() {
    std::error_code ec;
    if (!fs::exists(path_, ec)) return std::nullopt;
    std::string text;
    try {
      text = read_file(path_);
    } catch (const std::runtime_error& e) {
      throw ReflectionError(e.what());
    }
    on_disk_ = text;
    return text;
  }

  void save(const std::string& text) {
    std::error_code ec;
    if (fs::exists(path_, ec)) {
      std::string now;
      try {
        now = read_file(path_);
      } catch (const std::runtime_error& e) {
        throw ReflectionError(e.what());
      }
      if (!on_disk_ || now != *on_disk_) {  // changed, or created, by someone else
        const std::string rescue = free_rescue_name(path_);
        write(rescue, text);
        throw ReflectionError(fmt::format(
            "{} was changed by another program during this session; it was left as it is and this "
            "session's answers were saved to {}",
            path_, rescue));
      }
    }
    if (on_disk_ && text == *on_disk_) return;
    write(path_, text);
    on_disk_ = text;
  }

  const std::string& path() const { return path_; }

 private:
  static void write(const std::string& path, const std::string& text) {
    try {
      write_file_atomically(path, text);
    } catch (const WriteError& e) {
      throw ReflectionError(e.what());
    }
  }
  std::string path_;
  std::optional<std::string> on_disk_;
};

enum class Command { none, edit, edit_safety, show, skip, quit, help, cancel, unknown };

struct Parsed {
  Command command = Command::none;
  int number = 0;
  std::string text;  ///< the line as answer text (with a leading "::" unescaped)
};

Parsed parse_line(const std::string& line) {
  Parsed p;
  const std::string t = trim(line);
  if (t.rfind("::", 0) == 0) {
    p.text = line.substr(line.find("::") + 1);
    return p;
  }
  if (t.empty() || t[0] != ':') {
    p.text = line;
    return p;
  }
  const auto parts = split_list(t.substr(1), ' ');
  const std::string word = parts.empty() ? "" : lower(parts[0]);
  if (word == "edit" || word == "e") {
    if (parts.size() == 2 && lower(parts[1]) == "safety") {
      p.command = Command::edit_safety;
    } else if (parts.size() == 2 && !parts[1].empty() &&
               std::all_of(parts[1].begin(), parts[1].end(),
                           [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) &&
               parts[1].size() < 4) {
      p.command = Command::edit;
      p.number = std::stoi(parts[1]);
    } else {
      p.command = Command::unknown;
    }
  } else if (word == "show") {
    p.command = Command::show;
  } else if (word == "skip") {
    p.command = Command::skip;
  } else if (word == "quit" || word == "q" || word == "exit") {
    p.command = Command::quit;
  } else if (word == "help" || word == "h" || word == "?") {
    p.command = Command::help;
  } else if (word == "cancel") {
    p.command = Command::cancel;
  } else {
    p.command = Command::unknown;
  }
  return p;
}

const char* help_text =
    "Type an answer over as many lines as you like; a line containing only \".\" ends it.\n"
    "Every line is kept as you type it, so you can stop at any time (Ctrl-C, :quit, Ctrl-D)\n"
    "and run the same command again to continue.\n"
    "Commands, on a line of their own:\n"
    "  :edit N       change your answer to question N (the old one stays until you end the new "
    "one)\n"
    "  :edit safety  change the safety values\n"
    "  :show         show your answers so far\n"
    "  :skip         leave this item for later\n"
    "  :quit         stop (everything typed is saved)\n"
    "  :help         this text\n"
    "  ::text        a line of answer text that starts with ':'\n";

class Session {
 public:
  Session(const Catalogue& catalogue, const Scenario& scenario, const SessionOptions& options,
          std::istream& in, std::ostream& out)
      : catalogue_(catalogue),
        scenario_(scenario),
        options_(options),
        in_(in),
        out_(out),
        file_(options.path),
        journal_(options.path) {}

  int run() {
    file_.check_usable();
    lock_.emplace(file_.path());
    load();
    introduce();
    while (true) {
      const std::optional<Item> item = next_item();
      if (!item) break;
      const Outcome o = item->safety ? ask_safety(item->index) : ask_question(item->index);
      if (o == Outcome::stop) return finish(false);
    }
    return finish(true);
  }

 private:
  struct Item {
    bool safety = false;
    std::size_t index = 0;
  };
  enum class Outcome { next, stop };

  static constexpr int width = 88;

  /// "prefix text" wrapped at the terminal width, with the prefix in bold.
  std::string titled(const std::string& prefix, const std::string& text) const {
    std::string w = wrap(prefix + text, width);
    if (w.rfind(prefix, 0) == 0) w.replace(0, prefix.size(), bold(prefix));
    return w;
  }

  std::string bold(const std::string& s) const {
    return options_.color ? "\033[1m" + s + "\033[0m" : s;
  }
  std::string dim(const std::string& s) const {
    return options_.color ? "\033[2m" + s + "\033[0m" : s;
  }

  void load() {
    reflection_ = empty_reflection(scenario_);
    if (const auto text = file_.read()) {
      if (trim(*text).empty()) {
        resumed_ = false;  // an empty file holds nothing to keep
      } else {
        reflection_ = parse_reflection(*text, file_.path(), scenario_);
        resumed_ = true;
        // Saving rewrites the file in its normal form; if that would drop anything written by
        // hand (own comments, notes in the header), the first save keeps the original beside it.
        if (render_reflection(catalogue_, scenario_, reflection_) != *text) original_ = *text;
      }
    }
    if (!options_.student.empty()) reflection_.student = options_.student;
    reflection_.scenario = scenario_.id;
    // The lines a killed session had journaled continue its unfinished answer.
    for (const auto& [question, line] : journal_.replay())
      if (question < scenario_.questions.size()) journal_pending_ = add_line(question, line) || journal_pending_;
  }

  /// One more line of answer i's text (the answer is unfinished until "." ends it). Returns false
  /// for a blank first line, which starts nothing.
  bool add_line(std::size_t i, const std::string& text) {
    std::string& a = reflection_.answers[i];
    if (!reflection_.answered(i)) {
      if (trim(text).empty()) return false;
      a = text;
    } else {
      a += '\n';
      a += text;
    }
    reflection_.unfinished[i] = true;
    return true;
  }

  void save() {
    if (original_) {
      std::string backup = file_.path() + ".orig";
      for (int k = 2; fs::exists(backup); ++k) backup = fmt::format("{}.orig.{}", file_.path(), k);
      write_file_atomically(backup, *original_);
      out_ << dim("(your file was edited by hand; its original is kept as " + backup + ")") << "\n";
      original_.reset();
    }
    file_.save(render_reflection(catalogue_, scenario_, reflection_));
    journal_.remove();  // the file holds what it held
    journal_pending_ = false;
  }

  std::string progress() const {
    std::string s = fmt::format("{} of {} questions answered", reflection_.answered_count(),
                                scenario_.questions.size());
    if (scenario_.safety)
      s += fmt::format(", {} of {} safety values", reflection_.safety_count(),
                       safety_fields().size());
    return s;
  }

  void introduce() {
    out_ << bold(fmt::format("Scenario {}: {}", scenario_.id, scenario_.title)) << "\n\n"
         << wrap(scenario_.situation, 80) << "\n";
    out_ << "Stakeholders:\n";
    for (const Stakeholder& h : scenario_.stakeholders) {
      std::string w = wrap(h.name + ": " + h.description, 76, "    ");
      w.replace(0, 4, "  - ");
      out_ << w;
    }
    std::string principles;
    for (const Reference& p : scenario_.principles)
      principles += (principles.empty() ? "" : ", ") + catalogue_.vocabulary.principle(p.id).title +
                    (p.required ? " (required)" : "");
    out_ << wrap("Principles to apply: " + principles, width);
    if (const std::string related = related_line(catalogue_, scenario_); !related.empty())
      out_ << wrap(related, width);
    out_ << "\n";
    out_ << "Session file: " << file_.path() << "  ("
         << (resumed_ ? "resumed: " + progress() : std::string("new")) << ")\n";
    out_ << dim("End each answer with a line containing only \".\"; :help lists the commands.")
         << "\n";
    if (!options_.student.empty()) save();  // the --student line
  }

  std::optional<Item> next_item() const {
    if (scenario_.safety) {
      for (std::size_t i = 0; i < safety_fields().size(); ++i) {
        const auto v = reflection_.safety.find(safety_fields()[i].id);
        if ((v == reflection_.safety.end() || trim(v->second).empty()) && !skipped_safety_.count(i))
          return Item{true, i};
      }
    }
    for (std::size_t i = 0; i < scenario_.questions.size(); ++i)
      if ((!reflection_.answered(i) || reflection_.unfinished[i]) && !skipped_.count(i))
        return Item{false, i};
    return std::nullopt;
  }

  /// The next line typed that is text: a line that is not UTF-8, holds a control character (binary
  /// input) or is longer than max_line_bytes is refused at the prompt and the next one read, so
  /// that nothing the session could not read back is ever saved. False at the end of input.
  bool read_line(std::string& line) {
    while (true) {
      out_.flush();
      bool too_long = false;
      if (!bounded_getline(line, too_long)) return false;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const std::string why = too_long ? fmt::format("is longer than {} KiB", max_line_bytes / 1024)
                              : find_invalid_utf8(line) ? std::string("is not UTF-8 text")
                              : has_control_character(line) ? std::string("holds control characters")
                                                            : std::string();
      if (why.empty()) return true;
      out_ << "(that line " << why << " (binary input?); it was not kept: type it again)\n";
    }
  }

  /// std::getline with a bound: the rest of an overlong line is read and dropped.
  bool bounded_getline(std::string& line, bool& too_long) {
    line.clear();
    std::streambuf* buf = in_.rdbuf();
    bool any = false;
    for (int c; (c = buf->sbumpc()) != std::char_traits<char>::eof();) {
      any = true;
      if (c == '\n') return true;
      if (line.size() < max_line_bytes)
        line.push_back(static_cast<char>(c));
      else
        too_long = true;
    }
    in_.setstate(std::ios::eofbit);
    return any;
  }

  static bool has_control_character(const std::string& line) {
    return std::any_of(line.begin(), line.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return (u < 0x20 && c != '\t') || u == 0x7F;
    });
  }

  void show() {
    out_ << "\n" << bold("Your answers") << " (" << progress() << ")\n";
    if (scenario_.safety) {
      for (const SafetyField& f : safety_fields()) {
        const auto v = reflection_.safety.find(f.id);
        out_ << "  " << f.key << ": " << (v == reflection_.safety.end() ? "" : v->second) << "\n";
      }
    }
    for (std::size_t i = 0; i < scenario_.questions.size(); ++i) {
      out_ << fmt::format("Q{}: ", i + 1) << scenario_.questions[i] << "\n";
      out_ << (reflection_.answered(i) ? wrap(reflection_.answers[i], 78, "    ")
                                       : std::string("    (no answer yet)\n"));
    }
    out_ << "\n";
  }

  /// Handles a command typed while an item was being asked. Returns stop to end the session.
  std::optional<Outcome> command(const Parsed& p) {
    switch (p.command) {
      case Command::help:
        out_ << help_text;
        return std::nullopt;
      case Command::show:
        show();
        return std::nullopt;
      case Command::quit:
        return Outcome::stop;
      case Command::edit:
        if (p.number < 1 || p.number > static_cast<int>(scenario_.questions.size())) {
          out_ << fmt::format("There is no question {}; the questions are 1 to {}.\n", p.number,
                              scenario_.questions.size());
          return std::nullopt;
        }
        return edit_question(static_cast<std::size_t>(p.number - 1));
      case Command::edit_safety:
        if (!scenario_.safety) {
          out_ << "This scenario has no safety computation.\n";
          return std::nullopt;
        }
        return edit_safety();
      case Command::unknown:
        out_
            << "Unknown command; :help lists them (start a text line with \"::\" to type \":\").\n";
        return std::nullopt;
      default:
        return std::nullopt;
    }
  }

  void safety_task_once() {
    if (safety_shown_) return;
    safety_shown_ = true;
    out_ << "\n" << bold("Safety computation") << "\n";
    for (const std::string& line :
         split_list(describe_safety(catalogue_, *scenario_.safety), '\n')) {
      const bool item =
          line.size() > 2 && std::isdigit(static_cast<unsigned char>(line[0])) && line[1] == '.';
      std::string w = wrap(item ? line.substr(3) : line, width, item ? "      " : "");
      if (item) w.replace(0, 6, "  " + line.substr(0, 2) + "  ");
      out_ << w;
    }
  }

  Outcome ask_safety(std::size_t i) {
    safety_task_once();
    const SafetyField& f = safety_fields()[i];
    while (true) {
      out_ << "\n"
           << bold(fmt::format("Safety value {} of {}: {}", i + 1, safety_fields().size(), f.key))
           << " " << dim("(" + f.hint + ")") << "\n> ";
      std::string line;
      if (!read_line(line)) return Outcome::stop;
      const Parsed p = parse_line(line);
      if (p.command == Command::skip) {
        skipped_safety_.insert(i);
        return Outcome::next;
      }
      if (p.command != Command::none) {
        if (const auto o = command(p)) return *o;
        continue;
      }
      const std::string value = trim(p.text);
      if (value.empty() || value == ".") {
        out_ << "(no value; type one, or :skip)\n";
        continue;
      }
      reflection_.safety[f.id] = value;
      save();
      out_ << dim("saved: " + progress()) << "\n";
      return Outcome::next;
    }
  }

  Outcome ask_question(std::size_t i) {
    out_ << "\n"
         << titled(fmt::format("Question {} of {}: ", i + 1, scenario_.questions.size()),
                   scenario_.questions[i]);
    if (reflection_.unfinished[i] && reflection_.answered(i))
      out_ << dim("(continuing your unfinished answer; so far:)") << "\n"
           << wrap(reflection_.answers[i], 78, "    ");
    out_ << dim("(end with a line containing only \".\")") << "\n";
    while (true) {
      std::string line;
      if (!read_line(line)) return Outcome::stop;  // every line is saved already
      const Parsed p = parse_line(line);
      if (p.command == Command::skip) {
        skipped_.insert(i);
        return Outcome::next;
      }
      if (p.command == Command::cancel) continue;
      if (p.command != Command::none) {
        if (const auto o = command(p)) return *o;
        out_ << dim(fmt::format("(back to question {}; go on typing, \".\" ends the answer)",
                                i + 1))
             << "\n";
        continue;
      }
      if (trim(p.text) == ".") {
        if (!reflection_.answered(i)) {
          out_ << "(an empty answer is not saved; type your answer, or :skip)\n";
          continue;
        }
        reflection_.unfinished[i] = false;
        save();
        out_ << dim("saved: " + progress()) << "\n";
        return Outcome::next;
      }
      if (!add_line(i, p.text)) continue;
      journal_.append(i, p.text);  // one short write; the whole file is saved when "." ends it
      journal_pending_ = true;
    }
  }

  std::optional<Outcome> edit_question(std::size_t i) {
    out_ << "\n"
         << titled(fmt::format("Editing question {} of {}: ", i + 1, scenario_.questions.size()),
                   scenario_.questions[i]);
    if (reflection_.answered(i))
      out_ << dim("Current answer:") << "\n" << wrap(reflection_.answers[i], 78, "    ");
    else
      out_ << dim("(no answer yet)") << "\n";
    out_ << dim("Type the new answer; a line with only \".\" ends it (an empty one keeps the "
                "current answer, :cancel too).")
         << "\n";
    std::vector<std::string> lines;
    while (true) {
      std::string line;
      if (!read_line(line)) {
        out_ << "(input ended during the edit; the previous answer is kept)\n";
        return Outcome::stop;
      }
      const Parsed p = parse_line(line);
      if (p.command == Command::cancel) {
        out_ << "(unchanged)\n";
        return std::nullopt;
      }
      if (p.command != Command::none) {
        out_ << "(finish the edit with \".\" or :cancel first)\n";
        continue;
      }
      if (trim(p.text) == ".") break;
      lines.push_back(p.text);
    }
    std::string text;
    for (const auto& l : lines) text += (text.empty() ? "" : "\n") + l;
    if (trim(text).empty()) {
      out_ << "(unchanged)\n";
      return std::nullopt;
    }
    reflection_.answers[i] = trim(text);
    reflection_.unfinished[i] = false;
    skipped_.erase(i);
    save();
    out_ << dim("saved: " + progress()) << "\n";
    return std::nullopt;
  }

  std::optional<Outcome> edit_safety() {
    safety_task_once();
    for (std::size_t i = 0; i < safety_fields().size(); ++i) {
      const SafetyField& f = safety_fields()[i];
      const auto v = reflection_.safety.find(f.id);
      const std::string current = v == reflection_.safety.end() ? "" : v->second;
      out_ << bold(f.key) << " [" << current << "] " << dim("(Enter keeps it)") << "\n> ";
      std::string line;
      if (!read_line(line)) return Outcome::stop;
      const std::string value = trim(parse_line(line).text);
      if (!value.empty() && value != ".") {
        reflection_.safety[f.id] = value;
        skipped_safety_.erase(i);
        save();
      }
    }
    out_ << dim("saved: " + progress()) << "\n";
    return std::nullopt;
  }

  int finish(bool reached_end) {
    // Every change was saved when it was made, the lines of an unfinished answer in the journal:
    // fold them into the file now that the session ends normally.
    if (journal_pending_) save();
    const bool complete =
        reflection_.answered_count() == static_cast<int>(scenario_.questions.size()) &&
        (!scenario_.safety ||
         reflection_.safety_count() == static_cast<int>(safety_fields().size()));
    if (reached_end && complete) {
      const GradeReport report = grade(catalogue_, scenario_, reflection_);
      out_ << "\n"
           << bold("All questions answered.")
           << fmt::format(
                  " Automatic checks: {} of {} points; the rest ({} points) is graded by "
                  "your instructor.\n",
                  format_points(report.automatic_points()), format_points(report.automatic_max()),
                  format_points(report.manual_max()));
      out_ << "Details: ethics-reflection --answers " << file_.path() << "\n"
           << "PDF and Markdown: ethics-reflection --answers " << file_.path() << " --export DIR\n";
      out_ << dim("You can still change answers: :edit N, :edit safety, :show; :quit or Ctrl-D "
                  "ends.")
           << "\n";
      while (true) {
        out_ << "> ";
        std::string line;
        if (!read_line(line)) break;
        const Parsed p = parse_line(line);
        if (p.command == Command::none) {
          if (!trim(p.text).empty())
            out_ << "(all answered: use :edit N to change one, :quit to end)\n";
          continue;
        }
        const auto o = command(p);
        if (o && *o == Outcome::stop) break;
      }
    } else {
      out_ << "\n"
           << "Saved to " << file_.path() << " (" << progress() << ").";
      if (reached_end) out_ << " Items you skipped are still open.";
      out_ << " Run the same command again to continue.\n";
    }
    return 0;
  }

  const Catalogue& catalogue_;
  const Scenario& scenario_;
  const SessionOptions& options_;
  std::istream& in_;
  std::ostream& out_;
  SessionFile file_;
  Journal journal_;
  std::optional<SessionLock> lock_;  ///< held from the start to the end of the session
  bool journal_pending_ = false;     ///< the journal holds lines the file does not
  Reflection reflection_;
  bool resumed_ = false;
  bool safety_shown_ = false;
  std::optional<std::string> original_;  ///< a hand-edited file, kept before the first save
  std::set<std::size_t> skipped_, skipped_safety_;
};

}  // namespace

std::string default_session_path(const Scenario& scenario) {
  return "reflections/" + scenario.id + ".md";
}

int run_session(const Catalogue& catalogue, const Scenario& scenario, const SessionOptions& options,
                std::istream& in, std::ostream& out) {
  Session session(catalogue, scenario, options, in, out);
  return session.run();
}

}  // namespace dynlab::ethics
