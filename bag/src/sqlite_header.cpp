// SQLite file header checks (layout from the SQLite file format, section 1.3).
#include "sqlite_header.hpp"

#include <fmt/format.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "duloc/bag/bag_error.hpp"

namespace duloc::bag::detail {
namespace {

constexpr std::size_t kHeaderSize = 100;
constexpr char kMagic[] = "SQLite format 3";  // 16 bytes with its terminating NUL

std::uint32_t bigEndian32(const std::uint8_t* bytes) {
  return (std::uint32_t{bytes[0]} << 24) | (std::uint32_t{bytes[1]} << 16) |
         (std::uint32_t{bytes[2]} << 8) | std::uint32_t{bytes[3]};
}

}  // namespace

SqliteFileHeader checkSqliteFile(const std::string& path) {
  std::error_code error;
  const auto file_size = std::filesystem::file_size(path, error);
  if (error) throw BagError(fmt::format("{}: cannot read file size: {}", path, error.message()));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BagError(fmt::format("{}: cannot open file", path));
  std::array<std::uint8_t, kHeaderSize> header{};
  in.read(reinterpret_cast<char*>(header.data()), static_cast<std::streamsize>(header.size()));
  if (static_cast<std::size_t>(in.gcount()) < kHeaderSize) {
    throw BagError(
        fmt::format("{}: not an SQLite database: only {} bytes, shorter than the "
                    "100-byte SQLite header (truncated or empty file)",
                    path, file_size));
  }
  if (std::memcmp(header.data(), kMagic, sizeof(kMagic)) != 0) {
    throw BagError(
        fmt::format("{}: not an SQLite database: the file does not start with "
                    "\"SQLite format 3\" (garbage or foreign file header)",
                    path));
  }
  // Page size 1 encodes 65536.
  const std::uint32_t raw_page_size = (std::uint32_t{header[16]} << 8) | header[17];
  const std::uint64_t page_size = raw_page_size == 1 ? 65536U : raw_page_size;
  const std::uint32_t page_count = bigEndian32(&header[28]);
  // The in-header page count is only authoritative when its "version valid for" field
  // matches the change counter (older writers did not maintain it).
  const bool count_valid = page_count > 0 && bigEndian32(&header[92]) == bigEndian32(&header[24]);
  if (page_size < 512 || (page_size & (page_size - 1)) != 0) {
    throw BagError(fmt::format("{}: corrupt SQLite header: invalid page size {}", path, page_size));
  }
  SqliteFileHeader out;
  out.page_size = page_size;
  out.declared_bytes = count_valid ? page_size * page_count : 0;
  out.file_bytes = file_size;
  return out;
}

}  // namespace duloc::bag::detail
