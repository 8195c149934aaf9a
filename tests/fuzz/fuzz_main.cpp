// swarm3d_fuzz: the mutation driver for the loader's fuzz target, for compilers without
// libFuzzer (CI builds it with GCC and its sanitizers; `scripts/test` runs it for 30 s).
//
//   swarm3d_fuzz [--seconds S] [--runs N] [--seed K] [--run-every M] [--hang-seconds H]
//                [--crash-dir DIR] CORPUS_DIR_OR_FILE...
//
// Every input is a mutated corpus file (tests/fuzz/mutator.h) checked by CheckOneInput. An
// input that crashes (a sanitizer report, an abort) or takes longer than H seconds (default 20)
// is written to DIR/crash-<n>.yaml or DIR/hang-<n>.yaml before the process dies; the same seed
// gives the same inputs. Prints what it tried: inputs, refused, loaded, ran, slowest input.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

// the sanitizers' death callback, when built with them (GCC's macro; clang's feature test)
#if defined(__SANITIZE_ADDRESS__)
#define SWARM3D_HAVE_SANITIZER_CALLBACK 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SWARM3D_HAVE_SANITIZER_CALLBACK 1
#endif
#endif
#ifdef SWARM3D_HAVE_SANITIZER_CALLBACK
#include <sanitizer/common_interface_defs.h>
#endif

#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/mutator.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// the input under test, for the death callback and the watchdog
std::mutex g_mutex;
std::string g_input;
std::string g_crash_dir = ".";
std::atomic<int64_t> g_started_ns{0};

void Save(const char* kind) {
  const std::string path = g_crash_dir + "/" + kind + "-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path, std::ios::binary) << g_input;
  std::fprintf(stderr, "swarm3d_fuzz: %s input written to %s\n", kind, path.c_str());
}

extern "C" void OnDeath() { Save("crash"); }

int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
}

std::vector<std::string> ReadCorpus(const std::vector<std::string>& paths) {
  std::vector<std::string> corpus;
  const auto add = [&](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    corpus.push_back(text.str());
  };
  for (const std::string& path : paths) {
    if (fs::is_directory(path)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(path)) {
        if (e.path().extension() == ".yaml") files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());  // the same inputs for the same seed
      for (const auto& f : files) add(f);
    } else {
      add(path);
    }
  }
  return corpus;
}

int Usage() {
  std::fprintf(stderr,
               "usage: swarm3d_fuzz [--seconds S] [--runs N] [--seed K] [--run-every M] "
               "[--hang-seconds H] [--crash-dir DIR] CORPUS...\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  double seconds = 30.0;
  uint64_t runs = 0;  // 0: by time
  uint64_t seed = 1;
  uint64_t run_every = 4;
  double hang_s = 20.0;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const char* v = nullptr;
    if (a == "--seconds" && (v = next())) {
      seconds = std::atof(v);
    } else if (a == "--runs" && (v = next())) {
      runs = std::strtoull(v, nullptr, 10);
    } else if (a == "--seed" && (v = next())) {
      seed = std::strtoull(v, nullptr, 10);
    } else if (a == "--run-every" && (v = next())) {
      run_every = std::max<uint64_t>(1, std::strtoull(v, nullptr, 10));
    } else if (a == "--hang-seconds" && (v = next())) {
      hang_s = std::atof(v);
    } else if (a == "--crash-dir" && (v = next())) {
      g_crash_dir = v;
    } else if (!a.empty() && a[0] != '-') {
      paths.push_back(a);
    } else {
      return Usage();
    }
  }
  const std::vector<std::string> corpus = ReadCorpus(paths);
  if (corpus.empty()) return Usage();
#ifdef SWARM3D_HAVE_SANITIZER_CALLBACK
  __sanitizer_set_death_callback(OnDeath);
#endif
  // Finding() aborts: keep the input when no sanitizer callback does
  std::signal(SIGABRT, [](int) {
    Save("crash");
    std::_Exit(134);
  });
  std::set_terminate([] {
    Save("crash");
    std::abort();
  });

  // the watchdog: an input running longer than hang_s is a hang
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
      const int64_t started = g_started_ns.load();
      if (started != 0 && (NowNs() - started) * 1e-9 > hang_s) {
        std::lock_guard<std::mutex> lock(g_mutex);
        Save("hang");
        std::fprintf(stderr, "swarm3d_fuzz: FINDING: an input ran longer than %g s\n", hang_s);
        std::abort();
      }
    }
  });

  swarm3d::fuzz::Mutator mutator(corpus, seed);
  uint64_t tried = 0, refused = 0, loaded = 0, ran = 0;
  double slowest_s = 0.0;
  const auto start = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  while (runs > 0 ? tried < runs : elapsed() < seconds) {
    {
      std::lock_guard<std::mutex> lock(g_mutex);
      g_input = mutator.Next();
    }
    const int64_t t0 = NowNs();
    g_started_ns.store(t0);
    const auto outcome = swarm3d::fuzz::CheckOneInput(g_input, tried % run_every == 0);
    g_started_ns.store(0);
    slowest_s = std::max(slowest_s, (NowNs() - t0) * 1e-9);
    ++tried;
    if (outcome == swarm3d::fuzz::Outcome::kRefused) ++refused;
    if (outcome != swarm3d::fuzz::Outcome::kRefused) ++loaded;
    if (outcome == swarm3d::fuzz::Outcome::kRan) ++ran;
  }
  done.store(true);
  watchdog.join();
  std::printf("swarm3d_fuzz: %llu inputs in %.1f s (seed %llu, %zu corpus files, %zu keys): "
              "%llu refused with one line, %llu loaded, %llu ran; slowest input %.3f s; "
              "0 crashes, 0 hangs\n",
              static_cast<unsigned long long>(tried), elapsed(),
              static_cast<unsigned long long>(seed), corpus.size(), mutator.keys().size(),
              static_cast<unsigned long long>(refused), static_cast<unsigned long long>(loaded),
              static_cast<unsigned long long>(ran), slowest_s);
  return 0;
}
