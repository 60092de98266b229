// The raise/clear state machine: hold times, hysteresis band, minimum active time.
#include <gtest/gtest.h>

#include "duloc/monitor/alert_latch.hpp"

namespace duloc::monitor {
namespace {

constexpr StampNs kS = kNsPerSecond;

TEST(AlertLatch, RaisesOnlyOnceTheBadConditionHeldForTheHold) {
  AlertLatch latch;
  const LatchParams p{1.0, 2.0, 0.0};
  EXPECT_EQ(latch.observe(true, false, 10 * kS, p), LatchEvent::kNone);
  EXPECT_EQ(latch.observe(true, false, 10 * kS + kS / 2, p), LatchEvent::kNone);
  EXPECT_EQ(latch.observe(true, false, 11 * kS, p), LatchEvent::kRaised);
  EXPECT_TRUE(latch.active());
  EXPECT_EQ(latch.raisedNs(), 11 * kS);
  EXPECT_EQ(latch.observe(true, false, 12 * kS, p), LatchEvent::kNone);  // raised once
}

TEST(AlertLatch, AnInterruptedBadSpellRestartsTheHold) {
  AlertLatch latch;
  const LatchParams p{1.0, 2.0, 0.0};
  latch.observe(true, false, 10 * kS, p);
  latch.observe(false, false, 10 * kS + kS / 2, p);  // in the band: the hold restarts
  EXPECT_EQ(latch.observe(true, false, 11 * kS, p), LatchEvent::kNone);
  EXPECT_EQ(latch.observe(true, false, 12 * kS, p), LatchEvent::kRaised);
}

TEST(AlertLatch, ClearsAfterTheClearHoldAndTheMinimumActiveTime) {
  AlertLatch latch;
  const LatchParams p{0.0, 1.0, 5.0};
  ASSERT_EQ(latch.observe(true, false, 10 * kS, p), LatchEvent::kRaised);
  EXPECT_EQ(latch.observe(false, true, 11 * kS, p), LatchEvent::kNone);
  EXPECT_EQ(latch.observe(false, true, 13 * kS, p), LatchEvent::kNone);  // held, but up < 5 s
  EXPECT_EQ(latch.observe(false, true, 15 * kS, p), LatchEvent::kCleared);
  EXPECT_FALSE(latch.active());
}

TEST(AlertLatch, TheHysteresisBandNeitherRaisesNorClears) {
  AlertLatch latch;
  const LatchParams p{0.0, 0.0, 0.0};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(latch.observe(false, false, i * kS, p), LatchEvent::kNone);
  ASSERT_EQ(latch.observe(true, false, 6 * kS, p), LatchEvent::kRaised);
  for (int i = 7; i < 12; ++i) EXPECT_EQ(latch.observe(false, false, i * kS, p), LatchEvent::kNone);
  EXPECT_TRUE(latch.active());
  EXPECT_EQ(latch.observe(false, true, 13 * kS, p), LatchEvent::kCleared);
}

TEST(AlertLatch, RaiseNowAndClearNowIgnoreHolds) {
  AlertLatch latch;
  EXPECT_EQ(latch.raiseNow(kS), LatchEvent::kRaised);
  EXPECT_EQ(latch.raiseNow(2 * kS), LatchEvent::kNone);
  EXPECT_EQ(latch.clearNow(), LatchEvent::kCleared);
  EXPECT_EQ(latch.clearNow(), LatchEvent::kNone);
}

TEST(AlertLatch, NegativeHoldsAreRejectedByName) {
  try {
    validate(LatchParams{-1.0, 0.0, 0.0}, "drift.latch");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("drift.latch.raise_hold_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace duloc::monitor
