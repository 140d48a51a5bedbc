#include "lesson.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <vector>

#include "dynlab/cli/format.hpp"
#include "dynlab/cli/input_policy.hpp"
#include "dynlab/util/number_format.hpp"
#ifdef DYNLAB_HAVE_FIGURES
#include <filesystem>

#include "dynlab/figures/figures.hpp"
#include "dynlab/util/files.hpp"
#endif

namespace dynlab::lesson {

namespace {

#ifdef DYNLAB_HAVE_FIGURES
/// --figure NAME (repeatable): the only diagrams --figures writes, when given.
std::vector<std::string>& chosen_figures() {
  static std::vector<std::string> names;
  return names;
}

/// The lesson's diagrams that --figures writes: all of `names`, or those --figure chose (each one
/// of them; another is refused, naming the lesson's).
std::vector<std::string> figures_to_write(const std::vector<std::string>& names) {
  if (chosen_figures().empty()) return names;
  std::string all;
  for (const std::string& name : names) all += (all.empty() ? "" : ", ") + name;
  for (const std::string& chosen : chosen_figures())
    if (std::find(names.begin(), names.end(), chosen) == names.end())
      throw cli::UsageError("--figure " + chosen + ": this run draws " + all);
  std::vector<std::string> out;
  for (const std::string& name : names)
    if (std::find(chosen_figures().begin(), chosen_figures().end(), name) != chosen_figures().end())
      out.push_back(name);
  return out;
}
#endif

std::string map_chars(const std::string& text, const std::map<char, const char*>& table) {
  std::string out;
  for (char c : text) {
    const auto it = table.find(c);
    out += it == table.end() ? std::string(1, c) : std::string(it->second);
  }
  return out;
}

}  // namespace

std::string sup(const std::string& text) {
  static const std::map<char, const char*> table = {
      {'0', "⁰"}, {'1', "¹"}, {'2', "²"}, {'3', "³"}, {'4', "⁴"}, {'5', "⁵"}, {'6', "⁶"},
      {'7', "⁷"}, {'8', "⁸"}, {'9', "⁹"}, {'i', "ⁱ"}, {'n', "ⁿ"}, {'+', "⁺"}, {'-', "⁻"},
      {'(', "⁽"}, {')', "⁾"}, {'T', "ᵀ"}, {'C', "ᶜ"}, {'A', "ᴬ"}, {'B', "ᴮ"}, {'U', "ᵁ"}};
  return map_chars(text, table);
}

std::string sub(const std::string& text) {
  static const std::map<char, const char*> table = {
      {'0', "₀"}, {'1', "₁"}, {'2', "₂"}, {'3', "₃"}, {'4', "₄"}, {'5', "₅"}, {'6', "₆"},
      {'7', "₇"}, {'8', "₈"}, {'9', "₉"}, {'i', "ᵢ"}, {'+', "₊"}, {'-', "₋"}, {'(', "₍"},
      {')', "₎"}, {'p', "ₚ"}, {'C', "C"}};
  return map_chars(text, table);
}

std::string framed(const std::string& symbol, const std::string& frame, const std::string& index) {
  return sup(frame) + symbol + sub(index);
}

std::string csv(const Vec3& v) { return format_row(v, NumberStyle::significant(4), ","); }

Vec3 vector_or(const std::string& text, const std::string& what, const Vec3& example_value) {
  return text.empty() ? example_value : Vec3(cli::fixed_vector(text, 3, what));
}

std::string cell(double value) {
  cli::require_finite_result(MatX::Constant(1, 1, value));
  return fmt::format("{:>10}", format_number(value));
}

std::size_t display_width(const std::string& text) {
  std::size_t width = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t len = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
    // Combining diacritical marks (U+0300..U+036F: the dots of q̇, q̈) take no column.
    const bool combining = len == 2 && (c == 0xCC || (c == 0xCD && static_cast<unsigned char>(text[i + 1]) < 0xB0));
    if (!combining) ++width;
    i += len;
  }
  return width;
}

std::string pad(const std::string& text, std::size_t width) {
  const std::size_t w = display_width(text);
  return w >= width ? text : text + std::string(width - w, ' ');
}

void add_figures_option(CLI::App& app, std::string& dir) {
#ifdef DYNLAB_HAVE_FIGURES
  CLI::Option* figures =
      app.add_option("--figures", dir, "also write this lesson's diagrams (PNG and SVG) into DIR");
  app.add_option("--figure", chosen_figures(),
                 "with --figures: write only this diagram (repeatable)")
      ->needs(figures);
#else
  (void)app;
  (void)dir;
#endif
}

void write_figures(const std::string& dir, const std::vector<std::string>& names,
                   const FigureState& state) {
  if (dir.empty()) return;
#ifdef DYNLAB_HAVE_FIGURES
  const std::vector<std::string> written = figures_to_write(names);
  try {
    figures::prepare_output_folder(dir);
    // Every file is checked before the first is drawn: a refusal leaves nothing half-written.
    for (const std::string& name : written)
      for (const char* format : {"png", "svg"})
        check_writable_target((std::filesystem::path(dir) / (name + "." + format)).string());
    figures::Context context;
    if (state.rotating_body) context.state().rotating_body = *state.rotating_body;
    if (state.box) context.state().box = *state.box;
    if (state.statics) context.state().statics = *state.statics;
    if (state.session) context.state().session = *state.session;
    if (state.robot) context.state().robot = state.robot;
    if (state.q) context.state().q = *state.q;
    if (state.qd) context.state().qd = *state.qd;
    context.state().q_label = state.q_label;
    if (state.motion)
      context.state().motion =
          figures::FigureState::Motion{state.motion->t, state.motion->q, state.motion->qd,
                                       state.motion->qdd, state.motion->label};
    for (const std::string& name : written)
      for (const char* format : {"png", "svg"})
        std::cerr << "  wrote " << figures::generate(context, name, dir, figures::parse_format(format)).string() << "\n";
  } catch (const figures::FigureError& e) {
    throw cli::UsageError(std::string("--figures: ") + e.what());
  } catch (const WriteRefused& e) {
    throw cli::UsageError(std::string("--figures: ") + e.what());
  }
#else
  (void)names;
  (void)state;
#endif
}

Page::Page(bool json) : json_(json), color_(!json && cli::use_color()) {}

std::string Page::style(const char* code, const std::string& text) const {
  return color_ ? std::string("\033[") + code + "m" + text + "\033[0m" : text;
}

void Page::title(const std::string& text) {
  out_ += style("1", text) + "\n" + std::string(96, '=') + "\n";
}

void Page::section(const std::string& text) { out_ += "\n" + style("1;34", text) + "\n"; }

void Page::text(const std::string& paragraph) { out_ += paragraph + "\n"; }

void Page::equation(const std::string& formula) { out_ += "    " + style("36", formula) + "\n"; }

void Page::vector(const std::string& label, const VecX& v, const std::string& unit,
                  const std::string& note) {
  cli::require_finite_result(v);
  std::string cells;
  for (Eigen::Index i = 0; i < v.size(); ++i) cells += cell(v(i));
  std::string line = "  " + pad(label, 12) + "= [" + cells + " ]";
  if (!unit.empty()) line += " " + unit;
  if (!note.empty()) {  // on the same line when it fits 100 columns, else below
    if (display_width(line) + 3 + display_width(note) <= 100)
      line += "   " + style("2", note);
    else
      line += "\n" + std::string(16, ' ') + style("2", note);
  }
  out_ += line + "\n";
}

void Page::matrix(const std::string& label, const MatX& m, const std::string& unit) {
  cli::require_finite_result(m);
  out_ += "  " + label + (unit.empty() ? "" : "  [" + unit + "]") + " =\n";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    std::string cells;
    for (Eigen::Index j = 0; j < m.cols(); ++j) cells += cell(m(i, j));
    out_ += "    [" + cells + " ]\n";
  }
}

void Page::try_this(const std::string& suggestion) {
  out_ += "\n" + style("1;32", "Try this: ") + suggestion + "\n";
}

namespace {

/// Every number of a document, so that a scalar put in it directly is checked as a vector is.
void require_finite_document(const nlohmann::json& j) {
  if (j.is_number_float()) cli::require_finite_result(MatX::Constant(1, 1, j.get<double>()));
  if (j.is_structured())
    for (const nlohmann::json& child : j) require_finite_document(child);
}

}  // namespace

int Page::finish() {
  require_finite_document(doc_);
  if (json_)
    std::cout << doc_.dump() << "\n";
  else
    std::cout << out_;
  return 0;
}

}  // namespace dynlab::lesson
