// Crash-safe replacement of a whole file: the new content goes to a temp file in the same
// directory, which is (fsynced and) renamed over the target, so a reader sees the old file or the
// new one, never a mix. One home for every "write to a temp file, then rename" of the project.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace duloc::files {

enum class FileSync {
  kNow,       ///< fsync the file before the rename and the directory after it: durable on return
  kDeferred,  ///< neither: the caller makes it durable later (syncFilesystem + syncDirectory)
};

/// A write that failed: what() is "<path>: <step> failed: <reason>", code() the errno.
class FileWriteError : public std::system_error {
 public:
  FileWriteError(const std::filesystem::path& path, const std::string& step, int error_number);
  const std::filesystem::path& path() const { return path_; }
  const std::string& step() const { return step_; }  ///< "write", "fsync", "rename", ...

 private:
  std::filesystem::path path_;
  std::string step_;
};

/// Replaces `path` with `bytes` (mode 0644). The temp file is ".<name>.tmp.XXXXXX" beside it and
/// is removed on any failure, which leaves the old file intact. Throws FileWriteError.
void writeFileAtomic(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes,
                     FileSync sync = FileSync::kNow);
/// The same for text.
void writeFileAtomic(const std::filesystem::path& path, std::string_view text,
                     FileSync sync = FileSync::kNow);

/// fsync of a directory: makes the renames done in it durable. Throws FileWriteError.
void syncDirectory(const std::filesystem::path& dir);

/// syncfs() of the filesystem holding `dir`: one call makes every deferred write durable, where an
/// fsync per file would cost a disk flush each. Throws FileWriteError.
void syncFilesystem(const std::filesystem::path& dir);

}  // namespace duloc::files
