// The tile store's file I/O: crash-safe writes through duloc_files (common/atomic_file.hpp), with
// its errors translated to TileError(kIo) at this edge, and whole-file reads.
#include "duloc/common/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_store.hpp"

namespace duloc::map_tiles {
namespace {

namespace fs = std::filesystem;

TileError ioError(const fs::path& path, const std::string& what, int error_number) {
  return TileError(TileErrorKind::kIo,
                   path.string() + ": " + what + " failed: " + std::strerror(error_number));
}

/// Runs `write`, a duloc_files call, with its FileWriteError as TileError(kIo).
template <typename Write>
void asTileError(Write write) {
  try {
    write();
  } catch (const files::FileWriteError& e) {
    throw TileError(TileErrorKind::kIo, e.what());
  }
}

}  // namespace

void syncDirectory(const fs::path& dir) {
  asTileError([&] { files::syncDirectory(dir); });
}

void syncFilesystem(const fs::path& dir) {
  asTileError([&] { files::syncFilesystem(dir); });
}

void writeFileAtomic(const fs::path& path, const std::vector<std::uint8_t>& bytes, FileSync sync) {
  asTileError([&] { files::writeFileAtomic(path, bytes, sync); });
}

std::vector<std::uint8_t> readFileBytes(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw TileError(TileErrorKind::kNotFound, path.string() + ": no such file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ioError(path, "open", errno);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ioError(path, "seek", errno);
  in.seekg(0, std::ios::beg);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (!in.read(reinterpret_cast<char*>(bytes.data()), size)) throw ioError(path, "read", errno);
  return bytes;
}

}  // namespace duloc::map_tiles
