// A keyed pseudo-random function for the students' own examples: HMAC-SHA256 (RFC 2104 with
// FIPS 180-4's SHA-256), computed by OpenSSL's libcrypto, not by code of ours. Without the key, no
// output says anything about another: a student who knows their own numbers and another student's
// ID cannot compute that student's numbers.
//
// Example:
//   hmac_sha256("Jefe", "what do ya want for nothing?");  // 5bdcc146 … 64ec3843 (RFC 4231, test case 2)
//   prf_u64("secret", "alice");  // the digest's first 8 bytes, big-endian
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace dynlab::examples {

using Sha256Digest = std::array<unsigned char, 32>;

/// HMAC-SHA256(key, message). Throws std::runtime_error if libcrypto fails.
Sha256Digest hmac_sha256(std::string_view key, std::string_view message);

/// The first 8 bytes of hmac_sha256(key, message) as a big-endian number.
std::uint64_t prf_u64(std::string_view key, std::string_view message);

}  // namespace dynlab::examples
