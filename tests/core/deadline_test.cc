// Deadline (core/deadline.h) on an injected clock, so that expiry is decided by the test and
// not by how fast the machine runs: the remaining time is limit − (clock reading − start),
// exactly, at every reading.
#include <chrono>
#include <cmath>

#include <gtest/gtest.h>

#include "core/deadline.h"

namespace trajlab {
namespace {

// A clock the test moves by hand.
Deadline::Clock::time_point g_now{};
Deadline::Clock::time_point FakeNow() { return g_now; }
void Advance(double seconds) {
  g_now += std::chrono::duration_cast<Deadline::Clock::duration>(
      std::chrono::duration<double>(seconds));
}

TEST(Deadline, DefaultHasNoLimit) {
  const Deadline none;
  EXPECT_FALSE(none.has_limit());
  EXPECT_FALSE(none.Expired());
  EXPECT_TRUE(std::isinf(none.Remaining()));
  EXPECT_TRUE(std::isinf(none.limit_s()));
  EXPECT_EQ(none.Elapsed(), 0.0);
}

TEST(Deadline, NanAndHugeLimitsMeanNoLimit) {
  for (double limit : {double(NAN), double(INFINITY), 2.0 * Deadline::kMaxLimitSeconds}) {
    const Deadline d = Deadline::After(limit, &FakeNow);
    EXPECT_FALSE(d.has_limit()) << limit;
    EXPECT_FALSE(d.Expired()) << limit;
  }
}

TEST(Deadline, ZeroAndNegativeLimitsHaveAlreadyExpired) {
  for (double limit : {0.0, -1.0}) {
    const Deadline d = Deadline::After(limit, &FakeNow);
    EXPECT_TRUE(d.has_limit());
    EXPECT_TRUE(d.Expired()) << limit;
    EXPECT_EQ(d.Remaining(), 0.0);
  }
}

TEST(Deadline, RemainingFollowsTheClockAndCopiesShareTheEnd) {
  g_now = Deadline::Clock::time_point{} + std::chrono::hours(1);
  const Deadline d = Deadline::After(2.0, &FakeNow);
  const Deadline copy = d;
  EXPECT_NEAR(d.Remaining(), 2.0, 1e-9);
  Advance(0.5);
  EXPECT_NEAR(d.Remaining(), 1.5, 1e-9);
  EXPECT_NEAR(copy.Remaining(), 1.5, 1e-9);
  EXPECT_NEAR(d.Elapsed(), 0.5, 1e-9);
  EXPECT_FALSE(copy.Expired());
  Advance(1.5);  // exactly at the end
  EXPECT_TRUE(d.Expired());
  EXPECT_TRUE(copy.Expired());
  EXPECT_EQ(d.Remaining(), 0.0);
  EXPECT_DOUBLE_EQ(d.limit_s(), 2.0);
}

TEST(Deadline, TinyLimitIsInTheFutureWhenMadeAndPastOneTickLater) {
  const Deadline d = Deadline::After(1e-12, &FakeNow);
  EXPECT_FALSE(d.Expired());
  EXPECT_GT(d.Remaining(), 0.0);
  g_now += Deadline::Clock::duration(1);
  EXPECT_TRUE(d.Expired());
}

TEST(Deadline, RealClockExpires) {
  const Deadline d = Deadline::After(1e-3);
  while (!d.Expired()) {
  }
  EXPECT_GE(d.Elapsed(), 1e-3);
  EXPECT_EQ(d.Remaining(), 0.0);
}

}  // namespace
}  // namespace trajlab
