// Crash-safe file replacement: the new bytes go to a temp file in the same directory, are
// fsynced, renamed over the target (atomic on POSIX) and the directory is fsynced so the rename
// itself survives a power cut. A reader sees the old file or the new one, never a mix. Deferred
// writes skip both fsyncs; the tile store makes them durable with one syncfs before it writes
// the manifest that names them.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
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

// Owns a temp file until release(): on any error the destructor closes and removes it.
class TempFile {
 public:
  explicit TempFile(const fs::path& target) {
    pattern_ = (target.parent_path() / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    fd_ = ::mkstemp(pattern_.data());
    if (fd_ < 0) throw ioError(target, "creating a temp file", errno);
    ::fchmod(fd_, 0644);  // mkstemp's 0600 would hide tiles from a server run as another user
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(pattern_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void writeAll(const std::vector<std::uint8_t>& bytes, bool sync) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw ioError(pattern_, "write", n < 0 ? errno : EIO);
      done += static_cast<std::size_t>(n);
    }
    if (sync && ::fsync(fd_) != 0) throw ioError(pattern_, "fsync", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw ioError(pattern_, "close", errno);
  }
  void renameTo(const fs::path& target) {
    if (::rename(pattern_.c_str(), target.c_str()) != 0) throw ioError(target, "rename", errno);
    released_ = true;
  }

 private:
  std::string pattern_;
  int fd_ = -1;
  bool released_ = false;
};

}  // namespace

void syncDirectory(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw ioError(dir, "opening the directory", errno);
  const int rc = ::fsync(fd);
  const int error_number = errno;
  ::close(fd);
  if (rc != 0) throw ioError(dir, "fsync of the directory", error_number);
}

void syncFilesystem(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw ioError(dir, "opening the directory", errno);
  const int rc = ::syncfs(fd);
  const int error_number = errno;
  ::close(fd);
  if (rc != 0) throw ioError(dir, "syncfs", error_number);
}

void writeFileAtomic(const fs::path& path, const std::vector<std::uint8_t>& bytes, FileSync sync) {
  const fs::path target = path.parent_path().empty() ? fs::path(".") / path : path;
  TempFile temp(target);
  temp.writeAll(bytes, sync == FileSync::kNow);
  temp.renameTo(target);
  if (sync == FileSync::kNow) syncDirectory(target.parent_path());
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
