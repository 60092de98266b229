// One .db3 file of a bag, read the way rosbag2's SqliteStorage reads it, for every schema
// version (1: Foxy without QoS column ... 4: Jazzy), plus a time-ordered message cursor.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duloc/bag/bag_types.hpp"
#include "sqlite_db.hpp"

namespace duloc::bag::detail {

struct DbTopic {
  std::int64_t id = 0;  ///< the topics.id of this file
  TopicInfo info;
  std::uint64_t count = 0;
  StampNs first_stamp = 0;  ///< [ns] valid when count > 0
  StampNs last_stamp = 0;
};

class DbFileReader {
 public:
  /// Checks the header, opens read-only and reads schema, topics, definitions and counts.
  /// Throws BagError naming `path` when it is not a readable rosbag2 sqlite3 file.
  explicit DbFileReader(std::string path);

  const std::string& path() const { return path_; }
  int schemaVersion() const { return schema_version_; }
  const std::string& rosDistro() const { return ros_distro_; }
  const std::vector<DbTopic>& topics() const { return topics_; }

  /// Starts (or restarts) iteration over the messages of `topic_names` (all if empty) in
  /// (timestamp, id) order, as rosbag2 plays them.
  void startIteration(const std::vector<std::string>& topic_names);
  bool hasRow() const { return has_row_; }
  StampNs rowStamp() const;
  std::int64_t rowId() const;
  const DbTopic& rowTopic() const;
  /// Valid until advance().
  ByteView rowData() const;
  void advance();

 private:
  void readSchema();
  void readTopics();
  void readDefinitions();
  void readCounts();
  const DbTopic* topicById(std::int64_t id) const;

  std::string path_;
  SqliteDb db_;
  int schema_version_ = 0;
  std::string ros_distro_;
  std::vector<DbTopic> topics_;
  std::optional<SqliteStatement> cursor_;
  bool has_row_ = false;
  const DbTopic* row_topic_ = nullptr;
};

}  // namespace duloc::bag::detail
