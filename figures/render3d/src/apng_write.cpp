// ApngWriter: PNG chunks by the APNG 1.0 specification (acTL, fcTL, IDAT for frame 0, fdAT after),
// each frame's changed rectangle filtered row by row and deflated by zlib.
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fmt/format.h>

#include "apng_chunks.hpp"
#include "dynlab/render3d/apng.hpp"

namespace dynlab::render3d {

using namespace apng_detail;

FrameDelay frame_delay(double seconds) {
  if (!(seconds > 0) || !(seconds <= 65535))
    throw ApngError(fmt::format("a frame delay must be from 0 to 65535 s, not {}", seconds));
  for (const std::uint16_t den : {10000, 1000, 100, 10, 1}) {
    const double num = std::round(seconds * den);
    if (num <= 65535 && num >= 1) return {static_cast<std::uint16_t>(num), den};
  }
  throw ApngError(fmt::format("a frame delay of {} s is shorter than APNG's 1/10000 s step", seconds));
}

namespace {

struct Region {
  int x = 0, y = 0, width = 0, height = 0;
};

/// The smallest rectangle holding every pixel where `now` differs from `before` (1 x 1 at the
/// origin when none does: APNG has no empty frame).
Region changed(const std::vector<std::uint8_t>& before, const std::vector<std::uint8_t>& now,
               int width, int height) {
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int y = 0; y < height; ++y) {
    const std::size_t row = static_cast<std::size_t>(y) * width;
    int first = -1, last = -1;
    for (int x = 0; x < width; ++x)
      if (std::memcmp(&before[(row + x) * 4], &now[(row + x) * 4], 4) != 0) {
        if (first < 0) first = x;
        last = x;
      }
    if (first < 0) continue;
    x0 = std::min(x0, first);
    x1 = std::max(x1, last);
    y0 = std::min(y0, y);
    y1 = y;
  }
  if (x1 < 0) return {0, 0, 1, 1};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/// The region's rows, each prefixed by the filter (Sub, Up or Paeth) whose output has the smallest
/// sum of absolute values (the PNG specification's heuristic), from RGBA rows of 4 * width bytes.
std::vector<unsigned char> filtered(const std::vector<std::uint8_t>& pixels, int width, int height) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  std::vector<unsigned char> out;
  out.reserve((row_bytes + 1) * height);
  std::vector<unsigned char> candidate[3];
  for (auto& c : candidate) c.resize(row_bytes);
  const std::vector<unsigned char> zero(row_bytes, 0);
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = pixels.data() + y * row_bytes;
    const unsigned char* up = y ? row - row_bytes : zero.data();
    long cost[3] = {0, 0, 0};
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int left = i >= 4 ? row[i - 4] : 0, above = up[i], corner = i >= 4 ? up[i - 4] : 0;
      const unsigned char f[3] = {static_cast<unsigned char>(row[i] - left),
                                  static_cast<unsigned char>(row[i] - above),
                                  static_cast<unsigned char>(row[i] - paeth(left, above, corner))};
      for (int k = 0; k < 3; ++k) {
        candidate[k][i] = f[k];
        cost[k] += f[k] < 128 ? f[k] : 256 - f[k];
      }
    }
    const int best = static_cast<int>(std::min_element(cost, cost + 3) - cost);
    constexpr unsigned char type[3] = {1, 2, 4};  // PNG's filter types Sub, Up, Paeth
    out.push_back(type[best]);
    out.insert(out.end(), candidate[best].begin(), candidate[best].end());
  }
  return out;
}

std::vector<unsigned char> deflate_all(const std::vector<unsigned char>& raw) {
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> out(size);
  // Level 3: within a few per cent of level 6's size on rendered frames, at about half the time.
  if (compress2(out.data(), &size, raw.data(), static_cast<uLong>(raw.size()), 3) != Z_OK)
    throw ApngError("zlib could not compress a frame");
  out.resize(size);
  return out;
}

}  // namespace

ApngWriter::ApngWriter(int width, int height, int frames, int plays)
    : width_(width), height_(height), frames_(frames) {
  if (width < 1 || height < 1 || frames < 1 || plays < 0 ||
      static_cast<long long>(width) * height > (1LL << 28))
    throw ApngError(fmt::format("an APNG of {} x {} px, {} frames, {} plays cannot be written",
                                width, height, frames, plays));
  out_.assign(png_signature, png_signature + 8);
  std::vector<unsigned char> ihdr;
  put32(ihdr, static_cast<std::uint32_t>(width));
  put32(ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, adaptive filters, no interlace
  put_chunk(out_, "IHDR", ihdr);
  std::vector<unsigned char> actl;
  put32(actl, static_cast<std::uint32_t>(frames));
  put32(actl, static_cast<std::uint32_t>(plays));
  put_chunk(out_, "acTL", actl);
}

void ApngWriter::add(const Image& frame, double seconds) {
  if (added_ == frames_) throw ApngError(fmt::format("the APNG has all its {} frames", frames_));
  if (frame.width() != width_ || frame.height() != height_)
    throw ApngError(fmt::format("frame {} is {} x {} px, the APNG {} x {}", added_, frame.width(),
                                frame.height(), width_, height_));
  const FrameDelay delay = frame_delay(seconds);
  const std::vector<std::uint8_t>& now = frame.rgba();
  Region r{0, 0, width_, height_};
  bool over = false;
  std::vector<std::uint8_t> pixels;
  if (added_ == 0) {
    pixels = now;
  } else {
    r = changed(previous_, now, width_, height_);
    pixels.resize(static_cast<std::size_t>(r.width) * r.height * 4);
    over = true;  // unchanged pixels transparent, blended over: exact while the new ones are opaque
    for (int y = 0; y < r.height && over; ++y)
      for (int x = 0; x < r.width; ++x) {
        const std::size_t at = (static_cast<std::size_t>(r.y + y) * width_ + r.x + x) * 4;
        if (now[at + 3] != 255) over = false;
      }
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) {
        const std::size_t at = (static_cast<std::size_t>(r.y + y) * width_ + r.x + x) * 4;
        const std::size_t to = (static_cast<std::size_t>(y) * r.width + x) * 4;
        const bool same = std::equal(&now[at], &now[at] + 4, &previous_[at]);
        for (int c = 0; c < 4; ++c) pixels[to + c] = over && same ? 0 : now[at + c];
      }
  }
  std::vector<unsigned char> fctl;
  put32(fctl, sequence_++);
  for (const int v : {r.width, r.height, r.x, r.y}) put32(fctl, static_cast<std::uint32_t>(v));
  put16(fctl, delay.num);
  put16(fctl, delay.den);
  fctl.push_back(0);              // dispose: none (the next frame builds on this one)
  fctl.push_back(over ? 1 : 0);   // blend: over, or source
  put_chunk(out_, "fcTL", fctl);
  const std::vector<unsigned char> data = deflate_all(filtered(pixels, r.width, r.height));
  compressed_ += data.size();
  if (added_ == 0) {
    put_chunk(out_, "IDAT", data);
  } else {
    std::vector<unsigned char> fdat;
    put32(fdat, sequence_++);
    fdat.insert(fdat.end(), data.begin(), data.end());
    put_chunk(out_, "fdAT", fdat);
  }
  previous_ = now;
  ++added_;
}

std::vector<unsigned char> ApngWriter::finish() {
  if (added_ != frames_)
    throw ApngError(fmt::format("the APNG announced {} frames and has {}", frames_, added_));
  std::vector<unsigned char> out = out_;
  put_chunk(out, "IEND", {});
  return out;
}

}  // namespace dynlab::render3d
