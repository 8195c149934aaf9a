#include "scenarios/trial_farm.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <utility>

#include "scenarios/interrupt.h"
#include "scenarios/ranks.h"
#include "scenarios/trial_codec.h"

namespace swarm3d::scenarios {
namespace {

// message tags: rank 0 → others: kBegin (a batch), kJob (a trial index, or kNoJob), kQuit;
// others → rank 0: kAsk (the rank's slot count, the record of the trial it finished if any)
enum Tag : int { kBegin = 1, kAsk = 2, kJob = 3, kQuit = 4 };
constexpr uint64_t kNoJob = UINT64_MAX;
// how long a thread that talks to the other ranks waits between looks at its queues
constexpr auto kPoll = std::chrono::milliseconds(1);
// after an interrupt, rank 0 waits this long for the trials running elsewhere to come back (they
// got the signal too and stop at their next tick); mpirun's SIGKILL follows its SIGTERM soon
constexpr double kStopGrace_s = 0.5;
constexpr double kProgressEvery_s = 0.1;

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// finished records, from the threads that run trials to the thread that talks to the other ranks
class Outbox {
 public:
  void Put(size_t job, TrialRecord&& record) {
    {
      const std::lock_guard lock(mutex_);
      items_.emplace_back(job, std::move(record));
    }
    ready_.notify_one();
  }
  /// Everything put so far, waiting up to `wait` for the first.
  std::deque<std::pair<size_t, TrialRecord>> TakeAll(std::chrono::milliseconds wait) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, wait, [&] { return !items_.empty(); });
    std::deque<std::pair<size_t, TrialRecord>> taken;
    taken.swap(items_);
    return taken;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::pair<size_t, TrialRecord>> items_;
};

std::string BeginMessage(const TrialFarm& farm) {
  ByteWriter w;
  w.U64(farm.jobs);
  w.Text(farm.path);
  w.U64(farm.sets.size());
  for (const std::string& s : farm.sets) w.Text(s);
  w.U64(farm.variants.size());
  for (const Variant& v : farm.variants) {
    w.Text(v.label);
    w.U64(v.sets.size());
    for (const std::string& s : v.sets) w.Text(s);
  }
  w.U64(farm.trials);
  return w.Take();
}

std::string AskMessage(uint64_t slots, const std::pair<size_t, TrialRecord>* finished) {
  ByteWriter w;
  w.U64(slots);
  w.Byte(finished != nullptr ? 1 : 0);
  if (finished != nullptr) {
    w.U64(finished->first);
    w.Text(EncodeTrial(finished->second));
  }
  return w.Take();
}

std::string U64Message(uint64_t v) {
  ByteWriter w;
  w.U64(v);
  return w.Take();
}

// a rank above 0 runs one batch: `jobs` threads take the trials rank 0 hands out
void ServeBatch(const std::vector<Scenario>& scenarios, uint64_t trials, unsigned jobs,
                const std::atomic<bool>& interrupt) {
  const RunOptions options = BatchRunOptions(&interrupt);
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<size_t> todo;
  bool quit = false;
  Outbox outbox;
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t) {
    threads.emplace_back([&] {
      for (;;) {
        std::unique_lock lock(mutex);
        wake.wait(lock, [&] { return quit || !todo.empty(); });
        if (todo.empty()) return;
        const size_t job = todo.front();
        todo.pop_front();
        lock.unlock();
        outbox.Put(job, RunBatchTrial(scenarios, trials, job, options, {}));
      }
    });
  }
  // one ask per thread; each finished trial asks again; a kNoJob answer retires a thread's slot
  for (unsigned t = 0; t < jobs; ++t) SendBytes(0, kAsk, AskMessage(jobs, nullptr));
  unsigned retired = 0;
  while (retired < jobs) {
    for (const auto& finished : outbox.TakeAll(kPoll))
      SendBytes(0, kAsk, AskMessage(jobs, &finished));
    std::string bytes;
    int from = 0, tag = 0;
    while (PollBytes(0, kJob, bytes, from, tag)) {
      const uint64_t job = ByteReader(bytes).U64();
      if (job == kNoJob) {
        ++retired;
        continue;
      }
      {
        const std::lock_guard lock(mutex);
        todo.push_back(static_cast<size_t>(job));
      }
      wake.notify_one();
    }
  }
  {
    const std::lock_guard lock(mutex);
    quit = true;
  }
  wake.notify_all();
  for (auto& t : threads) t.join();
}

}  // namespace

std::vector<std::string> FarmTrials(const TrialFarm& farm) {
  const int ranks = RankCount();
  const std::string begin = BeginMessage(farm);
  for (int r = 1; r < ranks; ++r) SendBytes(r, kBegin, begin);

  const auto stopped = [&] {
    return farm.interrupt != nullptr && farm.interrupt->load(std::memory_order_relaxed);
  };
  // the next trial to hand out, to rank 0's own threads or to another rank
  std::mutex hand_out;
  size_t cursor = 0;
  std::map<size_t, int> running;  // job → rank
  const auto next = [&](int rank) -> uint64_t {
    const std::lock_guard lock(hand_out);
    if (stopped() || cursor == farm.work.size()) return kNoJob;
    const size_t job = farm.work[cursor++];
    running[job] = rank;
    return job;
  };

  Outbox outbox;
  std::atomic<unsigned> local_done{0};
  const unsigned jobs = std::max(1u, farm.jobs);
  std::vector<std::thread> threads;
  for (unsigned t = 0; t < jobs; ++t) {
    threads.emplace_back([&] {
      for (uint64_t job = next(0); job != kNoJob; job = next(0))
        outbox.Put(job, farm.run_local(job));
      ++local_done;
    });
  }

  // the other ranks' slots: how many each has (known from its first ask) and how many are retired
  std::vector<uint64_t> slots(ranks, 0), retired(ranks, 0);
  std::vector<bool> heard(ranks, false);
  size_t collected = 0;
  const auto take = [&](size_t job, TrialRecord&& record) {
    if (record.done) {  // a trial cut short by the interrupt still counts as running
      const std::lock_guard lock(hand_out);
      running.erase(job);
    }
    farm.collect(job, std::move(record));
    ++collected;
  };
  const Clock::time_point start = Clock::now();
  Clock::time_point last_progress = start;
  std::optional<Clock::time_point> stop_seen;
  for (;;) {
    for (auto& [job, record] : outbox.TakeAll(kPoll)) take(job, std::move(record));
    std::string bytes;
    int from = 0, tag = 0;
    while (PollBytes(-1, kAsk, bytes, from, tag)) {
      ByteReader r(bytes);
      heard[from] = true;
      slots[from] = r.U64();
      if (r.Byte() != 0) {
        const size_t job = r.U64();
        take(job, DecodeTrial(r.Text()));
      }
      if (slots[from] == 0) continue;  // a rank that cannot run this batch asks for nothing
      const uint64_t job = next(from);
      if (job == kNoJob) ++retired[from];
      SendBytes(from, kJob, U64Message(job));
    }
    if (farm.progress && Since(last_progress) >= kProgressEvery_s) {
      last_progress = Clock::now();
      farm.progress(collected, farm.work.size(), Since(start));
    }
    bool others_done = true;
    for (int r = 1; r < ranks; ++r) others_done = others_done && heard[r] && retired[r] == slots[r];
    if (others_done && local_done.load() == jobs && (collected == farm.work.size() || stopped()))
      break;
    if (stopped()) {
      if (!stop_seen) stop_seen = Clock::now();
      if (Since(*stop_seen) > kStopGrace_s) break;
    }
  }
  for (auto& t : threads) t.join();
  for (auto& [job, record] : outbox.TakeAll(std::chrono::milliseconds(0)))
    take(job, std::move(record));
  if (farm.progress) farm.progress(collected, farm.work.size(), Since(start));

  std::vector<std::string> unfinished;
  for (const auto& [job, rank] : running) {
    unfinished.push_back((farm.describe ? farm.describe(job) : "job " + std::to_string(job)) +
                         " on rank " + std::to_string(rank));
  }
  return unfinished;
}

int ServeTrials() {
  const InterruptGuard interrupts;
  for (;;) {
    std::string bytes;
    int from = 0, tag = 0;
    if (!PollBytes(0, -1, bytes, from, tag)) {
      std::this_thread::sleep_for(2 * kPoll);
      continue;
    }
    ByteReader r(bytes);
    if (tag == kQuit) return static_cast<int>(r.U64());
    if (tag != kBegin) continue;
    const auto jobs = static_cast<unsigned>(r.U64());
    const std::string path = r.Text();
    std::vector<std::string> sets(r.U64());
    for (std::string& s : sets) s = r.Text();
    std::vector<Variant> variants(r.U64());
    for (Variant& v : variants) {
      v.label = r.Text();
      v.sets.resize(r.U64());
      for (std::string& s : v.sets) s = r.Text();
    }
    const uint64_t trials = r.U64();
    std::vector<Scenario> scenarios;
    try {
      scenarios = LoadBatchVariants(path, sets, variants);
    } catch (const std::exception& e) {
      // rank 0 loaded it, so this machine sees another file (or none): the others run its share
      std::cerr << "swarm3d (rank " << Rank() << "): runs no trials of this batch: " << e.what()
                << '\n';
      SendBytes(0, kAsk, AskMessage(0, nullptr));
      continue;
    }
    ServeBatch(scenarios, trials, std::max(1u, jobs), interrupts.flag());
  }
}

void ReleaseRanks(int status) {
  for (int r = 1; r < RankCount(); ++r)
    SendBytes(r, kQuit, U64Message(static_cast<uint64_t>(status)));
}

}  // namespace swarm3d::scenarios
