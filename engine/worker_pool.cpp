#include "engine/worker_pool.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace swarm3d::engine {

/// The job the workers share: published by bumping `generation`, finished when `pending` is 0.
/// Between two ticks a worker spins briefly before it sleeps, since the next job usually comes
/// within a fraction of a millisecond and a wake-up from sleep costs tens of microseconds.
struct WorkerPool::Shared {
  std::mutex mutex;
  std::condition_variable wake;
  std::atomic<uint64_t> generation{0};
  std::atomic<unsigned> pending{0};
  bool stop = false;
  size_t n = 0;
  const std::function<void(unsigned, size_t, size_t)>* body = nullptr;
  std::vector<std::exception_ptr> errors;  ///< per chunk
  std::vector<std::thread> workers;

  void RunChunk(unsigned chunk, unsigned chunks) {
    const size_t begin = n * chunk / chunks, end = n * (chunk + 1) / chunks;
    try {
      (*body)(chunk, begin, end);
    } catch (...) {
      errors[chunk] = std::current_exception();
    }
  }

  void Work(unsigned chunk, unsigned chunks) {
    uint64_t seen = 0;
    while (true) {
      // spin for a while, then sleep until the next job or the stop
      const auto spin_until = std::chrono::steady_clock::now() + std::chrono::microseconds(200);
      while (generation.load(std::memory_order_acquire) == seen &&
             std::chrono::steady_clock::now() < spin_until) {
        std::this_thread::yield();
      }
      if (generation.load(std::memory_order_acquire) == seen) {
        std::unique_lock<std::mutex> lock(mutex);
        wake.wait(lock, [&] { return stop || generation.load(std::memory_order_acquire) != seen; });
        if (stop) return;
      }
      seen = generation.load(std::memory_order_acquire);
      RunChunk(chunk, chunks);
      pending.fetch_sub(1, std::memory_order_acq_rel);
    }
  }
};

WorkerPool::WorkerPool(unsigned threads) : threads_(threads < 1 ? 1 : threads) {
  if (threads_ == 1) return;
  shared_ = std::make_unique<Shared>();
  shared_->errors.resize(threads_);
  for (unsigned t = 1; t < threads_; ++t) {
    shared_->workers.emplace_back([s = shared_.get(), t, n = threads_] { s->Work(t, n); });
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

void WorkerPool::For(size_t n, const std::function<void(size_t)>& body, size_t min_parallel) {
  ForRanges(
      n,
      [&body](unsigned, size_t begin, size_t end) {
        for (size_t i = begin; i < end; ++i) body(i);
      },
      min_parallel);
}

unsigned WorkerPool::ForRanges(size_t n, const std::function<void(unsigned, size_t, size_t)>& body,
                               size_t min_parallel) {
  if (!shared_ || n < min_parallel) {
    body(0, 0, n);
    return 1;
  }
  Shared& s = *shared_;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.n = n;
    s.body = &body;
    for (auto& e : s.errors) e = nullptr;
    s.pending.store(threads_ - 1, std::memory_order_relaxed);
    s.generation.fetch_add(1, std::memory_order_release);
  }
  s.wake.notify_all();
  s.RunChunk(0, threads_);
  while (s.pending.load(std::memory_order_acquire) != 0) std::this_thread::yield();
  for (const auto& e : s.errors) {
    if (e) std::rethrow_exception(e);
  }
  return threads_;
}

}  // namespace swarm3d::engine
