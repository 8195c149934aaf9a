#include "scenarios/expect.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <variant>

namespace swarm3d::scenarios {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool IsTimeToEvent(const std::string& key) {
  return IsNeverSentinel(key, -1.0);
}

// six significant digits; +∞ of a time-to-event key reads "never"
std::string Figure(const std::string& key, double v) {
  if (std::isinf(v) && v > 0 && IsTimeToEvent(key)) return "never";
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", v);
  return text;
}

std::string SummaryText(const controllers::SummaryValue& v) {
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return Figure("", *d);
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return "a list";
}

bool Within(double v, const Expectation& e) { return v >= e.min && v <= e.max; }

std::string BoundText(const Expectation& e, const std::string& key) {
  if (e.min == e.max) return "expected " + Figure(key, e.min);
  std::string text;
  if (e.min > -kInf) text = "min " + Figure(key, e.min);
  if (e.max < kInf) text += (text.empty() ? "max " : ", max ") + Figure(key, e.max);
  return text;
}

// "" for one trial, " in trial 3" for one of several
std::string InTrial(const TrialRecord& t, size_t trials) {
  return trials > 1 ? " in trial " + std::to_string(t.trial) : "";
}

std::string StatisticName(const Expectation& e) {
  switch (e.statistic) {
    case Expectation::Statistic::kMean: return "mean";
    case Expectation::Statistic::kMedian: return "median";
    case Expectation::Statistic::kSd: return "sd";
    case Expectation::Statistic::kQuantile: break;
  }
  char text[8];
  std::snprintf(text, sizeof(text), "p%d", static_cast<int>(std::lround(e.quantile * 100)));
  return text;
}

// every trial equals the value, or lies within the bounds
ExpectationResult EachTrial(const Expectation& e, std::span<const TrialRecord> trials) {
  ExpectationResult r;
  r.expectation = &e;
  r.passed = true;
  r.bound = e.kind == Expectation::Kind::kEquals ? "expected " + SummaryText(e.equals)
                                                 : BoundText(e, e.key);
  size_t failing = 0;
  for (const TrialRecord& t : trials) {
    bool ok = false;
    std::string shown;
    if (e.kind == Expectation::Kind::kEquals) {
      const controllers::SummaryValue* v = FindEntry(t.summary, e.key);
      ok = v != nullptr && *v == e.equals;
      shown = v != nullptr ? SummaryText(*v) : "missing";
    } else {
      const double v = ExpectedNumber(t.summary, e.key);
      ok = Within(v, e);
      shown = std::isnan(v) ? "missing" : Figure(e.key, v);
    }
    if (ok) continue;
    if (failing++ == 0) {
      r.passed = false;
      r.rerun_trial = t.trial;
      r.figure = e.key + " = " + shown;
      r.where = InTrial(t, trials.size());
    }
  }
  if (failing == 0) {
    // the figure of a pass: the range seen
    std::vector<double> xs;
    for (const TrialRecord& t : trials) xs.push_back(ExpectedNumber(t.summary, e.key));
    const auto [lo, hi] = std::minmax_element(xs.begin(), xs.end());
    if (e.kind == Expectation::Kind::kEquals || std::isnan(*lo)) {
      const controllers::SummaryValue* v = FindEntry(trials.front().summary, e.key);
      r.figure = e.key + " = " + (v ? SummaryText(*v) : "missing");
    } else if (*lo == *hi) {
      r.figure = e.key + " = " + Figure(e.key, *lo);
    } else {
      r.figure = e.key + " = " + Figure(e.key, *lo) + " … " + Figure(e.key, *hi);
    }
  } else if (trials.size() > 1) {
    r.where += ", " + std::to_string(failing) + " of " + std::to_string(trials.size()) +
               " trials fail";
  }
  return r;
}

ExpectationResult OverTrials(const Expectation& e, std::span<const TrialRecord> trials) {
  ExpectationResult r;
  r.expectation = &e;
  r.bound = BoundText(e, e.key);
  std::vector<double> xs;
  for (const TrialRecord& t : trials) xs.push_back(ExpectedNumber(t.summary, e.key));
  const bool missing = std::any_of(xs.begin(), xs.end(), [](double x) { return std::isnan(x); });
  double value = std::numeric_limits<double>::quiet_NaN();
  if (!missing) {
    const double n = static_cast<double>(xs.size());
    const double mean = std::accumulate(xs.begin(), xs.end(), 0.0) / n;
    switch (e.statistic) {
      case Expectation::Statistic::kMean: value = mean; break;
      case Expectation::Statistic::kMedian: value = Quantile(xs, 0.5); break;
      case Expectation::Statistic::kQuantile: value = Quantile(xs, e.quantile); break;
      case Expectation::Statistic::kSd: {
        double ss = 0.0;
        for (double x : xs) ss += (x - mean) * (x - mean);
        value = std::isinf(mean) ? kInf : xs.size() < 2 ? 0.0 : std::sqrt(ss / (n - 1.0));
        break;
      }
    }
  }
  r.figure = e.key + " " + StatisticName(e) + " = " + (missing ? "missing" : Figure(e.key, value));
  r.where = " over " + std::to_string(trials.size()) + (trials.size() == 1 ? " trial" : " trials");
  r.passed = Within(value, e);
  if (!r.passed && !trials.empty()) {
    // the trial that pulls the statistic furthest past its bound (a missing value first)
    const bool too_low = value < e.min;
    const auto worse = [&](double a, double b) {
      if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && !std::isnan(b);
      return too_low ? a < b : a > b;
    };
    size_t worst = 0;
    for (size_t i = 1; i < xs.size(); ++i) {
      if (worse(xs[i], xs[worst])) worst = i;
    }
    r.rerun_trial = trials[worst].trial;
  }
  return r;
}

ExpectationResult SuccessRate(const Expectation& e, std::span<const TrialRecord> trials) {
  ExpectationResult r;
  r.expectation = &e;
  r.bound = BoundText(e, e.key);
  size_t successes = 0;
  for (const TrialRecord& t : trials) {
    const controllers::SummaryValue* v = FindEntry(t.summary, "success");
    const bool success = v != nullptr && *v == controllers::SummaryValue(true);
    if (success) {
      ++successes;
    } else if (!r.rerun_trial) {
      r.rerun_trial = t.trial;
    }
  }
  const double rate = trials.empty() ? 0.0 : static_cast<double>(successes) / trials.size();
  r.figure = "success_rate = " + Figure("", rate);
  r.where = ", " + std::to_string(successes) + " of " + std::to_string(trials.size()) +
            (trials.size() == 1 ? " trial succeeds" : " trials succeed");
  r.passed = Within(rate, e);
  if (r.passed) r.rerun_trial.reset();
  return r;
}

}  // namespace

double ExpectedNumber(const controllers::Summary& summary, const std::string& key) {
  const controllers::SummaryValue* v = FindEntry(summary, key);
  double x = std::numeric_limits<double>::quiet_NaN();
  if (v == nullptr || !NumericValue(*v, x)) return std::numeric_limits<double>::quiet_NaN();
  return IsNeverSentinel(key, x) ? kInf : x;
}

double Quantile(std::vector<double> xs, double p) {
  std::sort(xs.begin(), xs.end());
  const double h = (static_cast<double>(xs.size()) - 1.0) * p;
  const size_t lo = static_cast<size_t>(std::floor(h));
  const size_t hi = std::min(lo + 1, xs.size() - 1);
  const double w = h - static_cast<double>(lo);
  if (w == 0.0 || std::isinf(xs[lo])) return xs[lo];
  if (std::isinf(xs[hi])) return xs[hi];
  return xs[lo] + w * (xs[hi] - xs[lo]);
}

ExpectOutcome CheckExpectations(const ExpectSpec& spec, std::span<const TrialRecord> trials) {
  ExpectOutcome outcome;
  std::vector<TrialRecord> ran;
  for (const TrialRecord& t : trials) {
    if (t.ok) {
      ran.push_back(t);
      continue;
    }
    outcome.errors.push_back("trial " + std::to_string(t.trial) + " (seed " +
                             std::to_string(t.seed) + "): " + t.error);
    if (!outcome.first_error_trial) outcome.first_error_trial = t.trial;
  }
  outcome.passed = outcome.errors.empty();
  if (!outcome.passed) return outcome;  // figures over some of the trials would mislead
  for (const Expectation& e : spec.items) {
    switch (e.kind) {
      case Expectation::Kind::kEquals:
      case Expectation::Kind::kEachBound: outcome.results.push_back(EachTrial(e, ran)); break;
      case Expectation::Kind::kStatistic: outcome.results.push_back(OverTrials(e, ran)); break;
      case Expectation::Kind::kSuccessRate: outcome.results.push_back(SuccessRate(e, ran)); break;
    }
    outcome.passed = outcome.passed && outcome.results.back().passed;
  }
  return outcome;
}

}  // namespace swarm3d::scenarios
