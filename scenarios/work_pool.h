// Runs independent jobs on a pool of threads. Each job writes only its own result slot, so what
// the jobs produce never depends on the number of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace swarm3d::scenarios {

/// Calls job(i) for every i in [0, total), on min(jobs, total) threads, in rising i as threads
/// free up. While they work the calling thread calls progress(done, total, elapsed_s) about ten
/// times a second, and once more when all are done (progress may be empty).
void RunJobs(size_t total, unsigned jobs, const std::function<void(size_t)>& job,
             const std::function<void(size_t done, size_t total, double elapsed_s)>& progress);

}  // namespace swarm3d::scenarios
