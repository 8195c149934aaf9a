// The shared wording of `swarm3d reproduce`'s remarks (orders, intervals, the thesis's figures)
// and its statistics (Fmt, MeanCi, Welch's difference, the delta method's percentage).
#include "scenarios/reproduce_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace swarm3d::scenarios::reproduce {
namespace {

// the normal quantile for the delta method's interval of a ratio
constexpr double kZ975 = 1.959964;

}  // namespace

bool Overlap(const Stats& a, const Stats& b) {
  return a.ci95_low <= b.ci95_high && b.ci95_low <= a.ci95_high;
}

std::string Percent(const Interval& d) {
  return Fmt(d.mean) + " % [" + Fmt(d.low) + ", " + Fmt(d.high) + "]";
}

std::string Successes(const RowResult& r) {
  return std::to_string(r.summary.successes) + "/" + std::to_string(r.summary.trials);
}

// labels ordered by the mean of the chosen statistic (cases without data last)
std::vector<const RowResult*> Order(const std::vector<RowResult>& rows, Stats RowResult::*which) {
  std::vector<const RowResult*> order;
  for (const auto& r : rows) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [which](const RowResult* a, const RowResult* b) {
    const Stats& sa = a->*which;
    const Stats& sb = b->*which;
    if ((sa.n == 0) != (sb.n == 0)) return sa.n != 0;
    return sa.mean < sb.mean;
  });
  return order;
}

std::string Join(const std::vector<const RowResult*>& order) {
  std::string text;
  for (const RowResult* r : order) text += (text.empty() ? "" : " < ") + r->row.label;
  return text;
}

std::string ThesisOrder(const std::vector<RowResult>& rows) {
  std::vector<const RowResult*> order;
  for (const auto& r : rows) {
    if (!std::isnan(r.row.thesis)) order.push_back(&r);
  }
  std::stable_sort(order.begin(), order.end(), [](const RowResult* a, const RowResult* b) {
    return a->row.thesis < b->row.thesis;
  });
  return Join(order);
}

// our order by steps beside the thesis's, and which neighbours in ours the trials do not tell
// apart (overlapping intervals)
std::string OrderRemark(const std::vector<RowResult>& rows) {
  const std::vector<const RowResult*> ours = Order(rows, &RowResult::rounds);
  const std::string thesis = ThesisOrder(rows);
  std::string text = "By mean steps ours are " + Join(ours);
  if (!thesis.empty()) {
    text += Join(ours) == thesis ? ", the thesis's order. " : "; the thesis has " + thesis + ". ";
  } else {
    text += ". ";
  }
  std::string ties;
  for (size_t i = 1; i < ours.size(); ++i) {
    if (Known(ours[i]->rounds) && Known(ours[i - 1]->rounds) &&
        Overlap(ours[i]->rounds, ours[i - 1]->rounds)) {
      ties += (ties.empty() ? "" : ", ") + ours[i - 1]->row.label + " / " + ours[i]->row.label;
    }
  }
  if (!ties.empty()) text += "Neighbours in that order whose intervals overlap: " + ties + ". ";
  return text;
}

std::string KeptRemark(const std::vector<RowResult>& rows) {
  size_t trials = 0, timeouts = 0, grid_trials = 0, agreed = 0;
  double contacts = 0, gap_m = kNaN;
  for (const RowResult& r : rows) {
    trials += r.summary.trials;
    contacts += r.contacts;
    if (!std::isnan(r.closest_gap_m) && !(r.closest_gap_m >= gap_m)) gap_m = r.closest_gap_m;
    timeouts += r.timeout_trials;
    grid_trials += r.grid_trials;
    agreed += r.grids_agreed;
  }
  std::string text = "Over the table's " + std::to_string(trials) + " trials the vehicles made " +
                     Fmt(contacts) + " contact" + (contacts == 1 ? "" : "s");
  if (!std::isnan(gap_m)) text += " (the closest surfaces came " + Fmt(gap_m) + " m apart)";
  text += ", and " + std::to_string(timeouts) + " trial" + (timeouts == 1 ? "" : "s") +
          " had a round end by its timeout.";
  if (grid_trials > 0) {
    text += " " + std::to_string(agreed) + " of " + std::to_string(grid_trials) +
            " searches ended with every vehicle on one agreed grid (`grids_agreed`).";
  }
  return text;
}

// each case's mean steps against the thesis's figure, and whether that figure is inside our
// interval
std::string VersusThesis(const std::vector<RowResult>& rows) {
  std::string text;
  int with = 0, inside = 0;
  for (const auto& r : rows) {
    if (std::isnan(r.row.thesis) || !Known(r.rounds)) continue;
    ++with;
    inside += Inside(r.rounds, r.row.thesis);
    text += (text.empty() ? "" : "; ") + r.row.label + " " + Fmt(r.rounds.mean / r.row.thesis, 2) +
            "× the thesis's " + Fmt(r.row.thesis);
  }
  if (with == 0) return "";
  return "Mean steps against the thesis's: " + text + ". The thesis's figure is inside our 95 % " +
         "interval for " + std::to_string(inside) + " of " + std::to_string(with) + " cases. ";
}

// a search experiment, with the file's own way of stopping: the union of first sightings
Experiment SearchExperiment(std::string id, std::string title, std::string claim,
                            std::string extra_key, std::string extra_header) {
  Experiment x;
  x.id = std::move(id);
  x.title = std::move(title);
  x.claim = std::move(claim);
  // the thesis stops a search when every target has been seen by some sensor (the union), and
  // counts the steps of the search itself, after the common grid
  x.rounds_key = "search_steps";
  x.rounds_header = "search steps (rounds after consensus to the last first sighting)";
  x.seconds_key = "seconds_to_find_all";
  x.extra_key = std::move(extra_key);
  x.extra_header = std::move(extra_header);
  return x;
}

std::string Fmt(double x, int digits) {
  if (std::isnan(x)) return "n/a";
  char buf[64];
  if (std::fabs(x) >= 100.0 && digits <= 3) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  }
  return buf;
}

std::string MeanCi(const Stats& s) {
  if (s.n == 0) return "n/a";
  if (s.n < 2) return Fmt(s.mean);
  return Fmt(s.mean) + " [" + Fmt(s.ci95_low) + ", " + Fmt(s.ci95_high) + "]";
}

Stats StatsOf(const VariantSummary& v, const std::string& key) {
  for (const MetricStats& m : v.metrics) {
    if (m.metric == key) return m.stats;
  }
  return {};
}

Interval Difference(const Stats& a, const Stats& b) {
  Interval d;
  if (a.n < 2 || b.n < 2) return d;
  const double va = a.sd * a.sd / static_cast<double>(a.n);
  const double vb = b.sd * b.sd / static_cast<double>(b.n);
  const double se = std::sqrt(va + vb);
  // Welch–Satterthwaite degrees of freedom (both variances 0: the pooled count)
  const double df =
      se == 0.0
          ? static_cast<double>(a.n + b.n - 2)
          : (va + vb) * (va + vb) /
                (va * va / static_cast<double>(a.n - 1) + vb * vb / static_cast<double>(b.n - 1));
  const double half = StudentTQuantile(0.975, std::max(1.0, df)) * se;
  d.mean = a.mean - b.mean;
  d.low = d.mean - half;
  d.high = d.mean + half;
  d.ok = true;
  return d;
}

Interval PercentShorter(const Stats& a, const Stats& b) {
  Interval d;
  if (a.n < 2 || b.n < 2 || a.mean <= 0.0 || b.mean <= 0.0) return d;
  // r = ā / b̄; var r ≈ r²·(s_a²/(n_a ā²) + s_b²/(n_b b̄²)) (first-order delta method)
  const double r = a.mean / b.mean;
  const double rel = a.sd * a.sd / (static_cast<double>(a.n) * a.mean * a.mean) +
                     b.sd * b.sd / (static_cast<double>(b.n) * b.mean * b.mean);
  const double half = kZ975 * r * std::sqrt(rel);
  d.mean = 100.0 * (1.0 - r);
  d.low = 100.0 * (1.0 - (r + half));
  d.high = 100.0 * (1.0 - (r - half));
  d.ok = true;
  return d;
}

}  // namespace swarm3d::scenarios::reproduce
