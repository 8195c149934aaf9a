#include "scenarios/stats.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "engine/rng.h"

namespace swarm3d::scenarios {
namespace {

TEST(StatsTest, SmallSampleByHand) {
  const std::vector<double> xs = {4.0, 1.0, 3.0, 2.0};
  const Stats s = Summarize(xs);
  EXPECT_EQ(s.n, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_NEAR(s.sd, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
  // t(0.975, 3) = 3.182446305
  EXPECT_NEAR(s.ci95_high - s.mean, 3.182446305 * s.sd / 2.0, 1e-8);
}

TEST(StatsTest, StudentQuantilesMatchTables) {
  EXPECT_NEAR(StudentTQuantile(0.975, 1), 12.7062047, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 10), 2.2281389, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.975, 49), 2.0095752, 1e-6);
  EXPECT_NEAR(StudentTQuantile(0.5, 7), 0.0, 1e-9);
  EXPECT_NEAR(StudentTQuantile(0.025, 10), -2.2281389, 1e-6);
}

TEST(StatsTest, SkipsNonFiniteAndHandlesTinySamples) {
  const std::vector<double> xs = {std::numeric_limits<double>::quiet_NaN(), 7.0,
                                  std::numeric_limits<double>::infinity()};
  const Stats s = Summarize(xs);
  EXPECT_EQ(s.n, 1u);
  EXPECT_DOUBLE_EQ(s.mean, 7.0);
  EXPECT_DOUBLE_EQ(s.sd, 0.0);
  EXPECT_DOUBLE_EQ(s.ci95_low, 7.0);
  EXPECT_EQ(Summarize(std::vector<double>{}).n, 0u);
}

// the 95 % interval of a known normal distribution covers its mean about 95 % of the time
TEST(StatsTest, ConfidenceIntervalCoverageOnKnownDistribution) {
  engine::Rng rng(42);
  int covered = 0;
  constexpr int kExperiments = 2000;
  for (int e = 0; e < kExperiments; ++e) {
    std::vector<double> xs(12);
    for (double& x : xs) x = rng.Normal(10.0, 3.0);
    const Stats s = Summarize(xs);
    if (s.ci95_low <= 10.0 && 10.0 <= s.ci95_high) ++covered;
  }
  // binomial(2000, 0.95): sd ≈ 9.7 successes; ±5 sd
  EXPECT_NEAR(covered, 0.95 * kExperiments, 50);
}

TEST(StatsTest, OrderDoesNotChangeResults) {
  std::vector<double> xs = {0.1, 0.2, 0.3, 1e10, -1e10, 0.7};
  const Stats a = Summarize(xs);
  std::vector<double> ys(xs.rbegin(), xs.rend());
  const Stats b = Summarize(ys);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.sd, b.sd);
}

}  // namespace
}  // namespace swarm3d::scenarios
