// Damaging a bag's .db3 file the way disks and power losses do, for the tests of reading around
// damage: garbage over a stretch of bytes, a page of the messages table overwritten, the last
// pages cut off. Plain file operations (no SQLite), so the damage is what a disk would leave.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace duloc::bag::test {

constexpr std::size_t kDamageBytes = 64 * 1024;  ///< [bytes] the stretch a damage overwrites

/// The page size from the SQLite header of `path` (bytes 16-17, big-endian; 1 means 65536).
inline std::size_t sqlitePageSize(const std::string& path) {
  std::ifstream db(path, std::ios::binary);
  unsigned char header[18] = {};
  db.read(reinterpret_cast<char*>(header), sizeof(header));
  const unsigned raw = (static_cast<unsigned>(header[16]) << 8) | header[17];
  return raw == 1 ? 65536 : raw;
}

/// Overwrites `count` bytes at `offset` with seeded pseudo-random garbage.
inline void overwriteWithGarbage(const std::string& path, std::uintmax_t offset,
                                 std::size_t count = kDamageBytes, unsigned seed = 7) {
  std::mt19937 random(seed);
  std::vector<char> garbage(count);
  for (char& byte : garbage) byte = static_cast<char>(random() & 0xFF);
  std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
  if (!file) throw std::runtime_error("cannot open " + path);
  file.seekp(static_cast<std::streamoff>(offset));
  file.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  if (!file) throw std::runtime_error("cannot damage " + path);
}

/// The offset of the table b-tree leaf page (page type 0x0D) nearest the middle of the file:
/// a page of message rows. Overflow pages start with a page number, whose first byte is 0 in
/// any file under 2^24 pages, so they are never mistaken for one.
inline std::uintmax_t middleLeafPage(const std::string& path) {
  const std::size_t page = sqlitePageSize(path);
  const std::uintmax_t size = std::filesystem::file_size(path);
  const std::uintmax_t pages = size / page;
  std::ifstream db(path, std::ios::binary);
  std::uintmax_t best = 0;
  for (std::uintmax_t index = 1; index < pages; ++index) {  // page 1 holds the file header
    db.seekg(static_cast<std::streamoff>(index * page));
    const int type = db.get();
    const auto distance = [&](std::uintmax_t i) {
      return i > pages / 2 ? i - pages / 2 : pages / 2 - i;
    };
    if (type == 0x0D && (best == 0 || distance(index) < distance(best))) best = index;
  }
  if (best == 0) throw std::runtime_error(path + " has no table leaf page past the first");
  return best * page;
}

/// Cuts the file to `size` bytes, as a power loss leaves a file whose last pages never reached
/// the disk.
inline void truncateTo(const std::string& path, std::uintmax_t size) {
  std::filesystem::resize_file(path, size);
}

}  // namespace duloc::bag::test
