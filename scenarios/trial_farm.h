// A batch's trials spread over the ranks of an MPI job. Rank 0 tells every rank which batch runs
// (scenario file, --set overrides, variants, trials), then hands the trials out one at a time as
// ranks ask for them (trials differ a lot in length), runs some itself on its own threads, and
// collects every record. A trial's record depends only on its index, never on the rank that ran
// it, so the outputs are byte-identical to one process with --jobs 1.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenarios/batch.h"

namespace swarm3d::scenarios {

struct TrialFarm {
  std::string path;               ///< the scenario file, read by every rank
  std::vector<std::string> sets;  ///< --set overrides of every variant
  std::vector<Variant> variants;
  uint64_t trials = 1;
  unsigned jobs = 1;         ///< trials at a time on each rank
  std::vector<size_t> work;  ///< the jobs to run (variant-major: variant · trials + trial)
  /// Once true, no more trials are handed out, and rank 0 waits a few seconds for those running.
  const std::atomic<bool>* interrupt = nullptr;
  std::function<TrialRecord(size_t job)> run_local;               ///< on rank 0's own threads
  std::function<void(size_t job, TrialRecord&& record)> collect;  ///< on the calling thread
  std::function<void(size_t done, size_t total, double elapsed_s)> progress;  ///< ~10 times/s
  std::function<std::string(size_t job)> describe;  ///< "trial T (seed S)", for what was cut off
};

/// Rank 0: runs farm.work over every rank. Returns the trials still running when it stopped
/// early (after an interrupt), each as describe(job) + " on rank R"; empty when all came back.
std::vector<std::string> FarmTrials(const TrialFarm& farm);

/// Ranks above 0: run the trials rank 0 hands out, batch after batch, until rank 0 ends the job;
/// returns rank 0's exit status.
int ServeTrials();

/// Rank 0, as it exits: every other rank stops serving and exits with `status`.
void ReleaseRanks(int status);

}  // namespace swarm3d::scenarios
