#include "dynlab/ethics/reflection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/util/files.hpp"

namespace dynlab::ethics {

namespace {

const char* const unfinished_marker = "unfinished";
const char* const safety_heading = "Safety computation";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::size_t a = 0, b = lines.size();
  while (a < b && trim(lines[a]).empty()) ++a;
  while (b > a && trim(lines[b - 1]).empty()) --b;
  std::string out;
  for (std::size_t i = a; i < b; ++i) out += lines[i] + (i + 1 < b ? "\n" : "");
  return out;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

/// "## Foo" (exactly two hashes) -> "Foo"; else nullopt.
std::optional<std::string> level2_heading(const std::string& line) {
  if (!starts_with(line, "##") || starts_with(line, "###")) return std::nullopt;
  if (line.size() > 2 && line[2] != ' ' && line[2] != '\t') return std::nullopt;
  return trim(line.substr(2));
}

/// Escapes answer text so that it cannot be read back as structure.
std::string escape_answer(const std::string& answer) {
  std::string out;
  for (const std::string& line : lines_of(answer)) {
    std::string l = line;
    if (level2_heading(trim(l))) l = "\\" + trim(l);
    std::size_t p = 0;
    while ((p = l.find("<!--", p)) != std::string::npos) {
      l.replace(p, 4, "<\\!--");
      p += 5;
    }
    out += l + "\n";
  }
  return out;
}

std::string unescape_line(std::string l) {
  const std::string t = trim(l);
  if (starts_with(t, "\\##") && level2_heading(t.substr(1))) l = t.substr(1);
  std::size_t p = 0;
  while ((p = l.find("<\\!--", p)) != std::string::npos) {
    l.replace(p, 5, "<!--");
    p += 4;
  }
  return l;
}

std::string comment(const std::string& text, int width = 96) {
  // Inside a comment, "--" would be fine for us but not for strict Markdown tools; avoid "-->".
  std::string body = wrap(text, width - 5, "     ");
  while (!body.empty() && body.back() == '\n') body.pop_back();
  if (body.size() >= 5) body.replace(0, 5, "<!-- ");
  return body + " -->\n";
}

/// "## Q3: text" / "## Q3" / "## q3." -> 3; 0 if not a question heading.
int question_number(const std::string& heading) {
  if (heading.size() < 2 || (heading[0] != 'Q' && heading[0] != 'q')) return 0;
  std::size_t i = 1;
  int n = 0;
  while (i < heading.size() && std::isdigit(static_cast<unsigned char>(heading[i]))) {
    n = n * 10 + (heading[i] - '0');
    if (n > 1000) return 0;
    ++i;
  }
  if (i == 1) return 0;
  if (i < heading.size() && heading[i] != ':' && heading[i] != '.' && heading[i] != ' ' &&
      heading[i] != ')' && heading[i] != '\t')
    return 0;
  return n;
}

}  // namespace

bool Reflection::answered(std::size_t i) const {
  // Without trimming a copy: a long answer is asked this after every line typed.
  return i < answers.size() && answers[i].find_first_not_of(" \t\n\r\f\v") != std::string::npos;
}

int Reflection::answered_count() const {
  int n = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) n += answered(i) ? 1 : 0;
  return n;
}

int Reflection::safety_count() const {
  int n = 0;
  for (const auto& [id, value] : safety) n += trim(value).empty() ? 0 : 1;
  return n;
}

Reflection empty_reflection(const Scenario& scenario) {
  Reflection r;
  r.scenario = scenario.id;
  r.answers.assign(scenario.questions.size(), "");
  r.unfinished.assign(scenario.questions.size(), false);
  return r;
}

std::string render_reflection(const Catalogue& catalogue, const Scenario& scenario,
                              const Reflection& reflection) {
  std::string s;
  s += "# Reflection: " + scenario.title + "\n\n";
  s += "scenario: " + scenario.id + "\n";
  s += "student: " + reflection.student + "\n\n";
  s += comment(
      "A reflection for ethics-reflection (dynlab). Write each answer below its \"## Q<n>\" "
      "heading, in as many paragraphs as you like (### for sub-headings); keep every heading, "
      "also for questions not answered yet. Text between these comment marks is ignored. Check "
      "the file with: ethics-reflection --answers FILE");
  s += "\n" + comment("Situation. " + scenario.situation) + "\n";
  if (scenario.safety) {
    s += std::string("## ") + safety_heading + "\n\n";
    std::string task;
    for (const std::string& line : lines_of(describe_safety(catalogue, *scenario.safety)))
      task += line + "\n\n";  // keep the task's lines apart when wrapped
    std::string body;
    for (const std::string& line : lines_of(task))
      if (!line.empty()) body += wrap(line, 91, "     ");
    while (!body.empty() && body.back() == '\n') body.pop_back();
    body.replace(0, 5, "<!-- ");
    s += body + " -->\n\n";
    for (const SafetyField& f : safety_fields()) {
      const auto v = reflection.safety.find(f.id);
      s += f.key + ": " + (v == reflection.safety.end() ? "" : v->second) + "\n";
    }
    if (!trim(reflection.safety_notes).empty())
      s += "\n" + escape_answer(trim(reflection.safety_notes));
    s += "\n";
  }
  for (std::size_t i = 0; i < scenario.questions.size(); ++i) {
    s += fmt::format("## Q{}: {}\n\n", i + 1, scenario.questions[i]);
    const std::string answer = i < reflection.answers.size() ? trim(reflection.answers[i]) : "";
    if (!answer.empty()) s += escape_answer(answer) + "\n";
    if (i < reflection.unfinished.size() && reflection.unfinished[i])
      s += std::string("<!-- ") + unfinished_marker +
           ": ethics-reflection continues this answer when you run it again -->\n\n";
  }
  while (s.size() >= 2 && s[s.size() - 1] == '\n' && s[s.size() - 2] == '\n') s.pop_back();
  return s;
}

std::string render_template(const Catalogue& catalogue, const Scenario& scenario) {
  return render_reflection(catalogue, scenario, empty_reflection(scenario));
}

std::string scenario_of(const std::string& text) {
  for (const std::string& raw : lines_of(normalise_newlines(text))) {
    const std::string line = trim(raw);
    if (level2_heading(line)) break;
    const auto colon = line.find(':');
    if (colon != std::string::npos && lower(trim(line.substr(0, colon))) == "scenario")
      return trim(line.substr(colon + 1));
  }
  return "";
}

Reflection parse_reflection(const std::string& raw_text, const std::string& origin,
                            const Scenario& scenario) {
  const auto fail = [&](int line, const std::string& message) -> ReflectionError {
    return ReflectionError(line > 0 ? fmt::format("{}:{}: {}", origin, line, message)
                                    : fmt::format("{}: {}", origin, message));
  };
  if (const auto bad = find_invalid_utf8(raw_text))
    throw ReflectionError(fmt::format(
        "{}:{}:{}: not valid UTF-8 (byte 0x{:02X}); save the file as UTF-8 and try again", origin,
        bad->line, bad->column, bad->byte));
  const std::string text = normalise_newlines(raw_text);
  if (trim(text).empty())
    throw fail(0,
               "the file is empty; start from the template (ethics-reflection --template "
               "--scenario " +
                   scenario.id + ")");

  Reflection r = empty_reflection(scenario);
  std::vector<std::vector<std::string>> bodies(scenario.questions.size());
  std::vector<int> heading_line(scenario.questions.size(), 0);
  int safety_line = 0;
  std::vector<std::string> safety_lines;
  std::vector<int> safety_line_numbers;
  enum class Section { header, question, safety } section = Section::header;
  std::size_t current = 0;
  std::string declared_scenario;
  int declared_line = 0;

  bool in_comment = false;
  int comment_start = 0;
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const int number = static_cast<int>(k) + 1;
    // Strip comments (which may span lines); note the session's "unfinished" marker.
    std::string visible;
    bool had_comment = false, marker = false;
    const std::string& line = lines[k];
    std::size_t p = 0;
    while (p <= line.size()) {
      if (in_comment) {
        const auto end = line.find("-->", p);
        const std::string inside =
            line.substr(p, end == std::string::npos ? std::string::npos : end - p);
        if (starts_with(trim(inside), unfinished_marker)) marker = true;
        if (end == std::string::npos) break;
        in_comment = false;
        p = end + 3;
      } else {
        const auto start = line.find("<!--", p);
        visible += line.substr(p, start == std::string::npos ? std::string::npos : start - p);
        if (start == std::string::npos) break;
        in_comment = true;
        had_comment = true;
        comment_start = number;
        p = start + 4;
      }
    }
    if (in_comment) had_comment = true;
    if (marker && section == Section::question) r.unfinished[current] = true;
    if (had_comment && trim(visible).empty()) continue;  // a comment-only line adds nothing

    const std::string t = trim(visible);
    if (const auto heading = level2_heading(t)) {
      if (const int n = question_number(*heading); n > 0) {
        if (n > static_cast<int>(scenario.questions.size()))
          throw fail(number, fmt::format("'## Q{}' but scenario '{}' has {} questions", n,
                                         scenario.id, scenario.questions.size()));
        current = static_cast<std::size_t>(n - 1);
        if (heading_line[current] > 0)
          throw fail(number, fmt::format("a second '## Q{}' heading (the first is on line {})", n,
                                         heading_line[current]));
        heading_line[current] = number;
        section = Section::question;
      } else if (starts_with(lower(*heading), "safety")) {
        if (!scenario.safety)
          throw fail(number, fmt::format("scenario '{}' has no safety computation; remove the "
                                         "'## {}' section",
                                         scenario.id, *heading));
        if (safety_line > 0)
          throw fail(number, fmt::format("a second '## {}' heading (the first is on line {})",
                                         safety_heading, safety_line));
        safety_line = number;
        section = Section::safety;
      } else {
        throw fail(number,
                   fmt::format("unknown heading '## {}': use '## Q<n>: ...' for the "
                               "questions{} and ### for headings inside an answer",
                               *heading, scenario.safety ? ", '## Safety computation'" : ""));
      }
      continue;
    }
    switch (section) {
      case Section::header: {
        const auto colon = t.find(':');
        if (colon == std::string::npos) break;
        const std::string key = lower(trim(t.substr(0, colon)));
        const std::string value = trim(t.substr(colon + 1));
        if (key == "scenario") {
          declared_scenario = value;
          declared_line = number;
        } else if (key == "student") {
          r.student = value;
        }
        break;
      }
      case Section::question:
        bodies[current].push_back(unescape_line(visible));
        break;
      case Section::safety:
        safety_lines.push_back(visible);
        safety_line_numbers.push_back(number);
        break;
    }
  }
  if (in_comment)
    throw fail(comment_start,
               "a comment '<!--' is never closed with '-->' (everything after it "
               "would be ignored)");
  if (!declared_scenario.empty() && declared_scenario != scenario.id)
    throw fail(declared_line, fmt::format("the file is a reflection on scenario '{}', not '{}'",
                                          declared_scenario, scenario.id));
  for (std::size_t i = 0; i < scenario.questions.size(); ++i)
    if (heading_line[i] == 0)
      throw fail(0, fmt::format("missing heading '## Q{}: {}' (keep one '## Q<n>' heading per "
                                "question, also when the answer is empty)",
                                i + 1,
                                scenario.questions[i].substr(0, 40) +
                                    (scenario.questions[i].size() > 40 ? "..." : "")));
  if (scenario.safety && safety_line == 0)
    throw fail(0, fmt::format("missing heading '## {}' (scenario '{}' asks for the safety "
                              "numbers there)",
                              safety_heading, scenario.id));
  for (std::size_t i = 0; i < bodies.size(); ++i) r.answers[i] = join_lines(bodies[i]);
  std::vector<std::string> notes;
  for (std::size_t k = 0; k < safety_lines.size(); ++k) {
    const std::string t = trim(safety_lines[k]);
    const auto colon = t.find(':');
    const SafetyField* field =
        colon == std::string::npos ? nullptr : find_safety_field(t.substr(0, colon));
    if (!field) {
      notes.push_back(unescape_line(safety_lines[k]));
      continue;
    }
    if (r.safety.count(field->id) && !trim(r.safety[field->id]).empty() &&
        !trim(t.substr(colon + 1)).empty())
      throw fail(safety_line_numbers[k], fmt::format("'{}' is given twice", field->key));
    if (!trim(t.substr(colon + 1)).empty() || !r.safety.count(field->id))
      r.safety[field->id] = trim(t.substr(colon + 1));
  }
  r.safety_notes = join_lines(notes);
  for (std::size_t i = 0; i < r.answers.size(); ++i)
    if (!r.answered(i)) r.unfinished[i] = false;
  return r;
}

LoadedReflection load_reflection(const Catalogue& catalogue, const std::string& path,
                                 const std::string& scenario_id) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw ReflectionError(e.what());
  }
  LoadedReflection out;
  out.path = path;
  if (const auto bad = find_invalid_utf8(text))
    throw ReflectionError(fmt::format(
        "{}:{}:{}: not valid UTF-8 (byte 0x{:02X}); save the file as UTF-8 and try again", path,
        bad->line, bad->column, bad->byte));
  if (trim(text).empty())
    throw ReflectionError(path +
                          ": the file is empty; start from the template "
                          "(ethics-reflection --template --scenario ID)");
  std::string id = scenario_id.empty() ? scenario_of(text) : scenario_id;
  if (id.empty())
    throw ReflectionError(path +
                          ": no 'scenario: <id>' line before the first heading; add one "
                          "or pass --scenario ID");
  try {
    out.scenario = &catalogue.scenario(id);
  } catch (const std::invalid_argument& e) {
    throw ReflectionError(path + ": " + e.what());
  }
  out.reflection = parse_reflection(text, path, *out.scenario);
  return out;
}

}  // namespace dynlab::ethics
