// The StoreWriter over a store double: retention at start, a submitted record written within one
// flush interval in one append, rows kept across a failing append and written on the next, the
// rest written at stop, and nothing accepted after it.
#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "duloc/monitor/store_writer.hpp"

namespace duloc::monitor {
namespace {

class StoreDouble final : public MonitorStore {
 public:
  void append(const FleetRecord& record) override {
    std::lock_guard<std::mutex> lock(mutex);
    if (failing) throw std::runtime_error("disk full");
    appends.push_back(record);
  }
  StoredState load(std::size_t) override { return {}; }
  VehicleHistory history(const HistoryQuery&) override { return {}; }
  RetentionResult applyRetention(StampNs, const RetentionParams&) override {
    std::lock_guard<std::mutex> lock(mutex);
    ++retentions;
    return {};
  }
  std::string describe() const override { return "store double"; }

  std::size_t rows() {
    std::lock_guard<std::mutex> lock(mutex);
    std::size_t n = 0;
    for (const auto& r : appends) n += r.size();
    return n;
  }

  std::mutex mutex;
  bool failing = false;
  int retentions = 0;
  std::vector<FleetRecord> appends;
};

FleetRecord events(int n) {
  FleetRecord r;
  for (int i = 0; i < n; ++i) r.events.push_back({i, "IGV01", FleetEventKind::kSeen, ""});
  return r;
}

bool waitFor(StoreDouble& store, std::size_t rows, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (store.rows() < rows) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

StoreWriterParams fast() {
  StoreWriterParams p;
  p.flush_interval_s = 0.05;
  return p;
}

TEST(StoreWriterTest, WritesEachGatheringInOneAppendWithinAFlushInterval) {
  StoreDouble store;
  StoreWriter writer(store, fast());
  EXPECT_EQ(store.retentions, 1);
  writer.submit(events(3));
  writer.submit(events(2));
  ASSERT_TRUE(waitFor(store, 5, 2.0));
  EXPECT_LE(store.appends.size(), 2u);
  writer.stop();
  EXPECT_EQ(writer.stats().rows_written, 5u);
  EXPECT_EQ(writer.stats().failures, 0u);
}

TEST(StoreWriterTest, KeepsTheRowsOfAFailedAppendForTheNextOne) {
  StoreDouble store;
  store.failing = true;
  StoreWriter writer(store, fast());
  writer.submit(events(4));
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (writer.stats().failures == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(writer.stats().failures, 0u);
  {
    std::lock_guard<std::mutex> lock(store.mutex);
    store.failing = false;
  }
  writer.submit(events(1));
  ASSERT_TRUE(waitFor(store, 5, 2.0));
  EXPECT_EQ(writer.stats().rows_dropped, 0u);
}

TEST(StoreWriterTest, StopWritesWhatIsLeftAndLaterSubmitsAreDropped) {
  StoreDouble store;
  StoreWriterParams slow;
  slow.flush_interval_s = 60.0;
  StoreWriter writer(store, slow);
  writer.submit(events(7));
  writer.stop();
  EXPECT_EQ(store.rows(), 7u);
  writer.submit(events(1));
  EXPECT_EQ(store.rows(), 7u);
}

TEST(StoreWriterTest, DropsThePendingPosesFirstBeyondTheBound) {
  StoreDouble store;
  store.failing = true;
  StoreWriterParams p = fast();
  p.max_pending = 10;
  StoreWriter writer(store, p);
  FleetRecord r = events(2);
  for (int i = 0; i < 20; ++i) r.poses.push_back(PoseSample{});
  writer.submit(std::move(r));
  EXPECT_EQ(writer.stats().rows_dropped, 20u);
  {
    std::lock_guard<std::mutex> lock(store.mutex);
    store.failing = false;
  }
  ASSERT_TRUE(waitFor(store, 2, 2.0));
  writer.stop();
  EXPECT_EQ(store.rows(), 2u);
}

}  // namespace
}  // namespace duloc::monitor
