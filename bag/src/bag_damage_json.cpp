// The JSON of a bag's damage (see bag_damage_json.hpp).
#include "duloc/bag/bag_damage_json.hpp"

namespace duloc::bag {
namespace {

template <typename T>
nlohmann::json orNull(const std::optional<T>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json();
}

nlohmann::json rangeJson(const DamagedRange& range) {
  return {{"first_id", range.first_id},
          {"last_id", orNull(range.last_id)},
          {"messages", orNull(range.messages())},
          {"to_end", range.to_end},
          {"before_stamp_ns", orNull(range.before)},
          {"after_stamp_ns", orNull(range.after)},
          {"span_s", static_cast<double>(range.span()) * 1e-9}};
}

nlohmann::json fileJson(const FileDamage& file) {
  nlohmann::json ranges = nlohmann::json::array();
  for (const DamagedRange& range : file.ranges) ranges.push_back(rangeJson(range));
  nlohmann::json unreadable = nlohmann::json::array();
  for (const UnreadableMessage& message : file.unreadable_data) {
    unreadable.push_back(
        {{"id", message.id}, {"topic", message.topic}, {"stamp_ns", message.recv_time}});
  }
  return {{"file", file.file},
          {"reason", file.reason},
          {"missing_bytes", file.missing_bytes},
          {"ranges", ranges},
          {"unreadable_data", unreadable}};
}

}  // namespace

nlohmann::json bagDamageJson(const BagDamage& damage) {
  nlohmann::json files = nlohmann::json::array();
  for (const FileDamage& file : damage.files) files.push_back(fileJson(file));
  return {{"damaged", !damage.empty()},
          {"messages_unreadable", damage.lostMessages()},
          {"loss_known", damage.lossKnown()},
          {"damaged_ranges", damage.rangeCount()},
          {"damaged_span_s", static_cast<double>(damage.damagedSpan()) * 1e-9},
          {"files", files}};
}

}  // namespace duloc::bag
