// Reads any rosbag2 sqlite3 bag (Foxy to Jazzy; ours or recorded by ROS 2): topics, counts and
// messages in receive-time order across all of its .db3 files.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "duloc/bag/bag_damage.hpp"
#include "duloc/bag/bag_metadata.hpp"
#include "duloc/bag/bag_types.hpp"
#include "duloc/common/logger.hpp"

namespace duloc::bag {

/// What `ros2 bag info` shows, taken from the database files (the truth) and completed with
/// metadata.yaml (compression, custom data, file names) when there is one.
struct BagInfo {
  std::string directory;
  /// Counts, times and topics (with QoS, hashes and message definitions) from the db files;
  /// version (0 without metadata.yaml), compression, custom_data and relative_file_paths from
  /// metadata.yaml.
  BagMetadata metadata;
  std::uint64_t bag_size_bytes = 0;  ///< [bytes] sum of the stored files as they lie on disk
  bool has_metadata_file = false;
  int db_schema_version = 0;  ///< of the first file: 1-2 Foxy/Galactic, 3 Humble, 4 Iron+
};

class BagReader {
 public:
  /// `path` is a bag directory, its metadata.yaml or a single .db3 file. Throws BagError
  /// naming the file at fault when the bag cannot be read: not a bag, or a file whose schema or
  /// topics are unreadable. Damage to the messages (corrupt pages, a file cut short) is read
  /// around: every readable message is played and damage() says what was not. A missing
  /// metadata.yaml next to valid .db3 files is only a warning through `logger`.
  explicit BagReader(const std::string& path, Logger logger = {});
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const BagInfo& info() const;
  /// The topic called `name`, or nullptr.
  const TopicInfo* topic(const std::string& name) const;

  /// Restricts next() to `topics` (all if empty) and restarts from the first message.
  void setTopicFilter(std::vector<std::string> topics);

  /// The next message in (receive time, file, id) order, decompressed; nullopt at the end.
  /// Messages on damaged pages are passed over (see damage()). Throws CorruptMessageError for
  /// a blob that fails to decompress (the reader has moved past it, so the caller may go on)
  /// and BagError when a file cannot be read at all.
  std::optional<BagMessage> next();
  /// As next(), but the message is seen where it lies (the database row, or the reader's
  /// decompression buffer) instead of copied out: for replaying large messages such as sweeps.
  std::optional<BagMessageView> nextView();

  /// What could not be read; empty for an intact bag. Truncation and unreadable rows are known
  /// from the start (info() counts the readable messages); a message whose data alone is
  /// unreadable is added when next() or nextView() reaches it.
  BagDamage damage() const;

 private:
  class Impl;
  Impl& impl() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace duloc::bag
