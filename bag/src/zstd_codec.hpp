// zstd as rosbag2's zstd compressor plugin uses it: one frame per message blob (MESSAGE mode)
// and one stream per file (FILE mode, "<name>.db3.zstd").
#pragma once

#include <zstd.h>

#include <cstdint>
#include <string>
#include <vector>

#include "duloc/bag/bag_types.hpp"

namespace duloc::bag::detail {

/// Reuses one compression context across messages (allocating one per call costs more than
/// compressing a small IMU message).
class ZstdCompressor {
 public:
  explicit ZstdCompressor(int level);
  ~ZstdCompressor();
  ZstdCompressor(const ZstdCompressor&) = delete;
  ZstdCompressor& operator=(const ZstdCompressor&) = delete;

  /// One frame with the content size in its header, written into `out` (resized).
  void compress(ByteView in, std::vector<std::uint8_t>& out);

 private:
  ZSTD_CCtx* context_ = nullptr;
  int level_ = 1;
};

class ZstdDecompressor {
 public:
  ZstdDecompressor();
  ~ZstdDecompressor();
  ZstdDecompressor(const ZstdDecompressor&) = delete;
  ZstdDecompressor& operator=(const ZstdDecompressor&) = delete;

  /// Decompresses one or more frames; throws std::runtime_error with zstd's reason.
  std::vector<std::uint8_t> decompress(ByteView in);

 private:
  std::vector<std::uint8_t> decompressStreaming(ByteView in);

  ZSTD_DCtx* context_ = nullptr;
};

/// True if `bytes` begins with the zstd frame magic number (CDR never does: it starts 00 0x).
bool looksLikeZstdFrame(ByteView bytes);

/// Decompresses the zstd file `in_path` into `out_path`; throws BagError naming `in_path`.
void decompressFile(const std::string& in_path, const std::string& out_path);

}  // namespace duloc::bag::detail
