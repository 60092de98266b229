// The text `ros2 bag info` prints for a bag (rosbag2_py's format_bag_metadata, Jazzy).
#pragma once

#include <cstdint>
#include <string>

#include "duloc/bag/bag_damage.hpp"
#include "duloc/bag/bag_reader.hpp"

namespace duloc::bag {

/// An empty line, then "Files:", "Bag size:", "Storage id:", "ROS Distro:", "Duration:",
/// "Start:", "End:", "Messages:", "Topic information:", "Service:" and "Service information:"
/// lines (sorted by name; service event topics listed as services, as Jazzy does), values
/// aligned at column 19, dates in local time.
std::string formatBagInfo(const BagInfo& info);

/// What `duloc-bag info` adds after the summary for a damaged bag: a "Damage:" line (messages
/// unreadable, ranges, time covered) and describeBagDamage's lines, aligned as the summary is;
/// `start` [ns] is the bag's first receive time. "" when intact.
std::string formatBagDamageInfo(const BagDamage& damage, StampNs start);

/// "512 B", "1.5 KiB", "3.2 GiB" as rosbag2 rounds them.
std::string formatFileSize(std::uint64_t bytes);

/// "12.000000001" (seconds with nine decimals).
std::string formatDurationSeconds(StampNs duration);

/// "Mar 28 2023 07:25:54.559472320 (1679988354.559472320)" in local time.
std::string formatTimePoint(StampNs stamp);

}  // namespace duloc::bag
