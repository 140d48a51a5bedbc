// Image: pixel access, the Cairo conversion (premultiply, pack 0xAARRGGBB) and atomic PNGs.
#include "dynlab/render3d/image.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "dynlab/util/files.hpp"

namespace dynlab::render3d {

Image::Image(int width, int height, std::vector<std::uint8_t> rgba, const Camera& camera)
    : width_(width), height_(height), rgba_(std::move(rgba)), camera_(camera) {
  if (width < 0 || height < 0 ||
      rgba_.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    throw std::invalid_argument(fmt::format("Image: {} bytes do not make a {}x{} RGBA image",
                                            rgba_.size(), width, height));
}

Rgba Image::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_)
    throw std::out_of_range(fmt::format("pixel ({}, {}) is outside the {}x{} image", x, y, width_,
                                        height_));
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 4;
  return {rgba_[i], rgba_[i + 1], rgba_[i + 2], rgba_[i + 3]};
}

PixelPoint Image::project(const Vec3& point) const {
  return render3d::project(camera_, width_, height_, point);
}

CairoSurface Image::to_cairo() const {
  CairoSurface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cairo: cannot create a {}x{} surface: {}", width_, height_,
                                         cairo_status_to_string(cairo_surface_status(s.get()))));
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  for (int y = 0; y < height_; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      const std::uint8_t* p = &rgba_[(static_cast<std::size_t>(y) * width_ + x) * 4];
      const unsigned a = p[3];
      auto pre = [a](unsigned c) { return (c * a + 127) / 255; };
      row[x] = (a << 24) | (pre(p[0]) << 16) | (pre(p[1]) << 8) | pre(p[2]);
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}


std::vector<unsigned char> Image::png() const {
  CairoSurface s = to_cairo();
  std::vector<unsigned char> png;  // Cairo's stream writer into memory
  const auto append = [](void* out, const unsigned char* data, unsigned int length) {
    auto* bytes = static_cast<std::vector<unsigned char>*>(out);
    bytes->insert(bytes->end(), data, data + length);
    return CAIRO_STATUS_SUCCESS;
  };
  const cairo_status_t st = cairo_surface_write_to_png_stream(s.get(), append, &png);
  if (st != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("cannot encode a PNG: {}", cairo_status_to_string(st)));
  return png;
}

void Image::write_png(const std::string& path) const {
  std::vector<unsigned char> bytes;
  try {
    bytes = png();
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(fmt::format("cannot write {}: {}", path, e.what()));
  }
  dynlab::write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace dynlab::render3d
