#include "dynlab/grader/cases.hpp"

#include <fmt/format.h>

#include <pugixml.hpp>
#include <sstream>
#include <stdexcept>

#include "dynlab/util/files.hpp"
#include "dynlab/util/xml.hpp"
#include "dynlab/util/numbers.hpp"

namespace dynlab::grader {

namespace {


std::string numbers_text(const json& values) {
  std::string s;
  for (const json& v : values) s += (s.empty() ? "" : " ") + fmt::format("{}", v.get<double>());
  return s;
}

void write_value(pugi::xml_node node, const std::string& name, const json& value) {
  node.append_attribute("name") = name.c_str();
  if (value.is_string()) {
    node.append_attribute("string") = value.get<std::string>().c_str();
  } else if (value.is_number()) {
    node.append_attribute("number") = fmt::format("{}", value.get<double>()).c_str();
  } else if (value.is_array() && !value.empty() && value[0].is_array()) {
    std::string all;
    for (const json& row : value) all += (all.empty() ? "" : "  ") + numbers_text(row);
    node.append_attribute("rows") = static_cast<unsigned>(value.size());
    node.append_attribute("cols") = static_cast<unsigned>(value[0].size());
    node.append_attribute("matrix") = all.c_str();
  } else if (value.is_array()) {
    node.append_attribute("vector") = numbers_text(value).c_str();
  } else {
    throw std::invalid_argument("case value '" + name + "' is neither a string, a number, a vector nor a matrix");
  }
}

class Reader {
 public:
  Reader(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

  CaseSet read() {
    pugi::xml_document doc;
    parse_xml(doc, text_, path_);  // XmlError (a runtime_error) names path:line:column
    const pugi::xml_node root = doc.child("cases");
    if (!root) throw std::runtime_error(path_ + ": the root element must be <cases>");
    CaseSet set;
    set.assignment = root.attribute("assignment").value();
    set.set = root.attribute("set").value();
    set.seed = root.attribute("seed").as_uint();
    for (const pugi::xml_node c : root.children()) {
      if (c.type() != pugi::node_element) continue;
      if (std::string(c.name()) != "case") fail(c, "unknown element <" + std::string(c.name()) + ">");
      Case k;
      k.id = c.attribute("id").value();
      k.function = c.attribute("function").value();
      k.weight = c.attribute("weight").as_double(1);
      k.note = c.attribute("note").value();
      if (k.id.empty() || k.function.empty()) fail(c, "a <case> needs an id and a function");
      k.inputs = json::object();
      k.expected = json::object();
      for (const pugi::xml_node v : c.children()) {
        if (v.type() != pugi::node_element) continue;
        const std::string kind = v.name();
        if (kind != "input" && kind != "expected") fail(v, "unknown element <" + kind + ">");
        (kind == "input" ? k.inputs : k.expected)[v.attribute("name").value()] = value(v);
      }
      set.cases.push_back(std::move(k));
    }
    return set;
  }

 private:
  std::string path_, text_;

  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& message) const {
    throw std::runtime_error(where(path_, text_, node) + ": " + message);
  }

  std::vector<double> numbers(const pugi::xml_node& node, const char* attribute) const {
    const auto values = parse_number_list(node.attribute(attribute).value());
    if (!values) fail(node, std::string("'") + attribute + "' is not a list of finite numbers");
    return *values;
  }

  json value(const pugi::xml_node& node) const {
    if (node.attribute("string")) return node.attribute("string").value();
    if (node.attribute("number")) return numbers(node, "number").at(0);
    if (node.attribute("vector")) return numbers(node, "vector");
    if (node.attribute("matrix")) {
      const auto v = numbers(node, "matrix");
      const std::size_t rows = node.attribute("rows").as_uint(), cols = node.attribute("cols").as_uint();
      if (rows * cols != v.size()) fail(node, "rows x cols does not match the number of values");
      json m = json::array();
      for (std::size_t i = 0; i < rows; ++i)
        m.push_back(std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(i * cols),
                                        v.begin() + static_cast<std::ptrdiff_t>((i + 1) * cols)));
      return m;
    }
    fail(node, "a value needs one of string, number, vector, matrix");
  }
};

void flatten_into(const json& object, const std::string& prefix, json& out) {
  for (const auto& [key, value] : object.items()) {
    if (value.is_object())
      flatten_into(value, prefix + key + ".", out);
    else
      out[prefix + key] = value;
  }
}

}  // namespace

json flatten(const json& object) {
  json out = json::object();
  if (object.is_object()) flatten_into(object, "", out);
  return out;
}

CaseSet read_cases(const std::string& path) { return Reader(path, read_file(path)).read(); }

std::string cases_to_xml(const CaseSet& set) {
  pugi::xml_document doc;
  pugi::xml_node root = doc.append_child("cases");
  root.append_attribute("assignment") = set.assignment.c_str();
  root.append_attribute("set") = set.set.c_str();
  root.append_attribute("generator") = "make-cases";
  root.append_attribute("seed") = set.seed;
  for (const Case& c : set.cases) {
    pugi::xml_node n = root.append_child("case");
    n.append_attribute("id") = c.id.c_str();
    n.append_attribute("function") = c.function.c_str();
    n.append_attribute("weight") = fmt::format("{}", c.weight).c_str();
    if (!c.note.empty()) n.append_attribute("note") = c.note.c_str();
    for (const auto& [name, v] : c.inputs.items()) write_value(n.append_child("input"), name, v);
    for (const auto& [name, v] : c.expected.items()) write_value(n.append_child("expected"), name, v);
  }
  std::ostringstream out;
  doc.save(out, "  ");
  return out.str();
}

void write_cases(const CaseSet& set, const std::string& path) { write_file_atomically(path, cases_to_xml(set)); }

}  // namespace dynlab::grader
