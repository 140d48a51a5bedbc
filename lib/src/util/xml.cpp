#include "dynlab/util/xml.hpp"

#include <algorithm>

namespace dynlab {

TextPosition text_position(std::string_view text, std::ptrdiff_t byte_offset) {
  TextPosition p;
  const auto end = std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(byte_offset, 0)), text.size());
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {  // not a continuation byte
      ++p.column;
    }
  }
  return p;
}

std::string where(const std::string& file, std::string_view text, std::ptrdiff_t byte_offset) {
  const TextPosition p = text_position(text, byte_offset);
  return file + ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
}

std::string where(const std::string& file, std::string_view text, const pugi::xml_node& node) {
  return where(file, text, node.offset_debug());
}

void parse_xml(pugi::xml_document& doc, std::string_view text, const std::string& file) {
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed) throw XmlError(where(file, text, parsed.offset) + ": error: malformed XML: " + parsed.description());
}

}  // namespace dynlab
