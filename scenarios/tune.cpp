#include "scenarios/tune.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <sstream>

#include "controllers/registry.h"
#include "scenarios/batch.h"
#include "scenarios/cli.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"

namespace swarm3d::scenarios {
namespace {

struct Evaluator {
  TuneSpec spec;
  std::vector<Candidate> evaluated;
  nlopt_opt opt = nullptr;   ///< the running optimizer, so a failing callback can stop it
  std::exception_ptr error;  ///< an exception from inside an NLopt callback

  // mean objective over the trials; a failed trial makes the candidate worst
  double Evaluate(std::vector<double> values) {
    for (size_t i = 0; i < values.size(); ++i) {
      values[i] = std::clamp(values[i], spec.params[i].lo, spec.params[i].hi);
      if (spec.params[i].integer) values[i] = std::round(values[i]);
    }
    for (const Candidate& c : evaluated) {
      if (c.values == values) return c.objective.mean;  // optimizers revisit points
    }
    BatchSpec batch;
    batch.path = spec.path;
    batch.sets = spec.sets;
    batch.variants = {Variant{"", CandidateSets(spec.params, values)}};
    batch.trials = spec.trials;
    batch.jobs = spec.jobs;
    batch.threads = spec.threads;
    const BatchResult result = RunBatch(batch);
    Candidate c;
    c.values = values;
    std::vector<double> xs;
    for (const TrialRecord& t : result.trials) {
      if (!t.ok) {
        ++c.failures;
        continue;
      }
      const double x = MetricOf(t, spec.objective);
      if (std::isnan(x)) {
        std::string have;
        for (const auto& [key, value] : t.summary) {
          double unused;
          if (NumericValue(value, unused)) have += (have.empty() ? "" : ", ") + key;
        }
        throw UsageError("--objective " + spec.objective +
                         ": not a numeric summary key (have: " + have + ")");
      }
      xs.push_back(x);
    }
    c.objective = Summarize(xs);
    evaluated.push_back(c);
    if (spec.progress) spec.progress(evaluated.size(), values, c.objective.mean);
    return c.objective.mean;
  }

  // the value the optimizer minimizes
  double Cost(const std::vector<double>& values) {
    const double mean = Evaluate(values);
    if (evaluated.back().failures > 0 || std::isnan(mean)) return std::numeric_limits<double>::max();
    return spec.maximize ? -mean : mean;
  }
};

double NloptCost(unsigned n, const double* x, double* gradient, void* data) {
  (void)gradient;  // derivative-free algorithms never ask for it
  // exceptions must not unwind through NLopt's C frames: keep it and stop the optimizer
  auto* ev = static_cast<Evaluator*>(data);
  try {
    return ev->Cost(std::vector<double>(x, x + n));
  } catch (...) {
    ev->error = std::current_exception();
    nlopt_force_stop(ev->opt);
    return 0.0;
  }
}

void RunGrid(Evaluator& ev) {
  const auto& params = ev.spec.params;
  std::vector<int> index(params.size(), 0);
  while (true) {
    std::vector<double> values;
    for (size_t i = 0; i < params.size(); ++i) {
      const int steps = std::max(1, params[i].steps);
      const double f = steps == 1 ? 0.5 : static_cast<double>(index[i]) / (steps - 1);
      values.push_back(params[i].lo + f * (params[i].hi - params[i].lo));
    }
    ev.Evaluate(values);
    // odometer over the grid, last parameter fastest
    size_t d = params.size();
    while (d > 0 && ++index[d - 1] >= std::max(1, params[d - 1].steps)) index[--d] = 0;
    if (d == 0) return;
  }
}

void RunNlopt(Evaluator& ev, nlopt_algorithm algorithm) {
  const auto& params = ev.spec.params;
  const unsigned n = static_cast<unsigned>(params.size());
  nlopt_opt opt = nlopt_create(algorithm, n);
  ev.opt = opt;
  std::vector<double> lo, hi, x, step;
  for (const TuneParam& p : params) {
    lo.push_back(p.lo);
    hi.push_back(p.hi);
    x.push_back(0.5 * (p.lo + p.hi));
    step.push_back(0.25 * (p.hi - p.lo));
  }
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_min_objective(opt, NloptCost, &ev);
  nlopt_set_maxeval(opt, ev.spec.budget);
  nlopt_set_xtol_rel(opt, 1e-3);
  double cost = 0.0;
  nlopt_optimize(opt, x.data(), &cost);
  nlopt_destroy(opt);
  ev.opt = nullptr;
  if (ev.error) std::rethrow_exception(ev.error);
}

std::string FormatValue(const TuneParam& p, double v) {
  return p.integer ? std::to_string(static_cast<int64_t>(std::llround(v))) : FormatNumber(v);
}

}  // namespace

TuneParam ParseTuneParam(const std::string& text) {
  const SetOverride set = ParseSet(text);
  TuneParam p;
  p.key = set.key;
  std::vector<std::string> parts;
  std::stringstream ss(set.value);
  for (std::string part; std::getline(ss, part, ':');) parts.push_back(part);
  if (parts.size() != 2 && parts.size() != 3) {
    throw UsageError("--param " + text + ": expected key=lo:hi or key=lo:hi:steps");
  }
  p.lo = ParseNumber(parts[0], "--param " + p.key + " lower bound");
  p.hi = ParseNumber(parts[1], "--param " + p.key + " upper bound");
  if (!(p.lo < p.hi)) throw UsageError("--param " + text + ": lower bound must be below upper");
  if (parts.size() == 3) {
    const uint64_t steps = ParseUint(parts[2], "--param " + p.key + " steps");
    if (steps < 2 || steps > 1000) throw UsageError("--param " + text + ": steps must be in 2..1000");
    p.steps = static_cast<int>(steps);
  }
  return p;
}

TuneMethod ParseTuneMethod(const std::string& text) {
  if (text == "grid") return TuneMethod::kGrid;
  if (text == "nelder-mead") return TuneMethod::kNelderMead;
  if (text == "sbplx") return TuneMethod::kSubplex;
  if (text == "cobyla") return TuneMethod::kCobyla;
  throw UsageError("--method: expected grid, nelder-mead, sbplx or cobyla (got " + text + ")");
}

std::vector<std::string> CandidateSets(const std::vector<TuneParam>& params,
                                       const std::vector<double>& values) {
  std::vector<std::string> sets;
  for (size_t i = 0; i < params.size(); ++i) sets.push_back(params[i].key + "=" + FormatValue(params[i], values[i]));
  return sets;
}

TuneResult RunTune(TuneSpec spec) {
  // integer parameters of the algorithm are tuned on integers
  Warnings warnings;  // the command printed them when it checked the scenario
  const Scenario probe = LoadScenarioFile(spec.path, spec.sets, &warnings);
  if (const auto* info = controllers::FindAlgorithm(probe.algorithm.name)) {
    for (TuneParam& p : spec.params) {
      for (const auto& ps : info->params) {
        if (p.key == "algorithm." + ps.key && ps.kind == controllers::ParamKind::kInt) p.integer = true;
      }
    }
  }
  Evaluator ev{spec, {}, nullptr, nullptr};
  switch (spec.method) {
    case TuneMethod::kGrid: RunGrid(ev); break;
    case TuneMethod::kNelderMead: RunNlopt(ev, NLOPT_LN_NELDERMEAD); break;
    case TuneMethod::kSubplex: RunNlopt(ev, NLOPT_LN_SBPLX); break;
    case TuneMethod::kCobyla: RunNlopt(ev, NLOPT_LN_COBYLA); break;
  }
  TuneResult result;
  result.name = probe.name;
  result.candidates = ev.evaluated;
  const bool maximize = spec.maximize;
  auto worse = [maximize](const Candidate& a, const Candidate& b) {
    // failed candidates last, then by objective; ties keep evaluation order (stable sort)
    if ((a.failures > 0) != (b.failures > 0)) return a.failures == 0;
    return maximize ? a.objective.mean > b.objective.mean : a.objective.mean < b.objective.mean;
  };
  std::stable_sort(result.candidates.begin(), result.candidates.end(), worse);
  return result;
}

std::string CandidatesCsv(const std::vector<TuneParam>& params, const TuneResult& result) {
  std::string csv = "rank";
  for (const TuneParam& p : params) csv += "," + p.key;
  csv += ",mean,sd,ci95_low,ci95_high,n,failures\n";
  for (size_t r = 0; r < result.candidates.size(); ++r) {
    const Candidate& c = result.candidates[r];
    csv += std::to_string(r + 1);
    // appended piecewise: `"," + string` trips GCC 12's false -Wrestrict (PR 105651)
    std::vector<std::string> fields;
    for (size_t i = 0; i < params.size(); ++i) fields.push_back(FormatValue(params[i], c.values[i]));
    for (double x : {c.objective.mean, c.objective.sd, c.objective.ci95_low, c.objective.ci95_high}) {
      fields.push_back(FormatNumber(x));
    }
    fields.push_back(std::to_string(c.objective.n));
    fields.push_back(std::to_string(c.failures));
    for (const std::string& f : fields) {
      csv += ',';
      csv += f;
    }
    csv += '\n';
  }
  return csv;
}

std::string CandidatesTable(const std::vector<TuneParam>& params, const TuneResult& result,
                            size_t limit) {
  std::ostringstream out;
  char cell[128];
  out << "rank";
  for (const TuneParam& p : params) {
    std::snprintf(cell, sizeof cell, " %16s", p.key.c_str());
    out << cell;
  }
  std::snprintf(cell, sizeof cell, " %12s %12s %5s %8s\n", "mean", "sd", "n", "failures");
  out << cell;
  for (size_t r = 0; r < std::min(limit, result.candidates.size()); ++r) {
    const Candidate& c = result.candidates[r];
    std::snprintf(cell, sizeof cell, "%4zu", r + 1);
    out << cell;
    for (size_t i = 0; i < params.size(); ++i) {
      std::snprintf(cell, sizeof cell, " %16s", FormatValue(params[i], c.values[i]).c_str());
      out << cell;
    }
    std::snprintf(cell, sizeof cell, " %12.5g %12.5g %5zu %8zu\n", c.objective.mean, c.objective.sd,
                  c.objective.n, c.failures);
    out << cell;
  }
  return out.str();
}

}  // namespace swarm3d::scenarios
