// Animated PNG (APNG): frames of rendered Images with their display times, written as PNG chunks
// (acTL, fcTL, fdAT; the first frame is also the IDAT default image, so a viewer without APNG
// shows the motion's start), and read back into whole frames. zlib compresses and checksums
// (deflate, crc32); no other encoder. Lossless: a frame read back equals the Image written.
//
// Each frame after the first stores only the rectangle that changed, with its unchanged pixels
// made transparent and blended over the previous frame (APNG_BLEND_OP_OVER, exact for opaque
// frames), so a robot moving over a still background costs a fraction of a full frame.
//
// Example:
//   ApngWriter apng(1024, 768, 51);                      // 51 frames, looping
//   for (int i = 0; i < 51; ++i) apng.add(renderer.render(scene_at(i), options), 0.04);
//   write_file_atomically("jtraj.png", apng.finish());   // browsers animate it
//   Apng back = read_apng(bytes);                        // back.frames[0].image == first Image
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynlab/render3d/image.hpp"

namespace dynlab::render3d {

/// A malformed or unsupported APNG (read_apng), or frames that do not fit (ApngWriter).
class ApngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A frame's display time as APNG stores it: num / den seconds (den 0 reads as 100).
struct FrameDelay {
  std::uint16_t num = 0, den = 100;
  double seconds() const { return den == 0 ? num / 100.0 : double(num) / den; }
};

/// The delay closest to `seconds` with the finest denominator of 10000, 1000, 100, 10, 1 whose
/// numerator fits 16 bits: within 0.5 / den of it. Throws ApngError unless 1/20000 <= seconds <= 65535.
FrameDelay frame_delay(double seconds);

/// Builds an APNG in memory, frame by frame (nothing but the compressed output and the previous
/// frame is kept). Every frame must have the announced size.
class ApngWriter {
 public:
  /// `frames` frames of width x height; `plays` times through (0: loop forever). Throws ApngError
  /// for sizes or counts outside 1..(2^31 - 1).
  ApngWriter(int width, int height, int frames, int plays = 0);
  /// Appends the next frame, shown for `seconds`. Throws ApngError for a frame of another size,
  /// one frame too many, or a delay frame_delay refuses.
  void add(const Image& frame, double seconds);
  /// The file's bytes. Throws ApngError when fewer frames than announced were added.
  std::vector<unsigned char> finish();

  /// Bytes of compressed pixel data so far (the frames' IDAT/fdAT payloads).
  std::size_t compressed_bytes() const { return compressed_; }

 private:
  int width_, height_, frames_;
  int added_ = 0;
  std::uint32_t sequence_ = 0;
  std::size_t compressed_ = 0;
  std::vector<unsigned char> out_;
  std::vector<std::uint8_t> previous_;  // the last frame's RGBA
};

/// One frame as displayed: the whole canvas after its region was blended in.
struct ApngFrame {
  Image image;
  FrameDelay delay;
  int x = 0, y = 0, width = 0, height = 0;  ///< the region the file stored for it
};

struct Apng {
  int width = 0, height = 0;
  int plays = 0;                       ///< 0: forever
  bool default_image_is_first = false;  ///< the IDAT image is frame 0 (not a separate still)
  std::vector<ApngFrame> frames;
};

/// Reads an APNG of 8-bit RGBA, non-interlaced (what ApngWriter writes; any filters, dispose and
/// blend operations): checks the signature, every chunk's CRC, the sequence numbers, the frame
/// count and that each region lies inside the canvas. Throws ApngError naming the chunk and its
/// byte offset for anything else.
Apng read_apng(const std::vector<unsigned char>& bytes);

}  // namespace dynlab::render3d
