// read_apng: the chunks checked (CRC, order, sequence numbers), each frame inflated, unfiltered and
// composited on the canvas by its blend and dispose operations, as a browser displays it.
#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <optional>

#include "apng_chunks.hpp"
#include "dynlab/render3d/apng.hpp"

namespace dynlab::render3d {

using namespace apng_detail;

namespace {

struct Control {
  int width = 0, height = 0, x = 0, y = 0;
  FrameDelay delay;
  int dispose = 0, blend = 0;
  std::vector<unsigned char> data;  // concatenated IDAT or fdAT payloads
};

std::vector<unsigned char> inflate_all(const std::vector<unsigned char>& data, std::size_t expected,
                                       const std::string& where) {
  std::vector<unsigned char> out(expected);
  uLongf size = static_cast<uLongf>(expected);
  if (uncompress(out.data(), &size, data.data(), static_cast<uLong>(data.size())) != Z_OK ||
      size != expected)
    throw ApngError(where + ": its pixel data does not inflate to " + std::to_string(expected) + " bytes");
  return out;
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

/// RGBA rows from filtered rows (filter byte + 4 * width bytes each).
std::vector<std::uint8_t> unfiltered(const std::vector<unsigned char>& raw, int width, int height,
                                     const std::string& where) {
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  std::vector<std::uint8_t> px(row_bytes * height);
  for (int y = 0; y < height; ++y) {
    const unsigned char* in = raw.data() + y * (row_bytes + 1);
    unsigned char* row = px.data() + y * row_bytes;
    const unsigned char* up = y ? row - row_bytes : nullptr;
    const int filter = in[0];
    if (filter > 4) throw ApngError(fmt::format("{}: row {} has filter type {}", where, y, filter));
    for (std::size_t i = 0; i < row_bytes; ++i) {
      const int a = i >= 4 ? row[i - 4] : 0, b = up ? up[i] : 0, c = up && i >= 4 ? up[i - 4] : 0;
      const int predictor = filter == 0 ? 0 : filter == 1 ? a : filter == 2 ? b
                            : filter == 3 ? (a + b) / 2 : paeth(a, b, c);
      row[i] = static_cast<unsigned char>(in[1 + i] + predictor);
    }
  }
  return px;
}

/// Blends a decoded region into the canvas (0: source replaces, 1: over, straight alpha).
void blend_into(std::vector<std::uint8_t>& canvas, int canvas_width, const Control& f,
                const std::vector<std::uint8_t>& px) {
  for (int y = 0; y < f.height; ++y)
    for (int x = 0; x < f.width; ++x) {
      std::uint8_t* d = &canvas[(static_cast<std::size_t>(f.y + y) * canvas_width + f.x + x) * 4];
      const std::uint8_t* s = &px[(static_cast<std::size_t>(y) * f.width + x) * 4];
      if (f.blend == 0 || s[3] == 255) {
        std::memcpy(d, s, 4);
      } else if (s[3] != 0) {
        const double sa = s[3] / 255.0, da = d[3] / 255.0, oa = sa + da * (1 - sa);
        for (int c = 0; c < 3; ++c)
          d[c] = static_cast<std::uint8_t>((s[c] * sa + d[c] * da * (1 - sa)) / oa + 0.5);
        d[3] = static_cast<std::uint8_t>(oa * 255 + 0.5);
      }
    }
}

}  // namespace

Apng read_apng(const std::vector<unsigned char>& bytes) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), png_signature, 8) != 0)
    throw ApngError("not a PNG: the signature is missing");
  Apng apng;
  std::optional<std::uint32_t> announced;
  std::vector<Control> frames;
  std::vector<unsigned char> default_image;  // IDAT before any fcTL: a still, not a frame
  std::uint32_t sequence = 0;
  bool seen_idat = false, seen_iend = false;
  std::size_t at = 8;
  while (at < bytes.size() && !seen_iend) {
    if (bytes.size() - at < 12) throw ApngError(fmt::format("chunk at byte {}: cut short", at));
    const std::uint32_t length = get32(&bytes[at]);
    const std::string type(reinterpret_cast<const char*>(&bytes[at + 4]), 4);
    const std::string where = fmt::format("{} chunk at byte {}", type, at);
    if (length > bytes.size() - at - 12) throw ApngError(where + ": cut short");
    const unsigned char* data = &bytes[at + 8];
    if (get32(data + length) != chunk_crc(&bytes[at + 4], length + 4)) throw ApngError(where + ": bad CRC");
    auto next_sequence = [&] {
      if (length < 4 || get32(data) != sequence)
        throw ApngError(fmt::format("{}: sequence number {} expected", where, sequence));
      ++sequence;
    };
    if (type == "IHDR") {
      if (length != 13) throw ApngError(where + ": length is not 13");
      apng.width = static_cast<int>(get32(data));
      apng.height = static_cast<int>(get32(data + 4));
      if (apng.width < 1 || apng.height < 1 || static_cast<long long>(apng.width) * apng.height > (1LL << 28))
        throw ApngError(where + ": a size of " + std::to_string(apng.width) + " x " + std::to_string(apng.height));
      if (data[8] != 8 || data[9] != 6 || data[12] != 0)
        throw ApngError(where + ": only 8-bit RGBA without interlacing is read");
    } else if (type == "acTL") {
      if (length != 8 || seen_idat) throw ApngError(where + ": misplaced or not 8 bytes");
      announced = get32(data);
      apng.plays = static_cast<int>(get32(data + 4));
    } else if (type == "fcTL") {
      if (length != 26) throw ApngError(where + ": length is not 26");
      next_sequence();
      Control f;
      f.width = static_cast<int>(get32(data + 4));
      f.height = static_cast<int>(get32(data + 8));
      f.x = static_cast<int>(get32(data + 12));
      f.y = static_cast<int>(get32(data + 16));
      f.delay = {get16(data + 20), get16(data + 22)};
      f.dispose = data[24];
      f.blend = data[25];
      if (f.width < 1 || f.height < 1 || f.x < 0 || f.y < 0 || f.x + f.width > apng.width ||
          f.y + f.height > apng.height || f.dispose > 2 || f.blend > 1)
        throw ApngError(where + ": its region or operations do not fit the canvas");
      if (frames.empty() && seen_idat == false) apng.default_image_is_first = true;
      frames.push_back(std::move(f));
    } else if (type == "IDAT") {
      seen_idat = true;
      if (apng.default_image_is_first && frames.size() != 1) throw ApngError(where + ": after frame 0");
      auto& target = apng.default_image_is_first ? frames.back().data : default_image;
      target.insert(target.end(), data, data + length);
    } else if (type == "fdAT") {
      next_sequence();
      if (frames.empty() || (frames.size() == 1 && apng.default_image_is_first))
        throw ApngError(where + ": frame data without its fcTL");
      frames.back().data.insert(frames.back().data.end(), data + 4, data + length);
    } else if (type == "IEND") {
      seen_iend = true;
    } else if (!(type[0] & 0x20)) {
      throw ApngError(where + ": an unknown critical chunk");
    }
    at += 12 + length;
  }
  if (!seen_iend || !seen_idat || !announced) throw ApngError("not an APNG: IEND, IDAT or acTL is missing");
  if (*announced != frames.size())
    throw ApngError(fmt::format("acTL announces {} frames, the file has {}", *announced, frames.size()));
  std::vector<std::uint8_t> canvas(static_cast<std::size_t>(apng.width) * apng.height * 4, 0);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Control& f = frames[i];
    const std::string where = fmt::format("frame {}", i);
    const std::size_t raw = (static_cast<std::size_t>(f.width) * 4 + 1) * f.height;
    const std::vector<std::uint8_t> px = unfiltered(inflate_all(f.data, raw, where), f.width, f.height, where);
    const std::vector<std::uint8_t> before = f.dispose == 2 ? canvas : std::vector<std::uint8_t>{};
    blend_into(canvas, apng.width, f, px);
    apng.frames.push_back({Image(apng.width, apng.height, canvas, Camera{}), f.delay, f.x, f.y, f.width, f.height});
    if (f.dispose == 1 || (f.dispose == 2 && i == 0)) {  // to transparent black (2 on frame 0: as 1)
      for (int y = 0; y < f.height; ++y)
        std::memset(&canvas[(static_cast<std::size_t>(f.y + y) * apng.width + f.x) * 4], 0,
                    static_cast<std::size_t>(f.width) * 4);
    } else if (f.dispose == 2) {
      canvas = before;
    }
  }
  return apng;
}

}  // namespace dynlab::render3d
