// Where a document's PDF goes: a file, memory, or nowhere (a measuring pass). The one place a
// flowing document's Cairo PDF surface is made and finished.
//
// Example:
//   document::PdfOutput out = document::PdfOutput::memory({"Title", "dynlab", "dynlab ethics",
//   ""}); { document::Document d(out.surface(), {}); d.new_page(); d.paragraph("Hello"); } const
//   std::string pdf = out.finish();
#pragma once

#include <cairo.h>

#include <memory>
#include <string>

namespace dynlab::document {

/// The PDF's metadata; empty fields are left out.
struct PdfMetadata {
  std::string title, author, creator, subject;
};

class PdfOutput {
 public:
  static constexpr double a4_width = 595.276, a4_height = 841.89;  ///< in points

  /// A4 pages written by Cairo into `path` (e.g. the temporary file of an atomic write).
  static PdfOutput file(const std::string& path, const PdfMetadata& metadata);
  /// A4 pages kept in memory; finish() returns them.
  static PdfOutput memory(const PdfMetadata& metadata);
  /// A4 pages thrown away: for a pass that only measures (page numbers of a contents page).
  static PdfOutput discard();

  PdfOutput(PdfOutput&& other) noexcept;
  PdfOutput& operator=(PdfOutput&& other) noexcept;
  PdfOutput(const PdfOutput&) = delete;
  PdfOutput& operator=(const PdfOutput&) = delete;
  ~PdfOutput();

  cairo_surface_t* surface() const { return surface_; }
  /// Ends the last page and the file; returns the bytes (empty unless `memory`). Throws
  /// std::runtime_error with Cairo's message when the PDF could not be written. Destroy every
  /// Document drawing on the surface first.
  std::string finish();

 private:
  PdfOutput(cairo_surface_t* surface, std::unique_ptr<std::string> bytes);
  static void describe(cairo_surface_t* surface, const PdfMetadata& metadata);
  cairo_surface_t* surface_ = nullptr;
  std::unique_ptr<std::string> bytes_;  ///< where Cairo's stream writes (stable address)
};

}  // namespace dynlab::document
