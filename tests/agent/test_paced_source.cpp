// Replay against the steady clock: frames are due at their arrival time divided by the rate, and
// stop() ends a wait at once.
#include <gtest/gtest.h>

#include <thread>

#include "duloc/agent/paced_source.hpp"

namespace duloc::agent {
namespace {

using Clock = std::chrono::steady_clock;

/// IMU samples every 10 ms over `seconds`, then one sweep whose last point is 0.1 s after it.
class ScriptedSource final : public SensorSource {
 public:
  explicit ScriptedSource(double seconds) : count_(static_cast<int>(seconds * 100.0)) {}
  std::optional<SensorFrame> next() override {
    if (i_ < count_) {
      ImuSample s;
      s.stamp = 10'000'000LL * i_++;
      return SensorFrame(s);
    }
    if (i_++ == count_) {
      LidarSweep sweep;
      sweep.stamp = 10'000'000LL * count_;
      LidarPoint p;
      p.time = 0.1F;
      sweep.points.push_back(p);
      return SensorFrame(sweep);
    }
    return std::nullopt;
  }

 private:
  int count_;
  int i_ = 0;
};

double secondsToDrain(PacedSource& paced) {
  const auto start = Clock::now();
  while (paced.next()) {
  }
  return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(PacedSource, ArrivalOfASweepIsItsLastPoint) {
  LidarSweep sweep;
  sweep.stamp = 1'000'000'000LL;
  LidarPoint p;
  p.time = 0.095F;
  sweep.points.push_back(p);
  EXPECT_NEAR(static_cast<double>(arrivalStamp(SensorFrame(sweep))), 1.095e9, 1e3);
}

TEST(PacedSource, FollowsTheRate) {
  ScriptedSource at_4x(0.8);  // 0.9 s of sensor time at 4x: ~0.225 s
  PacedSource paced(at_4x, 4.0);
  const double seconds = secondsToDrain(paced);
  EXPECT_GT(seconds, 0.2);
  EXPECT_LT(seconds, 0.4);
  ScriptedSource fast(5.0);
  PacedSource unpaced(fast, 0.0);
  EXPECT_LT(secondsToDrain(unpaced), 0.1) << "rate 0: as fast as possible";
  ScriptedSource any(1.0);
  EXPECT_THROW(PacedSource(any, -1.0), std::invalid_argument);
}

TEST(PacedSource, StopEndsAWait) {
  ScriptedSource slow(100.0);
  PacedSource paced(slow, 0.01);  // the second frame would be due after 1 s
  ASSERT_TRUE(paced.next());
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    paced.stop();
  });
  const auto start = Clock::now();
  EXPECT_FALSE(paced.next());
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 0.5);
  stopper.join();
}

}  // namespace
}  // namespace duloc::agent
