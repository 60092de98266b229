// The one exception type of the tile library: every failure to read, decode, verify or write a
// tile or manifest, with a kind a caller can branch on and a message naming the file and field.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace duloc::map_tiles {

enum class TileErrorKind {
  kIo,                 ///< the file could not be opened, read, written or renamed
  kTruncated,          ///< fewer bytes than the header or its counts require
  kBadMagic,           ///< not a tile file at all
  kUnsupportedFormat,  ///< a format version this build does not read
  kCorruptHeader,      ///< header checksum mismatch or an impossible field value
  kHashMismatch,       ///< payload or file SHA-256 differs from the recorded one
  kCorruptPayload,     ///< payload fails to decompress or its layout contradicts the header
  kTooLarge,           ///< a declared size beyond the decoder's limits
  kWrongMap,           ///< the tile belongs to another map id
  kWrongTile,          ///< the tile's coordinates are not the ones asked for
  kWrongVersion,       ///< the tile's version is not the one the manifest lists
  kNotFound,           ///< no such tile in the store / manifest
  kBadManifest,        ///< manifest JSON missing a field or inconsistent
  kInvalidArgument,    ///< a caller-supplied value out of range (e.g. an empty map id)
};

/// "truncated", "hash-mismatch", ...: stable short names for logs and DDS error replies.
std::string_view toString(TileErrorKind kind);

class TileError : public std::runtime_error {
 public:
  TileError(TileErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  TileErrorKind kind() const noexcept { return kind_; }

 private:
  TileErrorKind kind_;
};

}  // namespace duloc::map_tiles
