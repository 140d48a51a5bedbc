#include "dynlab/ethics/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <numeric>

#include "dynlab/ethics/safety.hpp"
#include "dynlab/ethics/text.hpp"
#include "dynlab/html/page.hpp"
#include "dynlab/plot2d/bar_chart.hpp"
#include "dynlab/plot2d/histogram.hpp"
#include "dynlab/plot2d/ticks.hpp"
#include "dynlab/util/escape.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::ethics {

namespace fs = std::filesystem;

namespace {

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

std::string image(const plot2d::Figure& figure, double w, double h, const std::string& alt) {
  return html::image(plot2d::render_figure(figure, plot2d::Format::png, {w, h}), alt,
                     static_cast<int>(std::lround(w * 1.4)), static_cast<int>(std::lround(h * 1.4)));
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Automatic points in a table column: "2.5 of 4" (one decimal, the maximum as typed).
std::string score(double points, double max) {
  return format_number(points, NumberStyle::decimals(1)) + " of " + format_number(max, NumberStyle::shortest());
}

/// A reference force: "213.4 N", or "unlimited" when no joint limits it.
std::string force(double newtons) {
  return std::isinf(newtons) ? std::string("unlimited") : format_number(newtons, NumberStyle::decimals(1)) + " N";
}

/// Replaces whole-word, case-insensitive occurrences of `word` in `text`.
void replace_word(std::string& text, const std::string& word, const std::string& by) {
  if (word.size() < 2) return;
  const std::string lw = lower(word);
  std::string lt = lower(text);
  std::size_t p = 0;
  while ((p = lt.find(lw, p)) != std::string::npos) {
    const bool start = p == 0 || !std::isalnum(static_cast<unsigned char>(lt[p - 1]));
    const std::size_t e = p + lw.size();
    const bool end = e >= lt.size() || !std::isalnum(static_cast<unsigned char>(lt[e]));
    if (start && end) {
      text.replace(p, lw.size(), by);
      lt.replace(p, lw.size(), by);
      p += by.size();
    } else {
      p = e;
    }
  }
}

}  // namespace

std::string anonymise(const std::string& input, const SummaryEntry& entry) {
  std::string text = input;
  // E-mail addresses and long digit runs (student numbers).
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    if (std::isdigit(static_cast<unsigned char>(text[i]))) {
      std::size_t e = i;
      while (e < text.size() && std::isdigit(static_cast<unsigned char>(text[e]))) ++e;
      out += e - i >= 5 ? "[id]" : text.substr(i, e - i);
      i = e;
      continue;
    }
    if (text[i] == '@') {
      std::size_t a = out.size();
      while (a > 0 && (std::isalnum(static_cast<unsigned char>(out[a - 1])) || out[a - 1] == '.' ||
                       out[a - 1] == '_' || out[a - 1] == '-' || out[a - 1] == '+'))
        --a;
      std::size_t e = i + 1;
      while (e < text.size() && (std::isalnum(static_cast<unsigned char>(text[e])) ||
                                 text[e] == '.' || text[e] == '-'))
        ++e;
      if (a < out.size() && e > i + 1) {
        out = out.substr(0, a) + "[email]";
        i = e;
        continue;
      }
    }
    out += text[i++];
  }
  text = out;
  std::vector<std::string> names = split_list(entry.reflection.student, ' ');
  for (const auto& piece : split_list(fs::path(entry.file).stem().string(), '-'))
    for (const auto& part : split_list(piece, '_')) names.push_back(part);
  std::vector<std::string> skip;  // words of the scenario id are not names
  if (entry.scenario) skip = split_list(entry.scenario->id, '-');
  for (const std::string& n : names) {
    if (std::find(skip.begin(), skip.end(), lower(n)) != skip.end()) continue;
    if (n.size() < 3 || std::all_of(n.begin(), n.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c));
        }))
      continue;
    replace_word(text, n, "[name]");
  }
  return text;
}

ClassSummary read_class(const Catalogue& catalogue, const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ReflectionError(dir + ": not a folder of reflections");
  ClassSummary summary;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".md") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  std::vector<std::pair<std::uint64_t, SummaryEntry>> read;
  for (const std::string& path : files) {
    const std::string name = fs::path(path).filename().string();
    try {
      const LoadedReflection loaded = load_reflection(catalogue, path);
      SummaryEntry entry;
      entry.file = name;
      entry.scenario = loaded.scenario;
      entry.reflection = loaded.reflection;
      entry.report = grade(catalogue, *loaded.scenario, loaded.reflection);
      entry.report.file = name;
      for (const auto& a : loaded.reflection.answers) entry.words += word_count(a);
      std::vector<std::string> ids;
      for (const Entry& p : catalogue.vocabulary.principles) ids.push_back(p.id);
      entry.principles = principle_evidence(catalogue, *loaded.scenario, loaded.reflection, ids);
      read.emplace_back(fnv1a(read_file(path)), std::move(entry));
    } catch (const std::invalid_argument& e) {
      std::string reason = e.what();
      if (reason.rfind(path, 0) == 0) reason = name + reason.substr(path.size());
      summary.unreadable.emplace_back(name, reason);
    }
  }
  std::stable_sort(read.begin(), read.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 0; k < read.size(); ++k) {
    read[k].second.label = fmt::format("R{}", k + 1);
    summary.entries.push_back(std::move(read[k].second));
  }
  return summary;
}

std::string summary_html(const Catalogue& catalogue, const ClassSummary& summary,
                         const std::string& title) {
  using html::Cell;
  const auto& entries = summary.entries;
  html::Page page(title);
  page.heading(1, title);
  int complete = 0;
  for (const auto& e : entries) complete += e.report.answered == e.report.questions ? 1 : 0;
  page.paragraph(
      fmt::format("{} reflections read, {} with every question answered{}. "
                  "Generated by ethics-reflection (dynlab). Reflections are labelled R1, R2, … in "
                  "an order unrelated to names; names, e-mail addresses and student numbers are "
                  "removed from the excerpts.",
                  entries.size(), complete,
                  summary.unreadable.empty()
                      ? ""
                      : fmt::format(", {} files could not be read", summary.unreadable.size())),
      "meta");

  // Completion per scenario.
  std::map<std::string, std::vector<const SummaryEntry*>> by_scenario;
  for (const auto& e : entries) by_scenario[e.scenario->id].push_back(&e);
  page.heading(2, "Completion");
  html::Table completion_table(
      {"scenario", "reflections", "all answered", "median words", "automatic points (mean)"});
  plot2d::BarChart completion;
  completion.title = "Reflections per scenario";
  completion.y.label = "reflections";
  completion.value_format = "%.0f";
  std::vector<double> submitted, done;
  for (const auto& [id, list] : by_scenario) {
    int all = 0;
    std::vector<double> w;
    double pts = 0, max = 0;
    for (const SummaryEntry* e : list) {
      all += e->report.answered == e->report.questions ? 1 : 0;
      w.push_back(e->words);
      pts += e->report.automatic_points();
      max = e->report.automatic_max();
    }
    completion_table.row({Cell::text(id), Cell::text(std::to_string(list.size()), "n"),
                          Cell::text(std::to_string(all), "n"),
                          Cell::text(format_number(median(w), NumberStyle::decimals(0)), "n"),
                          Cell::text(score(pts / static_cast<double>(list.size()), max), "n")});
    completion.categories.push_back(escape_markup(id));
    submitted.push_back(static_cast<double>(list.size()));
    done.push_back(all);
  }
  page.table(completion_table);

  std::vector<double> words;
  for (const auto& e : entries) words.push_back(e.words);
  std::string figures = "<div class=\"figures\">";
  if (!entries.empty()) {
    completion.add("submitted", submitted);
    completion.add("all questions answered", done);
    figures += image(completion, 330, 220, "bar chart: reflections per scenario, submitted and complete");
    plot2d::Histogram lengths;
    lengths.values = words;
    lengths.min = 0;
    lengths.title = "Length of the reflections";
    lengths.x.label = "words (all answers)";
    lengths.show_counts = true;
    const double mean =
        std::accumulate(words.begin(), words.end(), 0.0) / static_cast<double>(words.size());
    lengths.reference_lines = {{mean, "mean " + format_number(mean, NumberStyle::decimals(0))}};
    figures += image(lengths, 330, 220, "histogram: words per reflection");
  }
  page.markup(figures + "</div>\n");

  // Principles.
  page.heading(2, "Principles");
  page.paragraph_markup(
      "For each principle of the lecture: in how many reflections it is "
      "<em>named</em>, and in how many it is <em>tied to the scenario</em> (named in a sentence "
      "that also names a stakeholder or term of the scenario and reads as a sentence; see "
      "ethics/README.md). Required: the scenario asks for it.");
  html::Table principle_table({"principle", "named", "tied to the scenario", "required and tied"});
  plot2d::BarChart principles;
  principles.title = "Principles in the reflections";
  principles.y.label = "reflections";
  principles.value_format = "%.0f";
  std::vector<double> named, tied;
  for (const Entry& p : catalogue.vocabulary.principles) {
    int n = 0, t = 0, required = 0, required_tied = 0;
    for (const auto& e : entries) {
      for (const auto& ev : e.principles) {
        if (ev.principle != p.id) continue;
        n += ev.named ? 1 : 0;
        t += ev.tied ? 1 : 0;
        const auto req = e.scenario->required_principles();
        if (std::find(req.begin(), req.end(), p.id) != req.end()) {
          ++required;
          required_tied += ev.tied ? 1 : 0;
        }
      }
    }
    principle_table.row({Cell::text(p.title), Cell::text(std::to_string(n), "n"),
                         Cell::text(std::to_string(t), "n"),
                         Cell::text(fmt::format("{} of {}", required_tied, required), "n")});
    principles.categories.push_back(escape_markup(p.title));
    named.push_back(n);
    tied.push_back(t);
  }
  page.table(principle_table);
  if (!entries.empty()) {
    principles.add("named", named);
    principles.add("tied to the scenario", tied);
    page.markup("<div class=\"figures\">" +
                image(principles, 480, 230, "bar chart: reflections naming and applying each principle") +
                "</div>\n");
  }

  // Safety computations.
  bool any_safety = false;
  for (const auto& [id, list] : by_scenario)
    any_safety = any_safety || list.front()->scenario->safety;
  if (any_safety) {
    page.heading(2, "Safety computations");
    std::vector<std::string> header{"scenario"};
    for (const SafetyField& f : safety_fields()) header.push_back(f.key + ": right");
    html::Table safety(header);
    for (const auto& [id, list] : by_scenario) {
      const Scenario& s = *list.front()->scenario;
      if (!s.safety) continue;
      const SafetyReference ref = solve_safety(catalogue, *s.safety);
      std::vector<Cell> row{Cell::text(id)};
      for (const SafetyField& f : safety_fields()) {
        int right = 0;
        for (const SummaryEntry* e : list)
          for (const CheckResult& c : e->report.checks)
            if (c.name == "safety " + f.key && c.passed.value_or(false)) ++right;
        row.push_back(Cell::text(fmt::format("{} of {}", right, list.size()), "n"));
      }
      safety.row(row);
      Cell reference = Cell::text(
          fmt::format("reference ({}): force along u {}, limiting joint {}, strongest {}, safe: {} "
                      "(threshold {} N, {})",
                      s.safety->robot, force(ref.force_along), ref.limiting_joint, force(ref.strongest),
                      ref.safe ? "yes" : "no", format_number(ref.threshold.force, NumberStyle::shortest()),
                      ref.threshold.title),
          "meta");
      reference.colspan = 5;
      safety.row({reference});
    }
    page.table(safety);
  }

  // Excerpts: up to three per principle, from different reflections.
  page.heading(2, "Excerpts");
  page.paragraph("Sentences that tie a principle to the scenario, anonymised, at most three per "
                 "principle.");
  for (const Entry& p : catalogue.vocabulary.principles) {
    std::vector<std::string> quotes;
    for (const auto& e : entries) {
      if (quotes.size() >= 3) break;
      for (const auto& ev : e.principles)
        if (ev.principle == p.id && ev.tied)
          quotes.push_back(fmt::format(
              "<blockquote>{}<br><span class=\"meta\">{}, {}, Q{}</span></blockquote>\n",
              escape_markup(anonymise(ev.sentence, e)), e.label, escape_markup(e.scenario->id),
              ev.question));
    }
    if (quotes.empty()) continue;
    page.heading(3, p.title);
    for (const auto& q : quotes) page.markup(q);
  }

  // Per reflection.
  page.heading(2, "Reflections");
  html::Table reflections(
      {"", "scenario", "answered", "words", "automatic points", "principles tied"});
  for (const auto& e : entries) {
    std::string tied_names;
    for (const auto& ev : e.principles)
      if (ev.tied) tied_names += (tied_names.empty() ? "" : ", ") + ev.principle;
    reflections.row(
        {Cell::text(e.label), Cell::text(e.scenario->id),
         Cell::text(fmt::format("{} of {}", e.report.answered, e.report.questions), "n"),
         Cell::text(std::to_string(e.words), "n"),
         Cell::text(score(e.report.automatic_points(), e.report.automatic_max()), "n"),
         Cell::text(tied_names, "list")});
  }
  page.table(reflections);
  if (!summary.unreadable.empty()) {
    page.heading(2, "Files that could not be read", "warn");
    html::Table unreadable({"file", "reason"});
    for (const auto& [file, reason] : summary.unreadable)
      unreadable.row({Cell::text(file), Cell::text(reason)});
    page.table(unreadable);
  }
  return page.str();
}

}  // namespace dynlab::ethics
