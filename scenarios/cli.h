// Small argument helpers shared by the `swarm3d` subcommands: a flag/value reader, --set parsing,
// --format, and numbers parsed with clear errors. Every helper throws UsageError (exit status 2).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarm3d::scenarios {

/// A command-line mistake; what() is one line, printed as "swarm3d: <what>".
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Output format of listing commands.
enum class Format { kTable, kJson };

/// Reads a subcommand's arguments in order: flags, `--key value` / `--key=value`, positionals.
class ArgReader {
 public:
  /// The arguments after the subcommand's name.
  ArgReader(int argc, char** argv);

  /// True when every argument has been consumed.
  bool Done() const { return next_ >= args_.size(); }
  /// The next argument, unconsumed (Done() must be false).
  std::string_view Peek() const { return args_[next_]; }
  /// Consumes `name` when it is the next argument.
  bool Flag(std::string_view name);
  /// Consumes `name VALUE` or `name=VALUE` when next; throws when the value is missing.
  bool Value(std::string_view name, std::string& value);
  /// Consumes the next argument as a positional; throws UsageError when it looks like an option.
  std::string Positional();

 private:
  std::vector<std::string> args_;
  size_t next_ = 0;
};

/// A `--set key.path=value` override: the dotted key and the value text (a YAML scalar or list).
struct SetOverride {
  std::string key;
  std::string value;
};

/// Parses `key.path=value`; throws UsageError when there is no '=' or the key is malformed.
SetOverride ParseSet(std::string_view text);
/// Parses "table" or "json".
Format ParseFormat(std::string_view text);
/// A whole non-negative integer, e.g. a seed or a count; `what` names it in the error.
uint64_t ParseUint(std::string_view text, std::string_view what);
/// A whole finite number; `what` names it in the error.
double ParseNumber(std::string_view text, std::string_view what);
/// The most trials one command runs (over all its variants).
constexpr uint64_t kMaxTrials = 1000000;
/// --trials N: a whole number in [1, kMaxTrials].
uint64_t ParseTrials(std::string_view text);
/// --jobs J: worker threads, 1..256.
unsigned ParseJobs(std::string_view text);
/// The default --jobs: the machine's hardware threads (at least 1).
unsigned DefaultJobs();
/// --threads N: threads a trial's per-vehicle tick stages run on, in 1..1024.
unsigned ParseThreads(std::string_view text);
/// A progress line of a pool of runs on stderr, e.g. "batch: 12/50 trials  30.1 s elapsed  ETA
/// 95 s": rewritten in place about twice a second on a terminal, every 10 s into a log.
void PrintPoolProgress(std::string_view command, std::string_view unit, size_t done, size_t total,
                       double elapsed_s);
/// "WxH" with both sides in [16, 8192] pixels.
void ParseSize(std::string_view text, int& width, int& height);

}  // namespace swarm3d::scenarios
