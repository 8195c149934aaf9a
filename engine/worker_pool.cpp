#include "engine/worker_pool.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace swarm3d::engine {

/// The job the workers share: published by bumping `generation`. Its chunks are claimed from
/// `next` by whichever thread comes first, the calling one included, and the job is done when
/// `done` reaches the chunk count: a worker the scheduler has not run yet (frames rasterizing on
/// the other core, a busy machine) delays nothing, since the caller takes its chunk. Which thread
/// runs a chunk never changes what the chunk computes, so the bits stay the same.
/// Between two jobs a worker spins briefly before it sleeps, since the next job usually comes
/// within a fraction of a millisecond and a wake-up from sleep costs tens of microseconds.
struct WorkerPool::Shared {
  std::mutex mutex;
  std::condition_variable wake;
  std::atomic<uint64_t> generation{0};
  std::atomic<unsigned> next{0};  ///< the next chunk to claim (≥ chunks: none left)
  std::atomic<unsigned> done{0};  ///< chunks finished
  bool stop = false;
  unsigned chunks = 0;  ///< one per thread; set before the workers start, then only read
  size_t n = 0;
  const FunctionRef<void(unsigned, size_t, size_t)>* body = nullptr;
  std::vector<std::exception_ptr> errors;  ///< per chunk
  std::vector<std::thread> workers;

  void RunChunk(unsigned chunk) {
    const size_t begin = n * chunk / chunks, end = n * (chunk + 1) / chunks;
    try {
      (*body)(chunk, begin, end);
    } catch (...) {
      errors[chunk] = std::current_exception();
    }
  }

  /// Runs chunks until none is left to claim. A claim made after the job's chunks ran out finds
  /// `next` ≥ chunks; `next` is reset only once every chunk is done, so a late claim is either
  /// refused or a chunk of the next job, published before the reset.
  void Claim() {
    for (;;) {
      const unsigned chunk = next.fetch_add(1, std::memory_order_acq_rel);
      if (chunk >= chunks) return;
      RunChunk(chunk);
      done.fetch_add(1, std::memory_order_acq_rel);
    }
  }

  void Work() {
    uint64_t seen = 0;
    while (true) {
      // spin for a while, then sleep until the next job or the stop
      const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
      while (generation.load(std::memory_order_acquire) == seen &&
             std::chrono::steady_clock::now() < spin_until) {
      }
      if (generation.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return stop || generation.load(std::memory_order_acquire) != seen; });
        if (stop) return;
      }
      seen = generation.load(std::memory_order_acquire);
      Claim();
    }
  }
};

WorkerPool::WorkerPool(unsigned threads) : threads_(threads < 1 ? 1 : threads) {
  if (threads_ == 1) return;
  shared_ = std::make_unique<Shared>();
  shared_->errors.resize(threads_);
  shared_->chunks = threads_;
  for (unsigned t = 1; t < threads_; ++t) {
    shared_->workers.emplace_back([s = shared_.get()] { s->Work(); });
  }
}

WorkerPool::~WorkerPool() {
  if (!shared_) return;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->stop = true;
  }
  shared_->wake.notify_all();
  for (std::thread& t : shared_->workers) t.join();
}

void WorkerPool::For(size_t n, FunctionRef<void(size_t)> body, size_t min_parallel) {
  ForRanges(
      n,
      [body](unsigned, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) body(i);
      },
      min_parallel);
}

unsigned WorkerPool::ForRanges(size_t n, FunctionRef<void(unsigned, size_t, size_t)> body,
                               size_t min_parallel) {
  if (!shared_ || !parallel_ || n < min_parallel) {
    body(0, 0, n);
    return 1;
  }
  Shared& s = *shared_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.n = n;
    s.body = &body;
    for (auto& e : s.errors) e = nullptr;
    s.done.store(0, std::memory_order_relaxed);
    s.next.store(0, std::memory_order_release);
    s.generation.fetch_add(1, std::memory_order_release);
  }
  s.wake.notify_all();
  s.Claim();
  // only chunks a worker is running remain
  while (s.done.load(std::memory_order_acquire) != threads_) std::this_thread::yield();
  for (const auto& e : s.errors) {
    if (e) std::rethrow_exception(e);
  }
  return threads_;
}

namespace {
double WallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void ParallelChooser::Begin() {
  if (pool_->threads() <= 1) return;
  if (call_ == kEpoch) call_ = 0;
  if (call_ == 0) serial_s_ = parallel_s_ = 0.0;
  // the probes: blocks of kProbeBlock calls, one thread and the pool in turn (so both see the
  // same phases of the work: round starts, rebuilds), kProbe calls each; then the faster, with a
  // margin for the pool (its cores are the machine's to share: frames, other jobs)
  if (call_ < 2 * kProbe) {
    parallel_now_ = (call_ / kProbeBlock) % 2 == 1;
  } else {
    if (call_ == 2 * kProbe) choice_ = parallel_s_ < 0.9 * serial_s_;
    parallel_now_ = choice_;
  }
  pool_->set_parallel(parallel_now_);
  began_s_ = WallSeconds();
}

void ParallelChooser::End() {
  if (pool_->threads() <= 1) return;
  const double took_s = WallSeconds() - began_s_;
  if (call_ < 2 * kProbe) (parallel_now_ ? parallel_s_ : serial_s_) += took_s;
  ++call_;
}

}  // namespace swarm3d::engine
