// Trials per second of `swarm3d batch` on the coverage scenario with 1 and 2 worker threads
// (target: 2 jobs at least 1.8× one job on 2 cores). Prints a table; run from the source tree:
//   build/release/bench/bench_batch [scenario.yaml] [trials]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scenarios/batch.h"

int main(int argc, char** argv) {
  using swarm3d::scenarios::BatchSpec;
  const std::string path =
      argc > 1 ? argv[1] : std::string(SWARM3D_SCENARIO_DIR) + "/coverage_truncated_octahedron.yaml";
  const int trials = argc > 2 ? std::atoi(argv[2]) : 8;
  std::printf("scenario: %s, %d trials per measurement\n", path.c_str(), trials);
  std::printf("%6s %12s %14s %10s\n", "jobs", "wall s", "trials / s", "speed-up");
  double base = 0.0;
  for (unsigned jobs : {1u, 2u}) {
    BatchSpec spec;
    spec.path = path;
    spec.variants = {swarm3d::scenarios::Variant{}};
    spec.trials = static_cast<uint64_t>(trials);
    spec.jobs = jobs;
    const auto start = std::chrono::steady_clock::now();
    const auto result = swarm3d::scenarios::RunBatch(spec);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const auto& t : result.trials) {
      if (!t.ok) std::fprintf(stderr, "trial %llu failed: %s\n", (unsigned long long)t.trial, t.error.c_str());
    }
    const double rate = trials / wall;
    if (jobs == 1) base = rate;
    std::printf("%6u %12.2f %14.3f %9.2fx\n", jobs, wall, rate, rate / base);
  }
  return 0;
}
