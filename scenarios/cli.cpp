#include "scenarios/cli.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <thread>

#include "scenarios/ranks.h"

namespace swarm3d::scenarios {

ArgReader::ArgReader(int argc, char** argv) : args_(argv, argv + argc) {}

bool ArgReader::Flag(std::string_view name) {
  if (Done() || args_[next_] != name) return false;
  ++next_;
  return true;
}

bool ArgReader::Value(std::string_view name, std::string& value) {
  if (Done()) return false;
  const std::string& arg = args_[next_];
  // --key=value
  if (arg.size() > name.size() && arg.compare(0, name.size(), name) == 0 &&
      arg[name.size()] == '=') {
    value = arg.substr(name.size() + 1);
    ++next_;
    return true;
  }
  if (arg != name) return false;
  // --key value
  if (next_ + 1 >= args_.size()) throw UsageError(std::string(name) + " needs a value");
  value = args_[next_ + 1];
  next_ += 2;
  return true;
}

std::string ArgReader::Positional() {
  const std::string& arg = args_[next_];
  if (arg.size() > 1 && arg[0] == '-') throw UsageError("unknown option " + arg);
  ++next_;
  return arg;
}

SetOverride ParseSet(std::string_view text) {
  const size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw UsageError("--set " + std::string(text) + ": expected key.path=value");
  }
  SetOverride set{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  // a key is dot-separated words of letters, digits and underscores
  bool segment_empty = true;
  for (char c : set.key) {
    if (c == '.') {
      if (segment_empty) break;
      segment_empty = true;
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      segment_empty = false;
    } else {
      segment_empty = true;
      break;
    }
  }
  if (segment_empty) {
    throw UsageError("--set " + std::string(text) + ": malformed key '" + set.key +
                     "' (expected words joined by dots, e.g. comms.range)");
  }
  return set;
}

Format ParseFormat(std::string_view text) {
  if (text == "table") return Format::kTable;
  if (text == "json") return Format::kJson;
  throw UsageError("--format: expected table or json (got " + std::string(text) + ")");
}

uint64_t ParseUint(std::string_view text, std::string_view what) {
  uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
    throw UsageError(std::string(what) + ": expected a whole number >= 0 (got " +
                     std::string(text) + ")");
  }
  return value;
}

double ParseNumber(std::string_view text, std::string_view what) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value)) {
    throw UsageError(std::string(what) + ": expected a number (got " + std::string(text) + ")");
  }
  return value;
}

void ParseSize(std::string_view text, int& width, int& height) {
  const size_t x = text.find('x');
  const auto bad = [&] {
    return UsageError("--size: expected WxH with each side in [16, 8192] (got " +
                      std::string(text) + ")");
  };
  if (x == std::string_view::npos) throw bad();
  uint64_t w = 0, h = 0;
  try {
    w = ParseUint(text.substr(0, x), "--size");
    h = ParseUint(text.substr(x + 1), "--size");
  } catch (const UsageError&) {
    throw bad();
  }
  if (w < 16 || w > 8192 || h < 16 || h > 8192) throw bad();
  width = static_cast<int>(w);
  height = static_cast<int>(h);
}

uint64_t ParseTrials(std::string_view text) {
  const uint64_t trials = ParseUint(text, "--trials");
  if (trials == 0) throw UsageError("--trials: must be at least 1");
  // each trial keeps its summary in memory; a million is days of runs already
  if (trials > kMaxTrials) {
    throw UsageError("--trials: at most " + std::to_string(kMaxTrials) + " (got " +
                     std::string(text) + ")");
  }
  return trials;
}

unsigned ParseJobs(std::string_view text) {
  const uint64_t jobs = ParseUint(text, "--jobs");
  if (jobs == 0 || jobs > 256) {
    throw UsageError("--jobs: must be in 1..256 (got " + std::string(text) + ")");
  }
  return static_cast<unsigned>(jobs);
}

unsigned ParseThreads(std::string_view text) {
  const uint64_t threads = ParseUint(text, "--threads");
  if (threads == 0 || threads > 1024) {
    throw UsageError("--threads: must be in 1..1024 (got " + std::string(text) + ")");
  }
  return static_cast<unsigned>(threads);
}

unsigned DefaultJobs() {
  // the machine's cores, shared among the ranks of an MPI job that run on it
  const unsigned ranks_here = static_cast<unsigned>(std::max(1, LocalRankCount()));
  return std::max(1u, std::thread::hardware_concurrency() / ranks_here);
}

void PrintPoolProgress(std::string_view command, std::string_view unit, size_t done, size_t total,
                       double elapsed_s) {
  static const bool tty = isatty(fileno(stderr)) != 0;
  static double last_s = -1e9;
  const double every_s = tty ? 0.5 : 10.0;
  if (done < total && elapsed_s - last_s < every_s) return;
  last_s = elapsed_s;
  const double eta = done > 0 ? elapsed_s * static_cast<double>(total - done) / done : 0.0;
  std::fprintf(stderr, "%s%.*s: %zu/%zu %.*s  %.1f s elapsed  ETA %.0f s   %s", tty ? "\r" : "",
               static_cast<int>(command.size()), command.data(), done, total,
               static_cast<int>(unit.size()), unit.data(), elapsed_s, eta,
               tty && done < total ? "" : "\n");
  std::fflush(stderr);
}

}  // namespace swarm3d::scenarios
