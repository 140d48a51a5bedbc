// The support layer's XML scaffold: every reader of an XML file (robot files, URDF, ethics data,
// grader cases) parses through parse_xml and names places by one rule, FILE:LINE:COLUMN, with
// 1-based lines and columns that count UTF-8 characters (what an editor shows), not bytes.
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dynlab {

/// Malformed XML: "FILE:LINE:COLUMN: error: malformed XML: <pugixml's description>".
struct XmlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct TextPosition {
  int line = 1, column = 1;
};

/// The line and column of a byte offset into text (columns count UTF-8 characters).
TextPosition text_position(std::string_view text, std::ptrdiff_t byte_offset);

/// "FILE:LINE:COLUMN" of a byte offset into text.
std::string where(const std::string& file, std::string_view text, std::ptrdiff_t byte_offset);

/// "FILE:LINE:COLUMN" of a node of a document parsed from text.
std::string where(const std::string& file, std::string_view text, const pugi::xml_node& node);

/// Parses text (UTF-8) into doc; throws XmlError naming file:line:column when it is malformed.
/// pugixml reads no DTD and fetches no external entity, so nothing outside text is read.
void parse_xml(pugi::xml_document& doc, std::string_view text, const std::string& file);

}  // namespace dynlab
