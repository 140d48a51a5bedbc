// The workbook's title page and contents page.
#pragma once

#include <string>
#include <vector>

#include "writer.hpp"

namespace dynlab::workbook {

void title_page(Writer& w);

struct TocEntry {
  std::string title, dest;
};
/// The contents: one linked line per entry with the page the dry pass found for its dest.
void contents_page(Writer& w, const std::vector<TocEntry>& entries);

}  // namespace dynlab::workbook
