// What the reader could not read in a damaged bag: per database file, the runs of message rows
// lost to corrupt or missing pages, the messages whose data could not be read, and the time each
// damaged run covers. The reader reads around the damage; this says what that cost.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duloc/common/logger.hpp"
#include "duloc/common/time.hpp"

namespace duloc::bag {

/// A run of consecutive message ids (rowids of `messages`) that could not be read: their pages
/// are corrupt, unreachable or cut off. rosbag2 numbers a file's messages 1, 2, 3 ... in the
/// order they were recorded, so the run's neighbours bound it in time.
struct DamagedRange {
  std::int64_t first_id = 0;            ///< first unreadable id
  std::optional<std::int64_t> last_id;  ///< last unreadable id; nullopt: the end is unknown
  bool to_end = false;                  ///< nothing was readable after it (a truncated file)
  std::optional<StampNs> before;        ///< [ns] receive time of the last readable message before
  std::optional<StampNs> after;         ///< [ns] receive time of the first readable message after

  /// The ids in the run; nullopt when its end is unknown.
  std::optional<std::uint64_t> messages() const;
  /// [ns] from `before` to `after` (0 when either is unknown).
  StampNs span() const;
};

/// A message whose row was read (id, time, topic) but whose data could not be.
struct UnreadableMessage {
  std::int64_t id = 0;
  StampNs recv_time = 0;  ///< [ns]
  std::string topic;
};

/// The damage found in one database file of a bag.
struct FileDamage {
  std::string file;                  ///< as the bag lists it, e.g. "IGV01_0.db3"
  std::string reason;                ///< SQLite's words for the first damage it reported
  std::uint64_t missing_bytes = 0;   ///< [bytes] cut from the end of the file; 0 if whole
  std::vector<DamagedRange> ranges;  ///< in id order
  std::vector<UnreadableMessage> unreadable_data;  ///< in id order; found while reading

  /// Messages lost: the ranges' known ids plus the unreadable data.
  std::uint64_t lostMessages() const;
  /// Whether lostMessages() is the whole loss (every range's end is known).
  bool lossKnown() const;
};

/// The damage of a whole bag: only the damaged files are listed. What is found while opening
/// (truncation, lost rows) is there at once; unreadable data only once the reader reached it.
struct BagDamage {
  std::vector<FileDamage> files;

  bool empty() const { return files.empty(); }
  std::uint64_t lostMessages() const;
  bool lossKnown() const;
  std::size_t rangeCount() const;
  /// [ns] the time the damaged ranges cover, summed (each from `before` to `after`).
  StampNs damagedSpan() const;
};

/// "21 messages unreadable in 1 range(s) covering 0.102 s" (" or more" after the count when a
/// range's end is unknown).
std::string summarizeBagDamage(const BagDamage& damage);

/// One line per damaged file for a log: what was lost, where in time, with units. `start` [ns]
/// is the bag's first receive time (times are shown as seconds after it). Empty when intact.
std::vector<std::string> describeBagDamage(const BagDamage& damage, StampNs start);

/// Warns through `logger` that `bag` was read around its damage: a summary line (messages lost,
/// time covered), then describeBagDamage's lines. Nothing when intact.
void logBagDamage(const Logger& logger, const std::string& bag, const BagDamage& damage,
                  StampNs start);

}  // namespace duloc::bag
