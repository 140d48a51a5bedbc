// HMAC-SHA256 through OpenSSL's one-shot HMAC() (see the header).
#include "dynlab/examples/keyed_prf.hpp"

#include <openssl/evp.h>
#include <openssl/hmac.h>

#include <climits>
#include <stdexcept>

namespace dynlab::examples {

Sha256Digest hmac_sha256(std::string_view key, std::string_view message) {
  if (key.size() > static_cast<std::size_t>(INT_MAX)) throw std::runtime_error("HMAC-SHA256: the key is too long");
  Sha256Digest digest{};
  unsigned int length = 0;
  const unsigned char* data = reinterpret_cast<const unsigned char*>(message.data());
  if (HMAC(EVP_sha256(), key.data(), static_cast<int>(key.size()), data, message.size(), digest.data(), &length) ==
          nullptr ||
      length != digest.size())
    throw std::runtime_error("HMAC-SHA256: libcrypto failed");
  return digest;
}

std::uint64_t prf_u64(std::string_view key, std::string_view message) {
  const Sha256Digest d = hmac_sha256(key, message);
  std::uint64_t value = 0;
  for (int i = 0; i < 8; ++i) value = (value << 8) | d[static_cast<std::size_t>(i)];
  return value;
}

}  // namespace dynlab::examples
