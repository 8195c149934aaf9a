// Structure-aware mutations of scenario files, after the 850 hand-made cases of issue 13:
// deleted, duplicated, swapped and re-indented lines; values swapped for other types, huge,
// negative, NaN and infinite numbers, unicode, control bytes, anchors, aliases and merge keys,
// tags, document markers; truncation and binary bytes; lines spliced from other files; and
// --set overrides of known keys (as "#@set key=value" lines, see fuzz_target.h).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace swarm3d::fuzz {

class Mutator {
 public:
  /// corpus: the seed files' texts; their keys (as dotted paths) feed the --set mutations.
  Mutator(std::vector<std::string> corpus, uint64_t seed);

  /// A fresh input: a corpus file with 1-4 mutations stacked.
  std::string Next();

  const std::vector<std::string>& keys() const { return keys_; }

 private:
  std::string Mutate(std::string text);
  size_t Pick(size_t n) { return std::uniform_int_distribution<size_t>(0, n - 1)(rng_); }
  const std::string& Value();

  std::vector<std::string> corpus_;
  std::vector<std::string> keys_;
  std::mt19937_64 rng_;
};

}  // namespace swarm3d::fuzz
