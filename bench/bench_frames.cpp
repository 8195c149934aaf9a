// What frames cost a run: the coverage demo (or any scenario) run with and without --frames,
// alternately, the median wall and CPU time of each and their ratio (issue target: frames at
// most 1.5× the run). CPU time is the process's, all threads (llvmpipe's included), so it shows
// the work when a busy machine distorts the wall time. Prints a table; run from the source tree:
//   build/release/bench/bench_frames [scenario.yaml] [pairs] [threads with frames]
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "scenarios/loader.h"
#include "scenarios/runner.h"

namespace {

double CpuSeconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

namespace sc = swarm3d::scenarios;

int Bench(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1]
               : std::string(SWARM3D_SCENARIO_DIR) + "/coverage_truncated_octahedron.yaml";
  const int pairs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  const unsigned frame_threads =
      argc > 3 ? static_cast<unsigned>(std::max(1, std::atoi(argv[3]))) : 0;
  const auto frames_dir = std::filesystem::temp_directory_path() / "swarm3d_bench_frames";
  sc::Warnings warnings;
  std::vector<double> wall[2], cpu[2];
  int frames = 0;
  for (int pair = 0; pair < pairs; ++pair) {
    for (int with = 0; with < 2; ++with) {
      const sc::Scenario scenario = sc::LoadScenarioFile(
          path, {with ? "render.enabled=true" : "render.enabled=false"}, &warnings);
      sc::RunOptions options;
      options.frames_dir = frames_dir.string();
      options.threads = with && frame_threads > 0
                            ? frame_threads
                            : sc::DefaultRunThreads(with);  // as `swarm3d run`
      const double cpu0 = CpuSeconds();
      const auto start = std::chrono::steady_clock::now();
      const sc::RunResult result = sc::RunScenario(scenario, options);
      wall[with].push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      cpu[with].push_back(CpuSeconds() - cpu0);
      if (with) frames = result.frames_written;
    }
  }
  std::filesystem::remove_all(frames_dir);
  std::printf("scenario: %s, median of %d pairs, %d frames of %s\n", path.c_str(), pairs, frames,
              "the scenario's render.size");
  std::printf("%-16s %10s %10s\n", "", "wall s", "cpu s");
  std::printf("%-16s %10.2f %10.2f\n", "without frames", Median(wall[0]), Median(cpu[0]));
  std::printf("%-16s %10.2f %10.2f\n", "with frames", Median(wall[1]), Median(cpu[1]));
  std::printf("%-16s %10.2f %10.2f   (target: wall <= 1.5)\n", "ratio",
              Median(wall[1]) / Median(wall[0]), Median(cpu[1]) / Median(cpu[0]));
  std::printf("%-16s %10.1f %10.1f   ms per frame\n", "frame cost",
              1000.0 * (Median(wall[1]) - Median(wall[0])) / std::max(frames, 1),
              1000.0 * (Median(cpu[1]) - Median(cpu[0])) / std::max(frames, 1));
  return 0;
}

int main(int argc, char** argv) {
  try {
    return Bench(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_frames: %s\n", e.what());
    return 1;
  }
}
