// Trials per second of `swarm3d batch` on the coverage scenario with 1 and 2 worker threads
// (target: 2 jobs at least 1.8× one job on 2 cores), and what one result costs rank 0 of an MPI
// job (decoding the record a rank sent and storing it), with the throughput model that gives for
// 64 ranks. Prints tables; run from the source tree:
//   build/release/bench/bench_batch [scenario.yaml] [trials]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "scenarios/batch.h"
#include "scenarios/trial_codec.h"

int main(int argc, char** argv) {
  using swarm3d::scenarios::BatchSpec;
  const std::string path =
      argc > 1 ? argv[1] : std::string(SWARM3D_SCENARIO_DIR) + "/coverage_truncated_octahedron.yaml";
  const int trials = argc > 2 ? std::atoi(argv[2]) : 8;
  std::printf("scenario: %s, %d trials per measurement\n", path.c_str(), trials);
  std::printf("%6s %12s %14s %10s\n", "jobs", "wall s", "trials / s", "speed-up");
  double base = 0.0;
  double trial_s = 0.0;  // one trial's wall time with one job
  swarm3d::scenarios::TrialRecord sample;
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
    if (jobs == 1) {
      base = rate;
      trial_s = wall / trials;
      sample = result.trials.back();
    }
    std::printf("%6u %12.2f %14.3f %9.2fx\n", jobs, wall, rate, rate / base);
  }

  // rank 0's work per result: decode the bytes a rank sent, store the record in its slot
  const std::string bytes = swarm3d::scenarios::EncodeTrial(sample);
  constexpr int kRepeats = 20000;
  std::vector<swarm3d::scenarios::TrialRecord> slots(64);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kRepeats; ++k) slots[k % 64] = swarm3d::scenarios::DecodeTrial(bytes);
  const double per_result_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / kRepeats;
  std::printf("\nMPI rank 0: a result is %zu bytes and costs %.2f us to take in\n", bytes.size(),
              per_result_s * 1e6);
  // N ranks with one job each deliver N / trial_s results a second; rank 0's main thread is busy
  // that times per_result_s, and saturates at trial_s / per_result_s ranks
  std::printf("%8s %16s %18s\n", "ranks", "results / s", "rank 0 busy");
  for (int ranks : {2, 64, 1024}) {
    const double results_s = ranks / trial_s;
    std::printf("%8d %16.1f %17.4f%%\n", ranks, results_s, 100.0 * results_s * per_result_s);
  }
  // decoding is the part of a result rank 0 pays for on its own; MPI's receive and reply cost a
  // few us more on one machine, tens of us over a network, and every checkpoint rewrites
  // trials.csv with all the trials done
  std::printf("decoding alone would keep up with %.0f ranks (one job each); with MPI's receive and\n"
              "reply at ~50 us over a network, %.0f ranks\n",
              trial_s / per_result_s, trial_s / (per_result_s + 50e-6));
  return 0;
}
