// Reading one rosbag2 sqlite3 file, tolerant of the schema differences between distros.
#include "db_file_reader.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "duloc/bag/bag_error.hpp"
#include "sqlite_header.hpp"

namespace duloc::bag::detail {
namespace {

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

SqliteDb openChecked(const std::string& path) {
  checkSqliteFile(path);
  return SqliteDb(path, SqliteDb::Mode::kReadOnly);
}

}  // namespace

DbFileReader::DbFileReader(std::string path) : path_(std::move(path)), db_(openChecked(path_)) {
  // The first query is where SQLite notices a file that is not a database.
  if (!db_.tableExists("topics") || !db_.tableExists("messages")) {
    throw BagError(
        fmt::format("{}: not a rosbag2 database: no 'topics' or 'messages' table", path_));
  }
  readSchema();
  readTopics();
  readDefinitions();
  readCounts();
}

void DbFileReader::readSchema() {
  const auto topic_columns = db_.columns("topics");
  if (db_.tableExists("schema")) {
    auto statement = db_.prepare("SELECT schema_version, ros_distro FROM schema;", "read schema");
    if (statement.step()) {
      schema_version_ = static_cast<int>(statement.columnInt64(0));
      ros_distro_ = statement.columnText(1);
    }
  }
  if (schema_version_ == 0) {
    // Before the schema table (Foxy, Galactic): the QoS column tells version 2 from 1.
    schema_version_ = contains(topic_columns, "offered_qos_profiles") ? 2 : 1;
  }
}

void DbFileReader::readTopics() {
  const auto columns = db_.columns("topics");
  const bool has_qos = contains(columns, "offered_qos_profiles");
  const bool has_hash = contains(columns, "type_description_hash");
  const std::string sql = fmt::format(
      "SELECT id, name, type, serialization_format, {}, {} FROM topics ORDER BY id;",
      has_qos ? "offered_qos_profiles" : "''", has_hash ? "type_description_hash" : "''");
  auto statement = db_.prepare(sql, "read topics");
  while (statement.step()) {
    DbTopic topic;
    topic.id = statement.columnInt64(0);
    topic.info.name = statement.columnText(1);
    topic.info.type = statement.columnText(2);
    topic.info.serialization_format = statement.columnText(3);
    topic.info.offered_qos_profiles = statement.columnText(4);
    topic.info.type_description_hash = statement.columnText(5);
    topic.info.message_definition_encoding.clear();
    topics_.push_back(std::move(topic));
  }
}

void DbFileReader::readDefinitions() {
  if (!db_.tableExists("message_definitions")) return;  // before schema version 4
  auto statement = db_.prepare(
      "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions "
      "ORDER BY id;",
      "read message definitions");
  while (statement.step()) {
    const std::string type = statement.columnText(0);
    for (auto& topic : topics_) {
      if (topic.info.type != type || !topic.info.message_definition_encoding.empty()) continue;
      topic.info.message_definition_encoding = statement.columnText(1);
      topic.info.message_definition = statement.columnText(2);
    }
  }
}

void DbFileReader::readCounts() {
  auto statement = db_.prepare(
      "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages "
      "GROUP BY topic_id;",
      "count messages");
  while (statement.step()) {
    const std::int64_t id = statement.columnInt64(0);
    auto it = std::find_if(topics_.begin(), topics_.end(),
                           [id](const DbTopic& topic) { return topic.id == id; });
    if (it == topics_.end()) {
      throw BagError(
          fmt::format("{}: messages refer to topic id {} which the topics table "
                      "does not list",
                      path_, id));
    }
    it->count = static_cast<std::uint64_t>(statement.columnInt64(1));
    it->first_stamp = statement.columnInt64(2);
    it->last_stamp = statement.columnInt64(3);
  }
}

void DbFileReader::startIteration(const std::vector<std::string>& topic_names) {
  std::vector<std::int64_t> ids;
  for (const auto& topic : topics_) {
    if (topic_names.empty() || contains(topic_names, topic.info.name)) ids.push_back(topic.id);
  }
  cursor_.reset();
  has_row_ = false;
  if (ids.empty()) return;
  std::string where;
  if (!topic_names.empty()) {
    where = " WHERE topic_id IN (?";
    for (std::size_t i = 1; i < ids.size(); ++i) where += ", ?";
    where += ")";
  }
  cursor_.emplace(db_.prepare(
      "SELECT id, timestamp, topic_id, data FROM messages" + where + " ORDER BY timestamp, id;",
      "read messages"));
  if (!topic_names.empty()) {
    for (std::size_t i = 0; i < ids.size(); ++i)
      cursor_->bindInt64(static_cast<int>(i + 1), ids[i]);
  }
  advance();
}

StampNs DbFileReader::rowStamp() const { return cursor_->columnInt64(1); }
std::int64_t DbFileReader::rowId() const { return cursor_->columnInt64(0); }
const DbTopic& DbFileReader::rowTopic() const { return *row_topic_; }
ByteView DbFileReader::rowData() const { return cursor_->columnBlob(3); }

void DbFileReader::advance() {
  has_row_ = cursor_ && cursor_->step();
  if (!has_row_) return;
  row_topic_ = topicById(cursor_->columnInt64(2));
  if (!row_topic_) {
    has_row_ = false;
    throw BagError(fmt::format("{}: message id {} refers to unknown topic id {}", path_, rowId(),
                               cursor_->columnInt64(2)));
  }
}

const DbTopic* DbFileReader::topicById(std::int64_t id) const {
  for (const auto& topic : topics_) {
    if (topic.id == id) return &topic;
  }
  return nullptr;
}

}  // namespace duloc::bag::detail
