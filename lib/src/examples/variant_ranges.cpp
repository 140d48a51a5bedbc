// Reading the ranges of the students' variants (student_variant.hpp): lib/data/student-variants.xml.
#include <cmath>
#include <set>
#include <stdexcept>

#include "dynlab/examples/student_variant.hpp"
#include "dynlab/util/numbers.hpp"
#include "dynlab/util/xml.hpp"
#include "variant_fields.hpp"

namespace dynlab::examples {

// Written by CMake from lib/data/student-variants.xml (the data is not code: it is only embedded).
extern const char* const shipped_variant_ranges_text;
extern const char* const shipped_variant_ranges_file;

namespace {

constexpr int max_values = 100000;

struct Reader {
  const std::string& file;
  std::string_view text;

  [[noreturn]] void refuse(const pugi::xml_node& node, const std::string& what) const {
    throw std::invalid_argument(where(file, text, node) + ": error: " + what);
  }
  std::string text_of(const pugi::xml_node& node, const char* attribute) const {
    const pugi::xml_attribute a = node.attribute(attribute);
    if (!a) refuse(node, std::string("<") + node.name() + "> needs " + attribute + "=\"...\"");
    return a.value();
  }
  double number(const pugi::xml_node& node, const char* attribute) const {
    const std::optional<double> v = parse_number(text_of(node, attribute));
    if (!v || std::abs(*v) > 1e6) refuse(node, std::string(attribute) + " is not a finite number of at most 1e6");
    return *v;
  }
  VariantParameter parameter(const pugi::xml_node& example, const pugi::xml_node& node) const {
    VariantParameter p{example.attribute("name").value(), text_of(node, "name"), text_of(node, "unit")};
    const detail::VariantField* field = detail::find_variant_field(p.example, p.name);
    if (field == nullptr) refuse(node, "no parameter '" + p.name + "' of example '" + p.example + "' can vary");
    if (p.unit != field->unit) refuse(node, "'" + p.name + "' is in " + field->unit + ", not '" + p.unit + "'");
    p.min = number(node, "min");
    p.max = number(node, "max");
    p.step = number(node, "step");
    if (!(p.step > 0)) refuse(node, "step must be positive");
    if (p.min > p.max) refuse(node, "min is larger than max");
    if ((p.max - p.min) / p.step >= max_values) refuse(node, "more than 100000 values: a larger step");
    return p;
  }
};

}  // namespace

int VariantParameter::count() const {
  return static_cast<int>(std::floor((max - min) / step + 1e-9)) + 1;
}

VariantRanges parse_variant_ranges(std::string_view text, const std::string& file) {
  pugi::xml_document doc;
  parse_xml(doc, text, file);
  const Reader r{file, text};
  const pugi::xml_node root = doc.child("student-variants");
  if (!root) r.refuse(doc.first_child(), "the root element must be <student-variants>");
  VariantRanges ranges;
  ranges.file = file;
  std::set<std::string> seen;
  for (const pugi::xml_node& node : root.children()) {
    if (node.type() != pugi::node_element) continue;
    if (std::string(node.name()) == "check") {
      const std::string name = r.text_of(node, "name");
      bool known = false;
      for (const char* c : detail::variant_checks) known = known || name == c;
      if (!known) r.refuse(node, "no check '" + name + "'");
      ranges.checks[name] = r.number(node, "value");
      continue;
    }
    if (std::string(node.name()) != "example") r.refuse(node, std::string("unknown element <") + node.name() + ">");
    r.text_of(node, "name");
    for (const pugi::xml_node& p : node.children("parameter")) {
      ranges.parameters.push_back(r.parameter(node, p));
      if (!seen.insert(ranges.parameters.back().example + "." + ranges.parameters.back().name).second)
        r.refuse(p, "'" + ranges.parameters.back().name + "' is stated twice");
    }
  }
  for (const char* c : detail::variant_checks)
    if (ranges.checks.count(c) == 0) r.refuse(root, std::string("<check name=\"") + c + "\" value=\"...\"/> is missing");
  return ranges;
}

const VariantRanges& shipped_variant_ranges() {
  static const VariantRanges ranges = parse_variant_ranges(shipped_variant_ranges_text, shipped_variant_ranges_file);
  return ranges;
}

void check_student_id(const std::string& id) {
  const auto ok = [](char c, bool first) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    return alnum || (!first && (c == '.' || c == '_' || c == '-'));
  };
  bool valid = !id.empty() && id.size() <= 64;
  for (std::size_t i = 0; valid && i < id.size(); ++i) valid = ok(id[i], i == 0);
  if (!valid)
    throw std::invalid_argument("student ID '" + id.substr(0, 80) +
                                "': give 1 to 64 of A-Z a-z 0-9 . _ -, starting with a letter or digit");
}

}  // namespace dynlab::examples
