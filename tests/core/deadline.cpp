#include "graspdb/core/deadline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace graspdb {
namespace {

// A clock the test sets by hand.
struct HandClock {
  std::shared_ptr<double> seconds = std::make_shared<double>(100.0);
  double operator()() const { return *seconds; }
};

TEST(Deadline, PassesWhenItsClockReachesTheLimitCountedFromItsCreation) {
  const HandClock clock;
  const Deadline deadline(2.5, clock);
  EXPECT_FALSE(deadline.passed());
  EXPECT_EQ(deadline.remaining(), 2.5);
  *clock.seconds = 102.4;
  EXPECT_FALSE(deadline.passed());
  *clock.seconds = 102.5;
  EXPECT_TRUE(deadline.passed());
  EXPECT_EQ(deadline.remaining(), 0.0);
  EXPECT_EQ(deadline.now(), 102.5);
}

TEST(Deadline, ALimitOfZeroHasPassedAlready) {
  EXPECT_TRUE(Deadline(0.0, HandClock{}).passed());
  EXPECT_TRUE(Deadline(0.0).passed());
}

TEST(Deadline, NeverPassesButStillReadsTheSteadyClock) {
  const Deadline never = Deadline::never();
  EXPECT_FALSE(never.passed());
  EXPECT_TRUE(std::isinf(never.remaining()));
  const double a = never.now();
  EXPECT_GE(never.now(), a);
}

TEST(Deadline, WithinKeepsWhicheverEndComesFirst) {
  const HandClock clock;
  const Deadline outer(10.0, clock);  // ends at 110
  *clock.seconds = 104.0;
  const Deadline shorter = outer.within(3.0);  // 107 comes first
  const Deadline longer = outer.within(30.0);  // 110 comes first
  EXPECT_EQ(shorter.remaining(), 3.0);
  EXPECT_EQ(longer.remaining(), 6.0);
  *clock.seconds = 107.0;
  EXPECT_TRUE(shorter.passed());
  EXPECT_FALSE(longer.passed());
  EXPECT_FALSE(outer.passed());
  *clock.seconds = 110.0;
  EXPECT_TRUE(longer.passed());
  EXPECT_TRUE(Deadline::never().within(0.0).passed());
}

}  // namespace
}  // namespace graspdb
