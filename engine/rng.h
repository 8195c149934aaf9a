// Seeded random streams: xoshiro256** seeded through SplitMix64 from (seed, trial, stream id),
// with its own uniform, normal, unit-sphere and power-law draws so results never depend on the
// standard library's distributions. Header-only so controllers use it without linking the engine.
#pragma once

#include <cmath>
#include <cstdint>

#include "engine/types.h"

namespace swarm3d::engine {

/// Named stream families, so the world's and each agent's randomness never overlap.
enum class StreamKind : uint64_t {
  kAgent = 1,      ///< one per vehicle id: the controller's own randomness
  kPlacement = 2,  ///< initial positions and headings
  kTargets = 3,    ///< target placement and motion
  kComms = 4,      ///< message loss
  kFailures = 5,   ///< random vehicle failures
  kScenario = 6,   ///< scenario-level draws (e.g. random formation configurations)
  kEvaluator = 7,  ///< metric sampling (e.g. covered-volume points)
  kProximity = 8,  ///< proximity-sensor noise
};

/// SplitMix64 step: a good 64-bit mixer used to expand seeds.
constexpr uint64_t SplitMix64(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// xoshiro256** generator with the draws the simulator needs.
class Rng {
 public:
  /// A stream derived from the scenario seed, the trial index, a family and an index within it.
  Rng(uint64_t seed, uint64_t trial, StreamKind kind, uint64_t index) {
    uint64_t sm = seed;
    uint64_t mix = SplitMix64(sm) ^ (trial * 0xD1B54A32D192ED03ull);
    sm = mix;
    mix = SplitMix64(sm) ^ (static_cast<uint64_t>(kind) * 0x8CB92BA72F3D8DD7ull);
    sm = mix;
    mix = SplitMix64(sm) ^ (index * 0xABC98388FB8FAC03ull);
    sm = mix;
    for (auto& s : s_) s = SplitMix64(sm);
  }
  explicit Rng(uint64_t seed = 0) : Rng(seed, 0, StreamKind::kScenario, 0) {}

  /// Next raw 64 bits.
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1), 53 bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1], never zero (safe for logs and negative powers).
  double UniformOpenZero() { return 1.0 - Uniform(); }
  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  /// Uniform integer in [0, n), n > 0, without modulo bias (Lemire).
  uint64_t UniformInt(uint64_t n) {
    __uint128_t m = static_cast<__uint128_t>(Next()) * n;
    uint64_t low = static_cast<uint64_t>(m);
    if (low < n) {
      const uint64_t threshold = (0 - n) % n;
      while (low < threshold) {
        m = static_cast<__uint128_t>(Next()) * n;
        low = static_cast<uint64_t>(m);
      }
    }
    return static_cast<uint64_t>(m >> 64);
  }
  /// True with probability p.
  bool Bernoulli(double p) { return Uniform() < p; }
  /// Standard normal by the Box–Muller transform (both values used).
  double Normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTwoPi = 6.28318530717958647692;
    const double r = std::sqrt(-2.0 * std::log(UniformOpenZero()));
    const double a = kTwoPi * Uniform();
    spare_ = r * std::sin(a);
    has_spare_ = true;
    return r * std::cos(a);
  }
  /// Normal with mean and standard deviation.
  double Normal(double mean, double sd) { return mean + sd * Normal(); }
  /// Direction uniform on the unit sphere (z uniform in [−1, 1], azimuth uniform).
  Vec3 UnitSphere() {
    constexpr double kTwoPi = 6.28318530717958647692;
    const double z = 2.0 * Uniform() - 1.0;
    const double a = kTwoPi * Uniform();
    const double r = std::sqrt(1.0 - z * z);
    return {r * std::cos(a), r * std::sin(a), z};
  }
  /// Point uniform in a box.
  Vec3 InBox(const Box& b) {
    const double x = Uniform(b.min.x, b.max.x);
    const double y = Uniform(b.min.y, b.max.y);
    const double z = Uniform(b.min.z, b.max.z);
    return {x, y, z};
  }
  /// Power law p(l) ∝ l^−α for l ≥ l_min, α > 1, by inverse CDF l = l_min·u^(−1/(α−1)).
  double PowerLaw(double l_min, double alpha) {
    return l_min * std::pow(UniformOpenZero(), -1.0 / (alpha - 1.0));
  }

 private:
  static constexpr uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4] = {};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace swarm3d::engine
