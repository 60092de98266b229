// zstd frame and file (de)compression for MESSAGE and FILE mode bags.
#include "zstd_codec.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "duloc/bag/bag_error.hpp"

namespace duloc::bag::detail {
namespace {

// A blob claiming more than this is corrupt: SQLite's own blob limit is 1 GB by default.
constexpr unsigned long long kMaxFrameContent = 1ULL << 31;

void check(std::size_t result, const char* what) {
  if (ZSTD_isError(result)) {
    throw std::runtime_error(fmt::format("{}: {}", what, ZSTD_getErrorName(result)));
  }
}

}  // namespace

ZstdCompressor::ZstdCompressor(int level) : context_(ZSTD_createCCtx()), level_(level) {
  if (!context_) throw BagError("cannot create a zstd compression context");
}

ZstdCompressor::~ZstdCompressor() { ZSTD_freeCCtx(context_); }

void ZstdCompressor::compress(ByteView in, std::vector<std::uint8_t>& out) {
  out.resize(ZSTD_compressBound(in.size));
  const std::size_t size =
      ZSTD_compressCCtx(context_, out.data(), out.size(), in.data, in.size, level_);
  if (ZSTD_isError(size)) {
    throw BagError(fmt::format("zstd compression failed: {}", ZSTD_getErrorName(size)));
  }
  out.resize(size);
}

ZstdDecompressor::ZstdDecompressor() : context_(ZSTD_createDCtx()) {
  if (!context_) throw BagError("cannot create a zstd decompression context");
}

ZstdDecompressor::~ZstdDecompressor() { ZSTD_freeDCtx(context_); }

std::vector<std::uint8_t> ZstdDecompressor::decompress(ByteView in) {
  const unsigned long long content = ZSTD_getFrameContentSize(in.data, in.size);
  if (content == ZSTD_CONTENTSIZE_ERROR) {
    throw std::runtime_error("not a zstd frame (bad magic number or header)");
  }
  if (content == ZSTD_CONTENTSIZE_UNKNOWN) return decompressStreaming(in);
  if (content > kMaxFrameContent) {
    throw std::runtime_error(fmt::format("zstd frame claims an implausible {} bytes", content));
  }
  std::vector<std::uint8_t> out(static_cast<std::size_t>(content));
  const std::size_t size = ZSTD_decompressDCtx(context_, out.data(), out.size(), in.data, in.size);
  check(size, "zstd decompression failed");
  out.resize(size);
  return out;
}

std::vector<std::uint8_t> ZstdDecompressor::decompressStreaming(ByteView in) {
  check(ZSTD_DCtx_reset(context_, ZSTD_reset_session_only), "zstd reset failed");
  std::vector<std::uint8_t> out;
  std::vector<std::uint8_t> chunk(ZSTD_DStreamOutSize());
  ZSTD_inBuffer input{in.data, in.size, 0};
  std::size_t last = 1;
  while (true) {
    ZSTD_outBuffer output{chunk.data(), chunk.size(), 0};
    last = ZSTD_decompressStream(context_, &output, &input);
    check(last, "zstd decompression failed");
    out.insert(out.end(), chunk.begin(), chunk.begin() + static_cast<std::ptrdiff_t>(output.pos));
    if (out.size() > kMaxFrameContent) throw std::runtime_error("zstd stream implausibly large");
    const bool input_done = input.pos == input.size;
    // Done when the last frame ended with the input; stuck when more is needed but none is left.
    if (input_done && (last == 0 || output.pos < output.size)) break;
  }
  if (last != 0) throw std::runtime_error("zstd decompression failed: truncated frame");
  return out;
}

bool looksLikeZstdFrame(ByteView bytes) {
  return bytes.size >= 4 && bytes.data[0] == 0x28 && bytes.data[1] == 0xB5 &&
         bytes.data[2] == 0x2F && bytes.data[3] == 0xFD;
}

void decompressFile(const std::string& in_path, const std::string& out_path) {
  std::ifstream in(in_path, std::ios::binary);
  if (!in) throw BagError(fmt::format("{}: cannot open compressed bag file", in_path));
  std::ofstream out(out_path, std::ios::binary | std::ios::trunc);
  if (!out) throw BagError(fmt::format("{}: cannot create temporary file", out_path));
  ZSTD_DCtx* context = ZSTD_createDCtx();
  if (!context) throw BagError("cannot create a zstd decompression context");
  std::vector<char> in_chunk(ZSTD_DStreamInSize());
  std::vector<char> out_chunk(ZSTD_DStreamOutSize());
  std::size_t last = 0;
  bool any_input = false;
  while (in) {
    in.read(in_chunk.data(), static_cast<std::streamsize>(in_chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0) break;
    any_input = true;
    ZSTD_inBuffer input{in_chunk.data(), got, 0};
    while (input.pos < input.size) {
      ZSTD_outBuffer output{out_chunk.data(), out_chunk.size(), 0};
      last = ZSTD_decompressStream(context, &output, &input);
      if (ZSTD_isError(last)) {
        ZSTD_freeDCtx(context);
        throw BagError(
            fmt::format("{}: zstd decompression failed: {}", in_path, ZSTD_getErrorName(last)));
      }
      out.write(out_chunk.data(), static_cast<std::streamsize>(output.pos));
    }
  }
  ZSTD_freeDCtx(context);
  if (!any_input || last != 0) {
    throw BagError(fmt::format("{}: zstd decompression failed: truncated or empty file", in_path));
  }
  if (!out) throw BagError(fmt::format("{}: cannot write decompressed data", out_path));
}

}  // namespace duloc::bag::detail
