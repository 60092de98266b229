// Damaged bags are read around: a bag written by BagWriter, then damaged as a disk or a power
// loss would (garbage over 64 KB in the middle, a page of message rows overwritten, the last pages
// cut off), plays every message outside the damaged pages, in order and byte for byte, invents
// nothing, and says what it lost (ids, counts, time spans).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "bag_test_support.hpp"
#include "damage_bag_file.hpp"
#include "drive_bag.hpp"
#include "duloc/bag/bag_damage.hpp"
#include "duloc/bag/bag_error.hpp"
#include "duloc/bag/bag_reader.hpp"

namespace duloc::bag {
namespace {

using test::TempDir;

using test::Written;

constexpr StampNs kStart = test::kDriveStart;

std::vector<BagMessage> playAll(BagReader& reader) {
  std::vector<BagMessage> played;
  while (auto message = reader.next()) played.push_back(std::move(*message));
  return played;
}

bool inRange(const DamagedRange& range, std::int64_t id) {
  return id >= range.first_id && (range.last_id ? id <= *range.last_id : range.to_end);
}

bool lostByDamage(const FileDamage& damage, std::int64_t id) {
  for (const DamagedRange& range : damage.ranges) {
    if (inRange(range, id)) return true;
  }
  return std::any_of(damage.unreadable_data.begin(), damage.unreadable_data.end(),
                     [id](const UnreadableMessage& m) { return m.id == id; });
}

/// Whether `read` is `original` but for one stretch of at most 64 KB: garbage that landed inside
/// a message's data and left the page's structure intact (the data at the end of a leaf page's
/// cell, or on the last overflow page of a large message, whose chain pointer SQLite does not
/// follow). SQLite keeps no checksums and cannot see it.
bool differsByOneGarbageStretch(const std::vector<std::uint8_t>& read,
                                const std::vector<std::uint8_t>& original) {
  if (read.size() != original.size()) return false;
  const auto first = std::mismatch(read.begin(), read.end(), original.begin()).first;
  const auto last = std::mismatch(read.rbegin(), read.rend(), original.rbegin()).first;
  return static_cast<std::size_t>((read.rend() - last) - (first - read.begin())) <=
         test::kDamageBytes;
}

/// `played` is `written` less exactly the messages `damage` says are lost: in play order, with
/// their bytes, nothing invented; each lost run lies within its reported time span. At most two
/// messages (where the garbage starts and ends) may carry garbage SQLite cannot see.
/// `all_topics`: `written` is every message of the file, so the count lost is the damage's.
void expectReadAround(const std::vector<Written>& written, const std::vector<BagMessage>& played,
                      const FileDamage& damage, bool all_topics = true) {
  std::map<StampNs, const Written*> by_time;
  for (const Written& message : written) by_time[message.recv_time] = &message;
  std::set<std::int64_t> played_ids;  // ids are the file's: a topic subset has gaps
  StampNs previous = 0;
  int garbled = 0;
  for (const BagMessage& message : played) {
    const auto it = by_time.find(message.recv_time);
    ASSERT_NE(it, by_time.end()) << "invented a message at " << message.recv_time;
    const Written& original = *it->second;
    EXPECT_GT(message.recv_time, previous) << "out of order or played twice";
    previous = message.recv_time;
    EXPECT_EQ(message.topic, original.topic);
    if (message.data != original.data) {
      ++garbled;
      EXPECT_TRUE(differsByOneGarbageStretch(message.data, original.data)) << original.id;
    }
    EXPECT_FALSE(lostByDamage(damage, original.id)) << "id " << original.id << " reported lost";
    played_ids.insert(original.id);
  }
  EXPECT_LE(garbled, 2) << "messages whose data differs";
  std::uint64_t lost = 0;
  for (const Written& message : written) {
    if (played_ids.count(message.id) > 0) continue;
    ++lost;
    EXPECT_TRUE(lostByDamage(damage, message.id)) << "id " << message.id << " lost unreported";
    for (const DamagedRange& range : damage.ranges) {
      if (!inRange(range, message.id)) continue;
      if (range.before) {
        EXPECT_GT(message.recv_time, *range.before) << message.id;
      }
      if (range.after) {
        EXPECT_LT(message.recv_time, *range.after) << message.id;
      }
    }
  }
  if (all_topics && damage.lossKnown()) {
    EXPECT_EQ(damage.lostMessages(), lost);
  }
}

class DamagedBag : public ::testing::Test {
 protected:
  void SetUp() override {
    written_ = test::writeDriveBag(temp_.sub("bag"));
    db_ = temp_.sub("bag/bag_0.db3");
    size_ = std::filesystem::file_size(db_);
    page_ = test::sqlitePageSize(db_);
  }

  /// Plays the whole bag and checks it against what was written; returns its damage.
  BagDamage playAndCheck() {
    test::LogCapture log;
    BagReader reader(temp_.sub("bag"), log.logger());
    const std::vector<BagMessage> played = playAll(reader);
    BagDamage damage = reader.damage();
    if (damage.empty()) {
      expectReadAround(written_, played, FileDamage{});
    } else {
      EXPECT_EQ(damage.files.size(), 1u);
      EXPECT_EQ(damage.files[0].file, "bag_0.db3");
      EXPECT_TRUE(log.contains("reading around the damage"));
      expectReadAround(written_, played, damage.files[0]);
    }
    return damage;
  }

  TempDir temp_;
  std::vector<Written> written_;
  std::string db_;
  std::uintmax_t size_ = 0;
  std::size_t page_ = 0;
};

TEST_F(DamagedBag, AnIntactBagReportsNoDamage) { EXPECT_TRUE(playAndCheck().empty()); }

TEST_F(DamagedBag, GarbageOverTheMiddleCostsOnlyTheMessagesThere) {
  test::overwriteWithGarbage(db_, size_ / 2);
  const BagDamage damage = playAndCheck();
  ASSERT_FALSE(damage.empty());
  EXPECT_NE(damage.files[0].reason.find("malformed"), std::string::npos) << damage.files[0].reason;
  EXPECT_GT(damage.lostMessages(), 0u);
  // 64 KB touches two pages at most: rows of under 1 s of this drive, or a sweep's data.
  EXPECT_LT(damage.damagedSpan(), kNsPerSecond);
  EXPECT_LE(damage.lostMessages(), 2 * test::kDamageBytes / 300) << "IMU rows are ~300 bytes";
}

/// Garbage at a tenth, two tenths, ... of the file: wherever it lands past the tables (the
/// first pages), the bag is read around it.
class DamagedBagAt : public DamagedBag, public ::testing::WithParamInterface<int> {};

TEST_P(DamagedBagAt, GarbageAnywhereIsReadAround) {
  const auto tenths = static_cast<std::uintmax_t>(GetParam());
  test::overwriteWithGarbage(db_, size_ * tenths / 10, test::kDamageBytes, GetParam());
  const BagDamage damage = playAndCheck();
  EXPECT_LT(damage.damagedSpan(), kNsPerSecond);
}

INSTANTIATE_TEST_SUITE_P(Tenths, DamagedBagAt, ::testing::Range(1, 10));

TEST_F(DamagedBag, APageOfMessageRowsOverwrittenIsOneRangeWithItsTimeSpan) {
  test::overwriteWithGarbage(db_, test::middleLeafPage(db_), page_);
  const BagDamage damage = playAndCheck();
  ASSERT_EQ(damage.rangeCount(), 1u);
  const DamagedRange& range = damage.files[0].ranges[0];
  ASSERT_TRUE(range.last_id && range.before && range.after);
  EXPECT_GT(*range.messages(), 0u);
  EXPECT_GT(range.span(), 0);
  EXPECT_LT(range.span(), 2 * kNsPerSecond) << "one page of rows is well under 2 s of drive";
  EXPECT_EQ(damage.damagedSpan(), range.span());
}

TEST_F(DamagedBag, AFileCutAtAPageKeepsEverythingBeforeTheCut) {
  test::truncateTo(db_, size_ - 3 * page_);
  const BagDamage damage = playAndCheck();
  ASSERT_FALSE(damage.empty());
  const FileDamage& file = damage.files[0];
  EXPECT_EQ(file.missing_bytes, 3 * page_);
  EXPECT_NE(file.reason.find("truncated"), std::string::npos) << file.reason;
  ASSERT_FALSE(file.ranges.empty());
  const DamagedRange& tail = file.ranges.back();
  EXPECT_TRUE(tail.to_end);
  ASSERT_TRUE(tail.last_id) << "metadata.yaml says how many messages the file had";
  EXPECT_EQ(*tail.last_id, static_cast<std::int64_t>(written_.size()));
  EXPECT_TRUE(tail.before.has_value());
}

TEST_F(DamagedBag, AFileCutInsideAPageIsReadAroundToo) {
  test::truncateTo(db_, size_ * 2 / 3 + 1000);
  const BagDamage damage = playAndCheck();
  ASSERT_FALSE(damage.empty());
  EXPECT_GT(damage.files[0].missing_bytes, 0u);
  EXPECT_GT(damage.lostMessages(), written_.size() / 4);
}

TEST_F(DamagedBag, InfoCountsTheReadableMessages) {
  test::overwriteWithGarbage(db_, test::middleLeafPage(db_), page_);
  BagReader reader(temp_.sub("bag"));
  const BagDamage damage = reader.damage();  // rows are known lost from the start
  ASSERT_EQ(damage.rangeCount(), 1u);
  EXPECT_EQ(reader.info().metadata.message_count, written_.size() - damage.lostMessages());
}

TEST_F(DamagedBag, ATopicFilterReadsAroundTheDamage) {
  test::overwriteWithGarbage(db_, test::middleLeafPage(db_), page_);
  BagReader reader(temp_.sub("bag"));
  reader.setTopicFilter({"/imu/data"});
  const std::vector<BagMessage> played = playAll(reader);
  std::vector<Written> imu;
  std::copy_if(written_.begin(), written_.end(), std::back_inserter(imu),
               [](const Written& m) { return m.topic == "/imu/data"; });
  expectReadAround(imu, played, reader.damage().files.at(0), false);
}

TEST_F(DamagedBag, AFileCutBeforeItsTopicsIsAClearError) {
  test::truncateTo(db_, page_ + 100);
  const std::string message = test::bagErrorOf([&] { BagReader reader(temp_.sub("bag")); });
  EXPECT_NE(message.find("bag_0.db3"), std::string::npos) << message;
  EXPECT_NE(message.find("tables cannot be read"), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
}

TEST(BagDamageText, SaysWhatWasLostWithUnits) {
  BagDamage damage;
  FileDamage file;
  file.file = "IGV01_0.db3";
  file.reason = "database disk image is malformed";
  DamagedRange range;
  range.first_id = 100;
  range.last_id = 129;
  range.before = kStart + 1'000'000'000;
  range.after = kStart + 1'250'000'000;
  file.ranges.push_back(range);
  file.unreadable_data.push_back({400, kStart + 3'000'000'000, "/lidar/points"});
  damage.files.push_back(file);
  const std::vector<std::string> lines = describeBagDamage(damage, kStart);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "IGV01_0.db3: 31 messages unreadable (database disk image is malformed)");
  EXPECT_EQ(lines[1],
            "  ids 100-129: 30 messages unreadable, between +1.000 s and +1.250 s (0.250 s)");
  EXPECT_EQ(lines[2], "  id 400 on /lidar/points at +3.000 s: data unreadable");
}

}  // namespace
}  // namespace duloc::bag
