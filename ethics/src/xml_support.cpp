#include "xml_support.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "dynlab/ethics/text.hpp"
#include "dynlab/util/files.hpp"
#include "dynlab/util/numbers.hpp"
#include "dynlab/util/xml.hpp"

namespace dynlab::ethics::detail {

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

}  // namespace

XmlFile::XmlFile(std::string text, std::string origin)
    : text_(std::move(text)), origin_(std::move(origin)) {
  try {
    parse_xml(doc_, text_, origin_);
  } catch (const XmlError& e) {
    throw DataError(e.what());
  }
}

XmlFile XmlFile::load(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::runtime_error& e) {
    throw DataError(e.what());
  }
  return XmlFile(std::move(text), path);
}

SourceLocation XmlFile::location(const pugi::xml_node& node) const {
  const TextPosition p = text_position(text_, node.offset_debug());
  SourceLocation loc;
  loc.file = origin_;
  loc.line = p.line;
  loc.column = p.column;
  return loc;
}

std::string XmlFile::where(const pugi::xml_node& node) const {
  const SourceLocation loc = location(node);
  return fmt::format("{}:{}:{}", loc.file, loc.line, loc.column);
}

void XmlFile::fail(const pugi::xml_node& node, const std::string& message) const {
  throw DataError(where(node) + ": error: " + message);
}

pugi::xml_node XmlFile::root(const char* name, const char* format) const {
  const pugi::xml_node r = doc_.document_element();
  if (!r) throw DataError(origin_ + ":1:1: error: the file has no XML element");
  if (std::string(r.name()) != name)
    fail(r, fmt::format("the root element is <{}>; expected <{}>", r.name(), name));
  const std::string f = r.attribute("format").value();
  if (f != format) fail(r, fmt::format("format=\"{}\": expected format=\"{}\"", f, format));
  const std::string v = r.attribute("version").value();
  if (v != "1") fail(r, fmt::format("version=\"{}\": this program reads version 1", v));
  return r;
}

std::string XmlFile::attribute(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_attribute a = node.attribute(name);
  const std::string value = trim(a.value());
  if (!a || value.empty())
    fail(node, fmt::format("<{}> needs the attribute {}=\"...\"", node.name(), name));
  return value;
}

std::string XmlFile::attribute_or(const pugi::xml_node& node, const char* name,
                                  const std::string& fallback) const {
  const pugi::xml_attribute a = node.attribute(name);
  return a ? trim(a.value()) : fallback;
}

double XmlFile::number(const pugi::xml_node& node, const char* name) const {
  const std::string value = attribute(node, name);
  const auto x = parse_number(value);
  if (!x) fail(node, fmt::format("{}=\"{}\" is not a finite number", name, value));
  return *x;
}

std::string XmlFile::text(const pugi::xml_node& node, bool required) const {
  std::string raw;
  for (const pugi::xml_node& c : node.children())
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) raw += c.value();
  std::string out;
  bool space = false;
  for (char c : trim(raw)) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      space = true;
    } else {
      if (space) out += ' ';
      space = false;
      out += c;
    }
  }
  if (required && out.empty()) fail(node, fmt::format("<{}> must not be empty", node.name()));
  return out;
}

pugi::xml_node XmlFile::child(const pugi::xml_node& node, const char* name) const {
  const pugi::xml_node c = node.child(name);
  if (!c) fail(node, fmt::format("<{}> has no <{}>", node.name(), name));
  if (c.next_sibling(name)) fail(c.next_sibling(name), fmt::format("a second <{}>", name));
  return c;
}

void XmlFile::only(const pugi::xml_node& node, const std::vector<std::string>& elements,
                   const std::vector<std::string>& attributes) const {
  for (const pugi::xml_node& c : node.children()) {
    if (c.type() != pugi::node_element) continue;
    if (std::find(elements.begin(), elements.end(), c.name()) == elements.end())
      fail(c, fmt::format("unknown element <{}> in <{}> (known: {})", c.name(), node.name(),
                          join(elements)));
  }
  for (const pugi::xml_attribute& a : node.attributes()) {
    if (std::find(attributes.begin(), attributes.end(), a.name()) == attributes.end())
      fail(node, fmt::format("unknown attribute {}=\"...\" on <{}> (known: {})", a.name(),
                             node.name(), join(attributes)));
  }
}

}  // namespace dynlab::ethics::detail
