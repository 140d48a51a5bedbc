// PNG chunk framing shared by the APNG writer and reader: big-endian integers, length + type +
// data + CRC-32 (zlib's crc32 over type and data).
#pragma once

#include <zlib.h>

#include <cstdint>
#include <string>
#include <vector>

namespace dynlab::render3d::apng_detail {

inline constexpr unsigned char png_signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

inline void put32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int shift : {24, 16, 8, 0}) out.push_back(static_cast<unsigned char>(v >> shift));
}
inline void put16(std::vector<unsigned char>& out, std::uint16_t v) {
  out.push_back(static_cast<unsigned char>(v >> 8));
  out.push_back(static_cast<unsigned char>(v));
}
inline std::uint32_t get32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}
inline std::uint16_t get16(const unsigned char* p) { return static_cast<std::uint16_t>((p[0] << 8) | p[1]); }

/// The CRC-32 of a chunk's type and data.
inline std::uint32_t chunk_crc(const unsigned char* type_and_data, std::size_t length) {
  return static_cast<std::uint32_t>(crc32(crc32(0L, Z_NULL, 0), type_and_data, static_cast<uInt>(length)));
}

inline void put_chunk(std::vector<unsigned char>& out, const char* type,
                      const std::vector<unsigned char>& data) {
  put32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  put32(out, chunk_crc(out.data() + start, out.size() - start));
}

}  // namespace dynlab::render3d::apng_detail
