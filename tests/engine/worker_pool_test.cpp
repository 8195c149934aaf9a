#include "engine/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace swarm3d::engine {
namespace {

TEST(WorkerPool, EveryIndexRunsOnceWhateverTheThreadCount) {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.threads(), threads);
    for (size_t n : {0u, 1u, 31u, 32u, 33u, 1000u}) {
      std::vector<std::atomic<int>> hits(n);
      pool.For(n, [&](size_t i) { hits[i].fetch_add(1); });
      for (size_t i = 0; i < n; ++i)
        EXPECT_EQ(hits[i].load(), 1) << threads << " " << n << " " << i;
    }
  }
}

TEST(WorkerPool, RangesAreContiguousInIndexOrderOnePerThread) {
  for (unsigned threads : {1u, 2u, 3u}) {
    WorkerPool pool(threads);
    for (size_t n : {0u, 5u, 32u, 1001u}) {
      std::vector<std::pair<size_t, size_t>> ranges(threads, {~size_t{0}, 0});
      const unsigned used = pool.ForRanges(n, [&](unsigned chunk, size_t begin, size_t end) {
        ASSERT_LT(chunk, threads);
        ranges[chunk] = {begin, end};
      });
      const unsigned expected = n < 32 ? 1 : threads;
      ASSERT_EQ(used, expected) << threads << " " << n;
      size_t next = 0;
      for (unsigned c = 0; c < used; ++c) {
        EXPECT_EQ(ranges[c].first, next) << threads << " " << n << " " << c;
        EXPECT_LE(ranges[c].first, ranges[c].second);
        next = ranges[c].second;
      }
      EXPECT_EQ(next, n);
    }
  }
}

TEST(WorkerPool, LongLoopsUseTheWorkersShortOnesStayOnTheCaller) {
  WorkerPool pool(2);
  const std::thread::id caller = std::this_thread::get_id();
  std::mutex mutex;
  std::set<std::thread::id> seen;
  pool.For(10, [&](size_t) {
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen, std::set<std::thread::id>{caller});
  seen.clear();
  // the caller claims a chunk first and takes the other too if the worker is not yet running;
  // a chunk that lasts 50 ms leaves the woken worker ample time to claim its own
  pool.For(1000, [&](size_t) {
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    std::lock_guard<std::mutex> lock(mutex);
    seen.insert(std::this_thread::get_id());
  });
  EXPECT_EQ(seen.size(), 2u);
  EXPECT_TRUE(seen.count(caller));
}

TEST(WorkerPool, EveryIndexRunsOnceWhicheverThreadClaimsItsChunk) {
  // loops of every length back to back: a worker that wakes late claims nothing twice and
  // nothing of a finished loop
  WorkerPool pool(3);
  std::vector<std::atomic<int>> runs(700);
  for (size_t n = 30; n < runs.size(); n += 7) {
    for (auto& r : runs) r.store(0);
    pool.For(n, [&](size_t i) { runs[i].fetch_add(1); });
    for (size_t i = 0; i < runs.size(); ++i)
      ASSERT_EQ(runs[i].load(), i < n ? 1 : 0) << n << " " << i;
  }
}

TEST(WorkerPool, ManyLoopsInARow) {
  // one loop per tick, many ticks: no job is lost or run twice between the wake-ups
  WorkerPool pool(3);
  std::atomic<long> sum{0};
  for (int k = 0; k < 2000; ++k)
    pool.For(64, [&](size_t i) { sum.fetch_add(static_cast<long>(i)); });
  EXPECT_EQ(sum.load(), 2000L * (63 * 64 / 2));
}

TEST(WorkerPool, TheLowestChunksExceptionReachesTheCaller) {
  WorkerPool pool(2);
  try {
    pool.For(100, [](size_t i) {
      if (i == 10) throw std::runtime_error("first");
      if (i == 90) throw std::runtime_error("second");
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "first");
  }
  // the pool still works after a throw
  std::atomic<int> count{0};
  pool.For(100, [&](size_t) { count.fetch_add(1); });
  EXPECT_EQ(count.load(), 100);
}

TEST(WorkerPool, NotParallelRunsEveryLoopOnTheCallingThread) {
  WorkerPool pool(2);
  pool.set_parallel(false);
  EXPECT_FALSE(pool.parallel());
  const auto caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  pool.For(
      10000, [&](size_t) { elsewhere += std::this_thread::get_id() != caller ? 1 : 0; }, 1);
  EXPECT_EQ(elsewhere.load(), 0);
  EXPECT_EQ(pool.ForRanges(
                10000, [](unsigned, size_t, size_t) {}, 1),
            1u);
  pool.set_parallel(true);
  EXPECT_TRUE(pool.parallel());
  EXPECT_EQ(pool.ForRanges(
                10000, [](unsigned, size_t, size_t) {}, 1),
            2u);
}

TEST(ParallelChooser, ProbesBothWaysInTurnsThenKeepsOneChoiceForTheEpoch) {
  WorkerPool pool(2);
  ParallelChooser chooser(pool);
  const uint32_t probes = 2 * ParallelChooser::kProbe;
  for (int epoch = 0; epoch < 2; ++epoch) {
    bool kept = false;
    for (uint32_t call = 0; call < ParallelChooser::kEpoch; ++call) {
      chooser.Begin();
      EXPECT_EQ(pool.parallel(), chooser.parallel());
      if (call < probes) {
        EXPECT_EQ(chooser.parallel(), (call / ParallelChooser::kProbeBlock) % 2 == 1) << call;
      } else if (call == probes) {
        kept = chooser.parallel();
      } else {
        ASSERT_EQ(chooser.parallel(), kept) << "call " << call << " of epoch " << epoch;
      }
      pool.For(64, [](size_t) {});
      chooser.End();
    }
  }
}

TEST(ParallelChooser, OneThreadIsNeverParallel) {
  WorkerPool pool(1);
  ParallelChooser chooser(pool);
  for (int call = 0; call < 200; ++call) {
    chooser.Begin();
    EXPECT_FALSE(pool.parallel());
    chooser.End();
  }
}

}  // namespace
}  // namespace swarm3d::engine
