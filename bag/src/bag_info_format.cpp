// `ros2 bag info` text layout.
#include "duloc/bag/bag_info_format.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ctime>
#include <vector>

namespace duloc::bag {
namespace {

constexpr int kIndent = 19;  // width of "Topic information: "

std::string label(const char* name) { return fmt::format("{:<{}}", name, kIndent); }

}  // namespace

std::string formatFileSize(std::uint64_t bytes) {
  static constexpr const char* kUnits[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  double size = static_cast<double>(bytes);
  int unit = 0;
  while (size >= 1024.0 && unit < 4) {
    size /= 1024.0;
    ++unit;
  }
  return unit == 0 ? fmt::format("{} B", bytes) : fmt::format("{:.1f} {}", size, kUnits[unit]);
}

std::string formatDurationSeconds(StampNs duration) { return formatSeconds(duration); }

std::string formatTimePoint(StampNs stamp) {
  StampNs seconds = stamp / kNsPerSecond;
  StampNs nanos = stamp % kNsPerSecond;
  if (nanos < 0) {
    nanos += kNsPerSecond;
    --seconds;
  }
  const std::time_t time = static_cast<std::time_t>(seconds);
  std::tm local{};
  localtime_r(&time, &local);
  char date[64];
  std::strftime(date, sizeof(date), "%b %e %Y %H:%M:%S", &local);
  return fmt::format("{}.{:09d} ({}.{:09d})", date, nanos, seconds, nanos);
}

std::string formatBagInfo(const BagInfo& info) {
  const BagMetadata& metadata = info.metadata;
  const std::string indent(kIndent, ' ');
  std::string out;
  out += label("Files:");
  if (metadata.relative_file_paths.empty()) out += "\n";
  for (std::size_t i = 0; i < metadata.relative_file_paths.size(); ++i) {
    out += (i == 0 ? "" : indent) + metadata.relative_file_paths[i] + "\n";
  }
  out += label("Bag size:") + formatFileSize(info.bag_size_bytes) + "\n";
  out += label("Storage id:") + metadata.storage_identifier + "\n";
  out += label("ROS Distro:") + (metadata.ros_distro.empty() ? "unknown" : metadata.ros_distro) +
         "\n";
  out += label("Duration:") + formatDurationSeconds(metadata.duration) + "s\n";
  out += label("Start:") + formatTimePoint(metadata.starting_time) + "\n";
  out += label("End:") + formatTimePoint(metadata.starting_time + metadata.duration) + "\n";
  out += label("Messages:") + std::to_string(metadata.message_count) + "\n";
  std::vector<TopicSummary> topics = metadata.topics_with_message_count;
  std::sort(topics.begin(), topics.end(), [](const TopicSummary& a, const TopicSummary& b) {
    return a.topic.name < b.topic.name;
  });
  out += label("Topic information:");
  if (topics.empty()) out += "\n";
  for (std::size_t i = 0; i < topics.size(); ++i) {
    out += fmt::format("{}Topic: {} | Type: {} | Count: {} | Serialization Format: {}\n",
                       i == 0 ? "" : indent, topics[i].topic.name, topics[i].topic.type,
                       topics[i].message_count, topics[i].topic.serialization_format);
  }
  return out;
}

}  // namespace duloc::bag
