// SHA-256 digests (OpenSSL EVP) of tile payloads and files, and their hex text in manifests.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace duloc::map_tiles {

using Sha256Digest = std::array<std::uint8_t, 32>;

Sha256Digest sha256(const std::uint8_t* data, std::size_t size);

/// 64 lower-case hex digits.
std::string toHex(const Sha256Digest& digest);

/// Inverse of toHex() (either case); throws TileError(kInvalidArgument) for anything else.
Sha256Digest sha256FromHex(std::string_view hex);

}  // namespace duloc::map_tiles
