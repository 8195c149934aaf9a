#include "scenarios/work_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace swarm3d::scenarios {

void RunJobs(size_t total, unsigned jobs, const std::function<void(size_t)>& job,
             const std::function<void(size_t, size_t, double)>& progress) {
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  auto worker = [&] {
    for (size_t i = next++; i < total; i = next++) {
      job(i);
      ++done;
    }
  };
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const unsigned threads =
      static_cast<unsigned>(std::max<size_t>(1, std::min<size_t>(jobs, total)));
  std::vector<std::thread> pool;
  for (unsigned j = 0; j < threads; ++j) pool.emplace_back(worker);
  // the calling thread only reports while the pool works
  while (progress && done.load() < total) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (done.load() < total) progress(done.load(), total, elapsed());
  }
  for (auto& t : pool) t.join();
  if (progress) progress(total, total, elapsed());
}

}  // namespace swarm3d::scenarios
