// The simulation clock: an integer tick count at fixed dt (time = tick·dt, never accumulated)
// and the round bookkeeping of a RoundRule.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/agent.h"

namespace swarm3d::engine {

class Clock {
 public:
  Clock(double dt_s, const RoundRule& rule)
      : dt_s_(dt_s),
        kind_(rule.kind),
        limit_ticks_(TicksOf(
            rule.kind == RoundRule::Kind::kPeriodic ? rule.period_s : rule.timeout_s, dt_s)) {}

  /// Ticks completed so far.
  uint64_t tick() const { return tick_; }
  /// Time at the start of the next tick (= end of the last one), in seconds.
  double time_s() const { return static_cast<double>(tick_) * dt_s_; }
  double dt_s() const { return dt_s_; }
  /// Index of the round the next tick belongs to (= rounds completed so far).
  uint64_t round() const { return round_; }
  /// True when the next tick is the first of a round.
  bool round_start() const { return round_ticks_ == 0; }
  /// True when the last completed tick ended a round.
  bool round_ended() const { return round_ended_; }
  /// Arrival rounds that ended by their timeout, not because every agent arrived.
  uint64_t timeouts() const { return timeouts_; }
  /// Length of a periodic round, or the arrival timeout, in ticks.
  uint64_t limit_ticks() const { return limit_ticks_; }

  /// Closes a tick; all_at_goal says whether every live agent reported at_goal on it.
  void EndTick(bool all_at_goal) {
    ++tick_;
    ++round_ticks_;
    const bool timed_out = round_ticks_ >= limit_ticks_;
    round_ended_ = kind_ == RoundRule::Kind::kArrival ? (all_at_goal || timed_out) : timed_out;
    if (kind_ == RoundRule::Kind::kArrival && timed_out && !all_at_goal) ++timeouts_;
    if (round_ended_) {
      ++round_;
      round_ticks_ = 0;
    }
  }

  /// Whole ticks in duration_s (at least one), rounded to the nearest tick; infinite stays
  /// (practically) infinite.
  static uint64_t TicksOf(double duration_s, double dt_s) {
    const double ticks = std::round(duration_s / dt_s);
    if (!(ticks < 1.0e18)) return std::numeric_limits<uint64_t>::max();
    return static_cast<uint64_t>(std::max(1.0, ticks));
  }

 private:
  double dt_s_;
  RoundRule::Kind kind_;
  uint64_t limit_ticks_;
  uint64_t tick_ = 0;
  uint64_t round_ = 0;
  uint64_t round_ticks_ = 0;
  uint64_t timeouts_ = 0;
  bool round_ended_ = false;
};

}  // namespace swarm3d::engine
