// Summary statistics over seeded trials: mean, standard deviation, median, a 95 % confidence
// interval of the mean (Student t), and the counts behind them.
#pragma once

#include <cstddef>
#include <span>

namespace swarm3d::scenarios {

struct Stats {
  size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;  ///< sample standard deviation (n − 1); 0 when n < 2
  double median = 0.0;
  double min = 0.0;
  double max = 0.0;
  double ci95_low = 0.0;   ///< mean − t₀.₉₇₅(n−1)·sd/√n; equals mean when n < 2
  double ci95_high = 0.0;
};

/// Statistics of the finite values in xs (non-finite values are skipped).
Stats Summarize(std::span<const double> xs);

/// Two-sided Student t quantile: t with P(T ≤ t) = p for df degrees of freedom (df ≥ 1).
double StudentTQuantile(double p, double df);

/// The regularized incomplete beta function I_x(a, b).
double RegularizedIncompleteBeta(double a, double b, double x);

}  // namespace swarm3d::scenarios
