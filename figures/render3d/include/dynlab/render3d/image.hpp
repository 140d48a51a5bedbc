// A rendered picture in memory: 8-bit RGBA, top row first, straight (not premultiplied) alpha,
// plus the camera that made it. Converts to a Cairo ARGB32 surface (premultiplied, native-endian
// 0xAARRGGBB words, top row first) and writes PNGs atomically.
#pragma once

#include <cairo.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "dynlab/render3d/camera.hpp"

namespace dynlab::render3d {

/// One pixel. Example: `CHECK(image.pixel(0, 0) == Rgba{255, 255, 255, 255});`
struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 0;
  bool operator==(const Rgba& other) const {
    return r == other.r && g == other.g && b == other.b && a == other.a;
  }
  bool operator!=(const Rgba& other) const { return !(*this == other); }
};

/// Destroys a Cairo surface (for std::unique_ptr).
/// Example: `CairoSurface s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 8, 8));`
struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* surface) const { cairo_surface_destroy(surface); }
};
using CairoSurface = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;

class Image {
 public:
  Image() = default;
  /// `rgba` holds width * height * 4 bytes, top row first.
  /// Example: `Image img(2, 1, {255, 0, 0, 255, 0, 0, 255, 255}, Camera{});`
  Image(int width, int height, std::vector<std::uint8_t> rgba, const Camera& camera);

  /// Example: `double aspect = double(img.width()) / img.height();`
  int width() const { return width_; }
  int height() const { return height_; }
  /// The pixel in column x, row y (row 0 at the top). Throws std::out_of_range outside.
  /// Example: `Rgba c = image.pixel(512, 384);`
  Rgba pixel(int x, int y) const;
  /// All pixels, 4 bytes each (R, G, B, A), top row first.
  /// Example: `bool same = a.rgba() == b.rgba();`
  const std::vector<std::uint8_t>& rgba() const { return rgba_; }
  /// The camera the renderer used (for project()), with the clip planes it chose.
  /// Example: `RenderOptions again; again.camera = img.camera();  // the same view later`
  const Camera& camera() const { return camera_; }

  /// Where a world point lands in this image: project(camera(), width(), height(), point).
  /// Example: `PixelPoint p = image.project(frames.tool.p);`
  PixelPoint project(const Vec3& point) const;

  /// A new Cairo ARGB32 image surface holding a copy (premultiplied, top row first), e.g. to
  /// draw labels with Pango on top and save as PDF.
  /// Example: `CairoSurface s = image.to_cairo(); cairo_t* cr = cairo_create(s.get());`
  CairoSurface to_cairo() const;

  /// The image encoded as PNG, in memory (Cairo's stream writer; no file is written), e.g. to
  /// embed in an HTML report. Throws std::runtime_error if Cairo cannot encode it.
  /// Example: `html::image(image.png(), "the robot at q")`
  std::vector<unsigned char> png() const;

  /// Writes png() to `path` through the support layer's atomic write: to a temporary file in the
  /// same folder, then renamed over `path`, so readers never see half a file. Throws
  /// std::runtime_error on failure.
  /// Example: `image.write_png("/tmp/puma_qn.png");`
  void write_png(const std::string& path) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> rgba_;
  Camera camera_;
};

}  // namespace dynlab::render3d
