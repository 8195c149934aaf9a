#include "scenarios/batch.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include "controllers/registry.h"
#include "scenarios/cli.h"
#include "scenarios/loader.h"
#include "scenarios/output.h"
#include "scenarios/ranks.h"
#include "scenarios/runner.h"
#include "scenarios/trial_farm.h"
#include "scenarios/work_pool.h"

namespace swarm3d::scenarios {
namespace {

// summary keys that identify a trial or measure the machine rather than the run
bool IsReportedMetric(const std::string& key) {
  return key != "seed" && key != "trial" && key != "wall_time_s";
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> parts;
  std::string current;
  int depth = 0;  // commas inside [..] belong to a list value
  for (char c : text) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) {
      parts.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  parts.push_back(current);
  return parts;
}

// the metric keys of a variant, in the order the first successful trial lists them
std::vector<std::string> MetricKeys(const BatchResult& result) {
  std::vector<std::string> keys;
  for (const auto& t : result.trials) {
    if (!t.done || !t.ok) continue;
    for (const auto& [key, value] : t.summary) {
      double unused;
      if (IsReportedMetric(key) && NumericValue(value, unused) &&
          std::find(keys.begin(), keys.end(), key) == keys.end()) {
        keys.push_back(key);
      }
    }
  }
  return keys;
}

RunOptions NoFrames() {
  RunOptions options;
  options.allow_frames = false;
  return options;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c == '\n' ? ' ' : c;
  }
  return quoted + "\"";
}

}  // namespace

std::vector<Variant> ExpandVariants(const std::vector<std::string>& vary) {
  std::vector<Variant> variants(1);
  std::vector<std::string> keys;
  for (const std::string& spec : vary) {
    const SetOverride base = ParseSet(spec);
    if (std::find(keys.begin(), keys.end(), base.key) != keys.end()) {
      throw UsageError("--vary " + base.key + " is given twice; list all its values in one --vary");
    }
    keys.push_back(base.key);
    const std::vector<std::string> values = SplitCommas(base.value);
    for (const auto& v : values) {
      if (v.empty()) throw UsageError("--vary " + spec + ": empty value in the list");
    }
    std::vector<Variant> next;
    for (const Variant& prefix : variants) {
      for (const std::string& v : values) {
        Variant combined = prefix;
        const std::string set = base.key + "=" + v;
        combined.sets.push_back(set);
        combined.label += (combined.label.empty() ? "" : " ") + set;
        next.push_back(std::move(combined));
      }
    }
    variants = std::move(next);
  }
  return variants;
}

const controllers::SummaryValue* FindEntry(const controllers::Summary& summary,
                                           const std::string& key) {
  for (const auto& [k, v] : summary) {
    if (k == key) return &v;
  }
  return nullptr;
}

bool NumericValue(const controllers::SummaryValue& value, double& out) {
  if (const auto* b = std::get_if<bool>(&value)) {
    out = *b ? 1.0 : 0.0;
    return true;
  }
  if (const auto* i = std::get_if<int64_t>(&value)) {
    out = static_cast<double>(*i);
    return true;
  }
  if (const auto* d = std::get_if<double>(&value)) {
    out = *d;
    return true;
  }
  return false;
}

bool IsNeverSentinel(const std::string& key, double value) {
  // times to an event, and the thesis-step counts up to one (−1: it never happened)
  const bool time_to = key.rfind("rounds_to_", 0) == 0 || key.rfind("seconds_to_", 0) == 0 ||
                       key.rfind("time_to_", 0) == 0 || key.rfind("spreading_steps", 0) == 0 ||
                       key == "search_steps" || key == "consensus_rounds";
  return time_to && value < 0.0;
}

double MetricOf(const TrialRecord& record, const std::string& key) {
  if (!record.ok) return std::numeric_limits<double>::quiet_NaN();
  for (const auto& [k, value] : record.summary) {
    double out;
    if (k == key && NumericValue(value, out)) {
      return IsNeverSentinel(k, out) ? std::numeric_limits<double>::quiet_NaN() : out;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool BatchResult::Complete() const { return DoneCount() == trials.size(); }

size_t BatchResult::DoneCount() const {
  return static_cast<size_t>(
      std::count_if(trials.begin(), trials.end(), [](const TrialRecord& t) { return t.done; }));
}

std::vector<Scenario> LoadBatchVariants(const std::string& path,
                                        const std::vector<std::string>& sets,
                                        const std::vector<Variant>& variants) {
  std::vector<Scenario> scenarios;
  for (const Variant& v : variants) {
    std::vector<std::string> all = sets;
    all.insert(all.end(), v.sets.begin(), v.sets.end());
    Warnings warnings;
    scenarios.push_back(LoadScenarioFile(path, all, &warnings));
    scenarios.back().render.enabled = false;
  }
  return scenarios;
}

TrialRecord RunBatchTrial(const std::vector<Scenario>& variants, uint64_t trials, size_t job,
                          const RunOptions& options,
                          const std::function<RunResult(const Scenario&)>& run) {
  const auto interrupted = [&] {
    return options.interrupt != nullptr && options.interrupt->load(std::memory_order_relaxed);
  };
  const size_t v = job / trials;
  TrialRecord record;
  Scenario scenario = variants[v];
  scenario.world.trial += job % trials;
  record.variant = v;
  record.trial = scenario.world.trial;
  record.seed = scenario.world.seed;
  try {
    RunResult result = run ? run(scenario) : RunScenario(scenario, options);
    // a trial cut short by the interrupt is not a result
    if (result.stop_reason == "interrupted") return record;
    record.summary = std::move(result.summary);
    record.ok = true;
  } catch (const std::exception& e) {
    if (interrupted()) return record;
    record.error = e.what();
  }
  record.done = true;
  return record;
}

RunOptions BatchRunOptions(const std::atomic<bool>* interrupt, unsigned threads) {
  RunOptions options = NoFrames();
  options.interrupt = interrupt;
  options.threads = threads;
  return options;
}

BatchResult RunBatch(const BatchSpec& spec) {
  // load every variant up front so a bad scenario fails before any trial runs
  const std::vector<Scenario> scenarios = LoadBatchVariants(spec.path, spec.sets, spec.variants);
  BatchResult result;
  result.name = scenarios.front().name;
  result.variants = spec.variants;
  const size_t total = scenarios.size() * spec.trials;
  result.trials.resize(total);
  // the headline is the algorithm's, whichever trials this process runs
  if (const auto* info = controllers::FindAlgorithm(scenarios.front().algorithm.name)) {
    const auto algorithm =
        info->make(scenarios.front().algorithm.params, RunContextOf(scenarios.front()));
    if (algorithm != nullptr) result.headline = algorithm->HeadlineMetric();
  }

  // trials done before (--resume) go to their slots
  std::vector<std::atomic<bool>> finished(total);
  for (const TrialRecord& prior : spec.prior) {
    const Scenario* base = prior.variant < scenarios.size() ? &scenarios[prior.variant] : nullptr;
    if (base == nullptr || prior.trial < base->world.trial ||
        prior.trial - base->world.trial >= spec.trials || prior.seed != base->world.seed) {
      throw std::runtime_error("trial " + std::to_string(prior.trial) + " (seed " +
                               std::to_string(prior.seed) + ") is not a trial of this batch");
    }
    const size_t job = prior.variant * spec.trials + (prior.trial - base->world.trial);
    result.trials[job] = prior;
    result.trials[job].done = true;
    finished[job].store(true);
  }

  // each job writes only its own slot, so the result is the same for any number of workers
  const auto interrupted = [&] {
    return spec.interrupt != nullptr && spec.interrupt->load(std::memory_order_relaxed);
  };
  const RunOptions options = BatchRunOptions(spec.interrupt, spec.threads);
  const auto run_trial = [&](size_t job) {
    if (finished[job].load() || interrupted()) return;
    TrialRecord record = RunBatchTrial(scenarios, spec.trials, job, options, spec.run);
    if (!record.done) return;
    result.trials[job] = std::move(record);
    finished[job].store(true, std::memory_order_release);
  };
  // checkpoints copy the finished slots from the calling thread while the workers go on
  auto last_checkpoint = std::chrono::steady_clock::now();
  const auto progress = [&](size_t done, size_t all, double elapsed_s) {
    if (spec.progress) spec.progress(done, all, elapsed_s);
    if (!spec.checkpoint || done >= all ||
        std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count() <
            spec.checkpoint_every_s) {
      return;
    }
    last_checkpoint = std::chrono::steady_clock::now();
    BatchResult partial;
    partial.name = result.name;
    partial.variants = result.variants;
    partial.headline = result.headline;
    partial.trials.resize(total);
    for (size_t i = 0; i < total; ++i) {
      if (finished[i].load(std::memory_order_acquire)) partial.trials[i] = result.trials[i];
    }
    spec.checkpoint(partial);
  };
  if (RankCount() > 1) {
    // an MPI job: the trials not done yet go out to every rank, rank 0 collects them here
    std::vector<size_t> work;
    for (size_t job = 0; job < total; ++job) {
      if (!finished[job].load()) work.push_back(job);
    }
    const size_t prior = total - work.size();
    TrialFarm farm;
    farm.path = spec.path;
    farm.sets = spec.sets;
    farm.variants = spec.variants;
    farm.trials = spec.trials;
    farm.jobs = spec.jobs;
    farm.work = std::move(work);
    farm.interrupt = spec.interrupt;
    farm.run_local = [&](size_t job) {
      return RunBatchTrial(scenarios, spec.trials, job, options, spec.run);
    };
    farm.collect = [&](size_t job, TrialRecord&& record) {
      if (!record.done) return;
      result.trials[job] = std::move(record);
      finished[job].store(true, std::memory_order_release);
    };
    farm.progress = [&](size_t done, size_t, double elapsed_s) {
      progress(prior + done, total, elapsed_s);
    };
    farm.describe = [&](size_t job) {
      const Scenario& base = scenarios[job / spec.trials];
      return "trial " + std::to_string(base.world.trial + job % spec.trials) + " (seed " +
             std::to_string(base.world.seed) + ")";
    };
    result.unfinished = FarmTrials(farm);
    return result;
  }
  RunJobs(total, spec.jobs, run_trial, progress);
  return result;
}

std::vector<VariantSummary> SummarizeBatch(const BatchResult& result) {
  const std::vector<std::string> keys = MetricKeys(result);
  std::vector<VariantSummary> out(result.variants.size());
  for (size_t v = 0; v < out.size(); ++v) {
    out[v].label = result.variants[v].label;
    std::vector<std::vector<double>> values(keys.size());
    for (const TrialRecord& t : result.trials) {
      if (!t.done || t.variant != v) continue;
      ++out[v].trials;
      if (!t.ok) {
        ++out[v].failures;
        continue;
      }
      if (MetricOf(t, "success") == 1.0) ++out[v].successes;
      for (size_t k = 0; k < keys.size(); ++k) values[k].push_back(MetricOf(t, keys[k]));
    }
    for (size_t k = 0; k < keys.size(); ++k) out[v].metrics.push_back({keys[k], Summarize(values[k])});
  }
  return out;
}

std::string TrialsCsv(const BatchResult& result) {
  const std::vector<std::string> keys = MetricKeys(result);
  std::string csv = "variant,trial,seed,ok,error";
  for (const auto& k : keys) csv += "," + k;
  csv += "\n";
  for (const TrialRecord& t : result.trials) {
    if (!t.done) continue;
    csv += CsvField(result.variants[t.variant].label) + "," + std::to_string(t.trial) + "," +
           std::to_string(t.seed) + "," + (t.ok ? "1" : "0") + "," + CsvField(t.error);
    for (const auto& k : keys) {
      const double x = MetricOf(t, k);
      // appended piecewise: `"," + string` trips GCC 12's false -Wrestrict (PR 105651)
      csv += ',';
      if (!std::isnan(x)) csv += FormatNumber(x);
    }
    csv += "\n";
  }
  return csv;
}

std::string BatchSummaryJson(const BatchResult& result, const std::vector<VariantSummary>& s) {
  JsonWriter json;
  json.BeginObject();
  json.Key("scenario");
  json.Value(result.name);
  json.Key("version");
  json.Value(SWARM3D_VERSION);
  json.Key("variants");
  json.BeginArray();
  for (const VariantSummary& v : s) {
    json.BeginObject();
    json.Key("variant");
    json.Value(v.label);
    json.Key("trials");
    json.Value(static_cast<int64_t>(v.trials));
    json.Key("failures");
    json.Value(static_cast<int64_t>(v.failures));
    json.Key("successes");
    json.Value(static_cast<int64_t>(v.successes));
    json.Key("metrics");
    json.BeginObject();
    for (const MetricStats& m : v.metrics) {
      json.Key(m.metric);
      json.BeginObject();
      json.Key("n");
      json.Value(static_cast<int64_t>(m.stats.n));
      const std::pair<const char*, double> fields[] = {
          {"mean", m.stats.mean},         {"sd", m.stats.sd},
          {"median", m.stats.median},     {"min", m.stats.min},
          {"max", m.stats.max},           {"ci95_low", m.stats.ci95_low},
          {"ci95_high", m.stats.ci95_high}};
      for (const auto& [name, value] : fields) {
        json.Key(name);
        json.Value(value);
      }
      json.EndObject();
    }
    json.EndObject();
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str();
}

std::string BatchTable(const std::vector<VariantSummary>& summaries) {
  std::ostringstream out;
  char line[256];
  for (const VariantSummary& v : summaries) {
    out << (v.label.empty() ? std::string("(base)") : v.label) << ": " << v.trials << " trials, "
        << v.successes << " successes, " << v.failures << " failed\n";
    std::snprintf(line, sizeof line, "  %-28s %5s %12s %12s %12s %27s\n", "metric", "n", "mean",
                  "sd", "median", "95% CI");
    out << line;
    for (const MetricStats& m : v.metrics) {
      std::snprintf(line, sizeof line, "  %-28s %5zu %12.4g %12.4g %12.4g   [%11.4g, %11.4g]\n",
                    m.metric.c_str(), m.stats.n, m.stats.mean, m.stats.sd, m.stats.median,
                    m.stats.ci95_low, m.stats.ci95_high);
      out << line;
    }
  }
  return out.str();
}

}  // namespace swarm3d::scenarios
