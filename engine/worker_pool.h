// A fixed set of worker threads that runs the index range of a loop in parallel chunks: what
// the World uses for the per-vehicle stages of a tick whose results do not depend on the order
// they are computed in (each index writes only its own slots), so any thread count gives the
// same bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <type_traits>
#include <utility>

namespace swarm3d::engine {

/// A non-owning reference to a callable: two pointers, no allocation, whatever the callable
/// captures (a std::function would allocate for a lambda of more than two captured words, on
/// every call of a tick's stages). The callable must outlive every call through the reference;
/// WorkerPool's calls return before their argument's full expression ends.
template <typename Signature>
class FunctionRef;
template <typename R, typename... Args>
class FunctionRef<R(Args...)> {
 public:
  template <typename F, typename = std::enable_if_t<!std::is_same_v<std::decay_t<F>, FunctionRef> &&
                                                    std::is_invocable_r_v<R, F&, Args...>>>
  FunctionRef(F&& f)  // NOLINT: implicit, as a std::function parameter takes a lambda
      : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
        call_([](void* object, Args... args) -> R {
          return (*static_cast<std::remove_reference_t<F>*>(object))(std::forward<Args>(args)...);
        }) {}
  R operator()(Args... args) const { return call_(object_, std::forward<Args>(args)...); }

 private:
  void* object_;
  R (*call_)(void*, Args...);
};

/// The fewest iterations of a cheap loop (tens to hundreds of ns an index, the World's
/// per-vehicle stages) worth splitting: below it a second thread's wake-up costs more than it
/// saves (bench_engine, N = 100).
inline constexpr size_t kMinParallelCheap = 512;

class WorkerPool {
 public:
  /// threads ≤ 1: no worker threads, For runs on the calling thread.
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Threads that run a For, the calling one included.
  unsigned threads() const { return threads_; }

  /// false: every For and ForRanges runs on the calling thread (as one chunk) until set true
  /// again; the workers sleep. What a loop computes never depends on it (see ParallelChooser).
  void set_parallel(bool parallel) { parallel_ = parallel; }
  bool parallel() const { return parallel_ && threads_ > 1; }

  /// Calls body(i) for every i in [0, n), one contiguous chunk per thread (claimed by whichever
  /// thread is free first, the calling one included); returns when all are done. Loops shorter than
  /// min_parallel run on the calling thread. If bodies throw, rethrows the exception of the lowest
  /// chunk that threw.
  void For(size_t n, FunctionRef<void(size_t)> body, size_t min_parallel = 32);

  /// Splits [0, n) into contiguous ranges in index order, one per thread (a single range, chunk
  /// 0, for loops shorter than min_parallel), and calls body(chunk, begin, end) for each in
  /// parallel; chunk < threads(). What a stage uses that appends to per-chunk buffers and joins
  /// them in chunk order, so the result is the one-thread result for any thread count.
  /// Returns the number of ranges (chunks 0 … that − 1).
  unsigned ForRanges(size_t n, FunctionRef<void(unsigned, size_t, size_t)> body,
                     size_t min_parallel = 32);

 private:
  struct Shared;
  unsigned threads_;
  bool parallel_ = true;
  std::unique_ptr<Shared> shared_;
};

/// Whether a repeated piece of work (the World's tick) runs faster with the pool's workers or on
/// the calling thread alone, from its measured wall time: at the start of every epoch it runs a
/// few calls each way, in turns, and keeps the faster until the next. On two cores that share no
/// cache, a small swarm's tick was 40 % slower on two threads than on one (its agents' state
/// crossed between the cores every tick for a few microseconds of work each), while a large one's
/// is faster. The choice decides only which thread runs which chunk, never what is computed, so the
/// results are the same bits either way; only the speed depends on the machine's timing.
class ParallelChooser {
 public:
  /// Calls in an epoch; calls timed each way at its start, in blocks of kProbeBlock.
  static constexpr uint32_t kEpoch = 4000;
  static constexpr uint32_t kProbe = 40;
  static constexpr uint32_t kProbeBlock = 8;

  explicit ParallelChooser(WorkerPool& pool) : pool_(&pool) {}
  /// Before the work: sets the pool parallel or not for it.
  void Begin();
  /// After the work: counts its wall time toward the probe it belonged to.
  void End();
  /// Whether the pool was parallel for the last call.
  bool parallel() const { return parallel_now_; }

 private:
  WorkerPool* pool_;
  uint32_t call_ = 0;  // within the epoch
  bool parallel_now_ = false;
  bool choice_ = false;  // after the probes: parallel or not
  double began_s_ = 0.0;
  double serial_s_ = 0.0, parallel_s_ = 0.0;  // the probes' total wall times
};

}  // namespace swarm3d::engine
