// SIGINT and SIGTERM as a request to stop: a run ends at the next tick, a batch hands out no
// more trials, and each writes a whole output folder (stop_reason / batch.json say so).
#pragma once

#include <signal.h>

#include <atomic>

namespace swarm3d::scenarios {

/// While it lives, SIGINT and SIGTERM set flag() instead of killing the process; a second signal
/// acts as usual (SA_RESETHAND), so an impatient user can still kill it. One at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

  /// True once a SIGINT or SIGTERM arrived (RunOptions::interrupt, BatchSpec::interrupt).
  const std::atomic<bool>& flag() const;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace swarm3d::scenarios
