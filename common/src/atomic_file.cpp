// Crash-safe file replacement: mkstemp in the target's directory, write all, fsync, rename over
// the target (atomic on POSIX), fsync the directory so the rename itself survives a power cut.
// Deferred writes skip both fsyncs; the caller makes a batch durable with one syncfs.
#include "duloc/common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace duloc::files {
namespace {

namespace fs = std::filesystem;

// Owns a temp file until renamed: on any error the destructor closes and removes it.
class TempFile {
 public:
  explicit TempFile(const fs::path& target) {
    pattern_ = (target.parent_path() / ("." + target.filename().string() + ".tmp.XXXXXX")).string();
    fd_ = ::mkstemp(pattern_.data());
    if (fd_ < 0) throw FileWriteError(target, "creating a temp file", errno);
    ::fchmod(fd_, 0644);  // mkstemp's 0600 would hide the file from a reader run as another user
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!renamed_) ::unlink(pattern_.c_str());
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void writeAll(const char* data, std::size_t size, bool sync) {
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = ::write(fd_, data + done, size - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw FileWriteError(pattern_, "write", n < 0 ? errno : EIO);
      done += static_cast<std::size_t>(n);
    }
    if (sync && ::fsync(fd_) != 0) throw FileWriteError(pattern_, "fsync", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw FileWriteError(pattern_, "close", errno);
  }
  void renameTo(const fs::path& target) {
    if (::rename(pattern_.c_str(), target.c_str()) != 0)
      throw FileWriteError(target, "rename", errno);
    renamed_ = true;
  }

 private:
  std::string pattern_;
  int fd_ = -1;
  bool renamed_ = false;
};

void replace(const fs::path& path, const char* data, std::size_t size, FileSync sync) {
  const fs::path target = path.parent_path().empty() ? fs::path(".") / path : path;
  TempFile temp(target);
  temp.writeAll(data, size, sync == FileSync::kNow);
  temp.renameTo(target);
  if (sync == FileSync::kNow) syncDirectory(target.parent_path());
}

/// Runs `sync_call` on the open directory `dir`; `step` names it in the error.
template <typename SyncCall>
void syncOpenDirectory(const fs::path& dir, const std::string& step, SyncCall sync_call) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw FileWriteError(dir, "opening the directory", errno);
  const int rc = sync_call(fd);
  const int error_number = errno;
  ::close(fd);
  if (rc != 0) throw FileWriteError(dir, step, error_number);
}

}  // namespace

FileWriteError::FileWriteError(const fs::path& path, const std::string& step, int error_number)
    : std::system_error(error_number, std::generic_category(),
                        path.string() + ": " + step + " failed"),
      path_(path),
      step_(step) {}

void writeFileAtomic(const fs::path& path, const std::vector<std::uint8_t>& bytes, FileSync sync) {
  replace(path, reinterpret_cast<const char*>(bytes.data()), bytes.size(), sync);
}

void writeFileAtomic(const fs::path& path, std::string_view text, FileSync sync) {
  replace(path, text.data(), text.size(), sync);
}

void syncDirectory(const fs::path& dir) {
  syncOpenDirectory(dir, "fsync of the directory", [](int fd) { return ::fsync(fd); });
}

void syncFilesystem(const fs::path& dir) {
  syncOpenDirectory(dir, "syncfs", [](int fd) { return ::syncfs(fd); });
}

}  // namespace duloc::files
