// Finding the storage files of a bag: from metadata.yaml when there is one, else by listing
// the directory; FILE-mode (.db3.zstd) files are decompressed into a private temporary folder.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "duloc/bag/bag_metadata.hpp"
#include "duloc/common/logger.hpp"

namespace duloc::bag::detail {

/// A temporary directory removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct BagFiles {
  std::filesystem::path directory;
  std::optional<BagMetadata> metadata;           ///< parsed metadata.yaml, if present
  std::vector<std::string> relative_paths;       ///< as metadata.yaml lists them (or found)
  std::vector<std::filesystem::path> stored;     ///< files as they lie on disk
  std::vector<std::filesystem::path> databases;  ///< readable .db3 files (maybe in `temp`)
  std::optional<TempDir> temp;                   ///< holds decompressed FILE-mode databases
};

/// Throws BagError naming the path at fault.
void locateBagFiles(const std::string& path, const Logger& logger, BagFiles& out);

}  // namespace duloc::bag::detail
