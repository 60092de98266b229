// SHA-256 through OpenSSL's EVP interface (the low-level SHA256_* calls are deprecated in 3.0).
#include "duloc/map_tiles/sha256.hpp"

#include <openssl/evp.h>

#include <memory>

#include "duloc/map_tiles/tile_error.hpp"

namespace duloc::map_tiles {

Sha256Digest sha256(const std::uint8_t* data, std::size_t size) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  Sha256Digest digest{};
  unsigned int length = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), data, size) != 1 ||
      EVP_DigestFinal_ex(ctx.get(), digest.data(), &length) != 1 || length != digest.size()) {
    throw TileError(TileErrorKind::kIo, "sha256: OpenSSL EVP digest failed");
  }
  return digest;
}

std::string toHex(const Sha256Digest& digest) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string hex;
  hex.reserve(2 * digest.size());
  for (const std::uint8_t byte : digest) {
    hex.push_back(kDigits[byte >> 4]);
    hex.push_back(kDigits[byte & 0x0f]);
  }
  return hex;
}

namespace {
int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}
}  // namespace

Sha256Digest sha256FromHex(std::string_view hex) {
  Sha256Digest digest{};
  if (hex.size() != 2 * digest.size()) {
    throw TileError(TileErrorKind::kInvalidArgument,
                    "sha256: '" + std::string(hex) + "' is not 64 hex digits");
  }
  for (std::size_t i = 0; i < digest.size(); ++i) {
    const int hi = hexValue(hex[2 * i]);
    const int lo = hexValue(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) {
      throw TileError(TileErrorKind::kInvalidArgument,
                      "sha256: '" + std::string(hex) + "' is not 64 hex digits");
    }
    digest[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  return digest;
}

}  // namespace duloc::map_tiles
