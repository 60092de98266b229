// rosbag2's metadata.yaml ("rosbag2_bagfile_information"): written in version 9 (Jazzy) layout,
// read from versions 1 to 9 (Foxy writes 4, Humble 5, Iron 8, Jazzy 9).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "duloc/bag/bag_types.hpp"
#include "duloc/common/time.hpp"

namespace duloc::bag {

/// One storage file of a bag (metadata version >= 5).
struct BagFileInfo {
  std::string path;           ///< relative to the bag directory, e.g. "IGV01_0.db3"
  StampNs starting_time = 0;  ///< [ns] earliest receive time in the file
  StampNs duration = 0;       ///< [ns] latest minus earliest receive time
  std::uint64_t message_count = 0;
};

struct BagMetadata {
  int version = 9;
  std::string storage_identifier = "sqlite3";
  StampNs starting_time = 0;  ///< [ns] earliest receive time of the bag
  StampNs duration = 0;       ///< [ns]
  std::uint64_t message_count = 0;
  std::vector<TopicSummary> topics_with_message_count;  ///< message definitions are not in here
  std::string compression_format;                       ///< "" or "zstd"
  std::string compression_mode;                         ///< "", "MESSAGE" or "FILE"
  std::vector<std::string> relative_file_paths;
  std::vector<BagFileInfo> files;
  std::map<std::string, std::string> custom_data;
  std::string ros_distro;  ///< "" when the writer did not record it (before Iron)
};

/// The YAML text rosbag2 writes: the mapping under `rosbag2_bagfile_information` when
/// `with_root` is true (metadata.yaml), the bare mapping otherwise (the db's metadata table).
/// Always emits version 9 fields, whatever `metadata.version` says.
std::string metadataToYaml(const BagMetadata& metadata, bool with_root);

/// Parses metadata YAML of any version 1-9 (with or without the root key). Fields a version
/// does not have are left at their defaults. Throws BagError naming `source` on bad YAML or a
/// missing or mistyped required field.
BagMetadata metadataFromYaml(const std::string& text, const std::string& source);

/// Reads `path` (a metadata.yaml file); throws BagError naming it.
BagMetadata readMetadataFile(const std::string& path);

/// Replaces `path` atomically (files::writeFileAtomic); throws BagError naming it.
void writeMetadataFile(const std::string& path, const BagMetadata& metadata);

}  // namespace duloc::bag
