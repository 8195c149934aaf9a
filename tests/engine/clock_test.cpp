#include "engine/clock.h"

#include <gtest/gtest.h>

namespace swarm3d::engine {
namespace {

using Kind = RoundRule::Kind;

TEST(Clock, TimeIsTickTimesDt) {
  Clock clock(0.01, {Kind::kPeriodic, 0.01, 60.0});
  for (int i = 0; i < 1000; ++i) clock.EndTick(false);
  EXPECT_EQ(clock.tick(), 1000u);
  EXPECT_EQ(clock.time_s(), 1000 * 0.01);
}

TEST(Clock, PeriodicRoundsCountWholeTicks) {
  // 0.07 / 0.01 is not exact in floating point; the round must still last 7 ticks
  Clock clock(0.01, {Kind::kPeriodic, 0.07, 60.0});
  EXPECT_EQ(clock.limit_ticks(), 7u);
  EXPECT_TRUE(clock.round_start());
  int ended = 0;
  for (int i = 1; i <= 70; ++i) {
    clock.EndTick(true);  // at_goal has no say in periodic rounds
    EXPECT_EQ(clock.round_ended(), i % 7 == 0) << i;
    EXPECT_EQ(clock.round_start(), i % 7 == 0) << i;
    ended += clock.round_ended();
  }
  EXPECT_EQ(ended, 10);
  EXPECT_EQ(clock.round(), 10u);
}

TEST(Clock, ArrivalRoundsEndAtGoalOrTimeout) {
  Clock clock(0.1, {Kind::kArrival, 0.01, 1.0});
  clock.EndTick(false);
  EXPECT_FALSE(clock.round_ended());
  clock.EndTick(true);
  EXPECT_TRUE(clock.round_ended());
  EXPECT_EQ(clock.round(), 1u);
  for (int i = 0; i < 9; ++i) {
    clock.EndTick(false);
    EXPECT_FALSE(clock.round_ended());
  }
  clock.EndTick(false);  // the 10th tick of the round reaches the 1 s timeout
  EXPECT_TRUE(clock.round_ended());
  EXPECT_EQ(clock.round(), 2u);
}

TEST(Clock, TicksOfRoundsAndNeverReturnsZero) {
  EXPECT_EQ(Clock::TicksOf(0.0, 0.01), 1u);
  EXPECT_EQ(Clock::TicksOf(0.3, 0.1), 3u);
  EXPECT_EQ(Clock::TicksOf(1e300, 0.01), std::numeric_limits<uint64_t>::max());
}

}  // namespace
}  // namespace swarm3d::engine
