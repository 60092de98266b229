// The store's single-writer lock. flock() rather than a lock file's mere existence: the kernel
// drops the lock when the holder dies, so a crashed tiler never leaves the store locked.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "duloc/map_tiles/tile_error.hpp"
#include "duloc/map_tiles/tile_store.hpp"

namespace duloc::map_tiles {

StoreWriteLock::StoreWriteLock(const std::filesystem::path& dir) {
  const std::filesystem::path path = dir / ".writer.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw TileError(TileErrorKind::kIo,
                    path.string() + ": cannot open the writer lock: " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error_number = errno;
    ::close(fd_);
    fd_ = -1;
    throw TileError(TileErrorKind::kIo,
                    dir.string() + (error_number == EWOULDBLOCK
                                        ? ": another writer (duloc-tiler?) is updating this store"
                                        : ": cannot lock the store: " +
                                              std::string(std::strerror(error_number))));
  }
}

StoreWriteLock::~StoreWriteLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the descriptor releases the flock
}

}  // namespace duloc::map_tiles
