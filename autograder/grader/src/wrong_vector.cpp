#include "dynlab/grader/wrong_vector.hpp"

#include <fmt/format.h>

#include <cmath>

#include "dynlab/grader/assignment.hpp"
#include "dynlab/util/number_format.hpp"

namespace dynlab::grader {

namespace {

std::optional<Vec3> vector_at(const json& outputs, const std::string& key, int link) {
  if (!outputs.is_object() || !outputs.contains(key)) return std::nullopt;
  const json& per_link = outputs[key];
  if (!per_link.is_array() || link < 1 || static_cast<std::size_t>(link) > per_link.size()) return std::nullopt;
  const json& v = per_link[static_cast<std::size_t>(link - 1)];
  if (!v.is_array() || v.size() != 3) return std::nullopt;
  Vec3 out;
  for (int k = 0; k < 3; ++k) {
    if (!v[static_cast<std::size_t>(k)].is_number()) return std::nullopt;
    out[k] = v[static_cast<std::size_t>(k)].get<double>();
  }
  if (!out.allFinite()) return std::nullopt;
  return out;
}

/// The first link (from 1) whose vector of output `spec` is outside its tolerance; 0: none.
int first_wrong_link(const OutputSpec& spec, const json& expected, const json& actual) {
  if (!expected.is_array() || !actual.is_array() || expected.size() != actual.size()) return 0;
  for (int link = 1; link <= static_cast<int>(expected.size()); ++link) {
    const auto e = vector_at(json{{"v", expected}}, "v", link), a = vector_at(json{{"v", actual}}, "v", link);
    if (!e || !a) return 0;
    for (int k = 0; k < 3; ++k)
      if (!within_tolerance(spec, (*e)[k], (*a)[k])) return link;
  }
  return 0;
}

/// The link of a tag: "first-wrong:trace.v_dot:link-2" names it; "first-wrong:v_dot" (an output
/// of outward_pass or inward_pass, all links at once) has it found as the feedback finds it.
int link_of(const CaseResult& c, const std::string& tag, const std::string& quantity, std::string* key) {
  const std::size_t colon = tag.find(":link-");
  if (colon != std::string::npos) {
    *key = "trace." + quantity;
    try {
      return std::stoi(tag.substr(colon + 6));
    } catch (const std::exception&) {
      return 0;
    }
  }
  *key = quantity;
  if (!c.expected.is_object() || !c.expected.contains(quantity) || !c.actual.is_object() ||
      !c.actual.contains(quantity))
    return 0;
  const OutputSpec* spec = find_output(find_assignment("newton-euler"), c.function, quantity);
  return spec ? first_wrong_link(*spec, c.expected[quantity], c.actual[quantity]) : 0;
}

}  // namespace

std::optional<WrongVector> first_wrong_vector(const CaseResult& c) {
  if (c.passed) return std::nullopt;
  for (const std::string& tag : c.tags) {
    if (tag.rfind("first-wrong:", 0) != 0) continue;
    std::string quantity = tag.substr(tag.find(':') + 1);
    quantity = quantity.substr(0, quantity.find(':'));
    if (quantity.rfind("trace.", 0) == 0) quantity = quantity.substr(6);
    // The assignment's spec names the quantity's symbol, unit and kind: one vector per link.
    const OutputSpec* spec = trace_output(quantity);
    if (!spec || spec->layout != Layout::per_link) continue;
    WrongVector w;
    w.quantity = quantity;
    std::string key;
    w.link = link_of(c, tag, quantity, &key);
    if (w.link < 1) continue;
    const auto e = vector_at(c.expected, key, w.link);
    const auto a = vector_at(c.actual, key, w.link);
    if (!e || !a) continue;
    w.expected = *e;
    w.actual = *a;
    w.symbol = spec->symbol;
    w.unit = spec->unit;
    w.angular = spec->angular;
    return w;
  }
  return std::nullopt;
}

std::string wrong_vector_name(const WrongVector& w) { return fmt::format("{} of link {}", w.symbol, w.link); }

std::string vector_text(const Vec3& v, const WrongVector& w) {
  const double size = std::max(w.expected.norm(), w.actual.norm());
  const NumberStyle style = NumberStyle::significant(4).clipped_relative_to(size, 1e-9);
  return fmt::format("({}, {}, {}) {}", format_number(v.x(), style), format_number(v.y(), style),
                     format_number(v.z(), style), w.unit);
}

}  // namespace dynlab::grader
