#include "dynlab/document/pdf_output.hpp"

#include <cairo-pdf.h>

#include <stdexcept>
#include <utility>

namespace dynlab::document {

namespace {

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  if (closure)
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

cairo_surface_t* checked(cairo_surface_t* surface, const std::string& what) {
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS) return surface;
  const std::string why = cairo_status_to_string(cairo_surface_status(surface));
  cairo_surface_destroy(surface);
  throw std::runtime_error("cannot create " + what + ": " + why);
}

}  // namespace

PdfOutput::PdfOutput(cairo_surface_t* surface, std::unique_ptr<std::string> bytes)
    : surface_(surface), bytes_(std::move(bytes)) {}

PdfOutput::PdfOutput(PdfOutput&& other) noexcept
    : surface_(std::exchange(other.surface_, nullptr)), bytes_(std::move(other.bytes_)) {}

PdfOutput& PdfOutput::operator=(PdfOutput&& other) noexcept {
  std::swap(surface_, other.surface_);
  std::swap(bytes_, other.bytes_);
  return *this;
}

PdfOutput::~PdfOutput() {
  if (surface_) cairo_surface_destroy(surface_);
}

void PdfOutput::describe(cairo_surface_t* surface, const PdfMetadata& metadata) {
  const std::pair<cairo_pdf_metadata_t, const std::string*> fields[] = {
      {CAIRO_PDF_METADATA_TITLE, &metadata.title},
      {CAIRO_PDF_METADATA_AUTHOR, &metadata.author},
      {CAIRO_PDF_METADATA_CREATOR, &metadata.creator},
      {CAIRO_PDF_METADATA_SUBJECT, &metadata.subject}};
  for (const auto& [field, value] : fields)
    if (!value->empty()) cairo_pdf_surface_set_metadata(surface, field, value->c_str());
}

PdfOutput PdfOutput::file(const std::string& path, const PdfMetadata& metadata) {
  cairo_surface_t* s = checked(cairo_pdf_surface_create(path.c_str(), a4_width, a4_height),
                               "the PDF '" + path + "'");
  describe(s, metadata);
  return PdfOutput(s, nullptr);
}

PdfOutput PdfOutput::memory(const PdfMetadata& metadata) {
  auto bytes = std::make_unique<std::string>();
  cairo_surface_t* s =
      checked(cairo_pdf_surface_create_for_stream(append, bytes.get(), a4_width, a4_height),
              "a PDF surface");
  describe(s, metadata);
  return PdfOutput(s, std::move(bytes));
}

PdfOutput PdfOutput::discard() {
  return PdfOutput(
      checked(cairo_pdf_surface_create_for_stream(append, nullptr, a4_width, a4_height),
              "a PDF surface"),
      nullptr);
}

std::string PdfOutput::finish() {
  if (!surface_) return bytes_ ? *bytes_ : std::string();
  cairo_surface_finish(surface_);
  const cairo_status_t status = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(std::string("cannot write the PDF: ") +
                             cairo_status_to_string(status));
  return bytes_ ? *bytes_ : std::string();
}

}  // namespace dynlab::document
