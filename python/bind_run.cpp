// The module's scenario side: load a scenario file, run it (in memory or into a run folder, as
// `swarm3d run` writes it), and batches of seeded trials. C++ runs without the GIL; Ctrl-C
// still stops a run, through the progress callback that polls Python's signal handlers.
#include <pybind11/stl.h>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "python/convert.h"
#include "python/module.h"
#include "scenarios/batch.h"
#include "scenarios/cli.h"
#include "scenarios/loader.h"
#include "scenarios/run_folder.h"
#include "scenarios/runner.h"
#include "scenarios/stats.h"

namespace swarm3d::python {
namespace {

using scenarios::RunResult;

/// Polls Python's signal handlers while C++ runs with the GIL released: a KeyboardInterrupt
/// sets `flag` (the run or batch stops at its next tick) and is raised once C++ returns.
class SignalWatch {
 public:
  void Poll() {
    py::gil_scoped_acquire gil;
    if (!raised_ && PyErr_CheckSignals() != 0) {
      raised_ = true;
      flag_.store(true);
    }
  }
  const std::atomic<bool>* flag() const { return &flag_; }
  /// Raises the pending KeyboardInterrupt, if one came (call with the GIL held).
  void RaiseIfInterrupted() const {
    if (raised_) throw py::error_already_set();
  }

 private:
  std::atomic<bool> flag_{false};
  bool raised_ = false;
};

/// A run's outputs as Python sees them.
struct PyRunResult {
  py::dict summary;
  py::dict metrics;
  std::vector<std::string> columns;
  uint64_t state_hash = 0;
  std::string stop_reason;
  bool success = false;
  uint64_t rounds = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int frames_written = 0;
  py::object out = py::none();
  std::string video_message;
};

PyRunResult Convert(const RunResult& r) {
  PyRunResult p;
  p.summary = SummaryDict(r.summary);
  p.metrics = MetricsDict(r.columns, r.rows);
  p.columns = r.columns;
  p.state_hash = r.state_hash;
  p.stop_reason = r.stop_reason;
  p.success = r.success;
  p.rounds = r.rounds;
  p.sim_time_s = r.sim_time_s;
  p.wall_time_s = r.wall_time_s;
  p.frames_written = r.frames_written;
  p.video_message = r.video_message;
  return p;
}

PyScenario Load(const std::string& path, const std::vector<std::string>& sets) {
  PyScenario s;
  s.path = path;
  s.sets = sets;
  s.scenario = scenarios::LoadScenarioFile(path, sets, &s.warnings);
  return s;
}

/// Runs a scenario. With out, or frames, the run writes the folder `swarm3d run` writes;
/// otherwise nothing is written.
PyRunResult Run(const PyScenario& s, const std::string& out, bool frames, unsigned threads) {
  // frames are asked for the way the CLI asks (--frames is render.enabled=true)
  PyScenario with_frames;
  const PyScenario* run = &s;
  if (frames && !s.scenario.render.enabled) {
    std::vector<std::string> sets = s.sets;
    sets.push_back("render.enabled=true");
    with_frames = Load(s.path, sets);
    run = &with_frames;
  }
  const bool to_folder = !out.empty() || frames;
  SignalWatch watch;
  scenarios::RunOptions options;
  options.allow_frames = frames;
  options.threads = threads > 0 ? threads : scenarios::DefaultRunThreads(frames);
  options.interrupt = watch.flag();
  options.progress = [&watch](const scenarios::RunProgress&) { watch.Poll(); };
  options.progress_interval_s = 0.2;
  RunResult result;
  std::string plot_remark;
  std::string folder_path;
  {
    py::gil_scoped_release release;
    if (to_folder) {
      scenarios::RunFolder folder(scenarios::RunFolderPath(run->scenario, out));
      result = scenarios::RunScenario(run->scenario, folder.Options(options));
      if (result.stop_reason != "interrupted") {
        plot_remark = folder.Commit(run->scenario, result);
        folder_path = folder.dir().string();
      }
    } else {
      result = scenarios::RunScenario(run->scenario, options);
    }
  }
  watch.RaiseIfInterrupted();
  PyRunResult p = Convert(result);
  if (!folder_path.empty()) p.out = py::str(folder_path);
  if (!plot_remark.empty()) {
    PyErr_WarnEx(PyExc_RuntimeWarning, ("swarm3d: " + plot_remark).c_str(), 1);
  }
  return p;
}

/// A batch's trials as arrays, variant-major and trial-minor like trials.csv.
struct PyBatchResult {
  std::vector<std::string> variants;  ///< labels ("" for the base)
  py::dict trials;                    ///< column → array (or list of str), one entry per trial
  std::vector<std::string> errors;    ///< per trial: "" or what the failed trial threw
  py::list stats;                     ///< per variant: {metric: {n, mean, sd, median, ...}}
  std::string table;                  ///< the table `swarm3d batch` prints
};

PyBatchResult Convert(const scenarios::BatchResult& b) {
  PyBatchResult p;
  for (const auto& v : b.variants) p.variants.push_back(v.label);
  const size_t n = b.trials.size();
  std::vector<int64_t> variant(n), trial(n), seed(n);
  std::vector<bool> ok(n);
  for (size_t t = 0; t < n; ++t) {
    const scenarios::TrialRecord& r = b.trials[t];
    variant[t] = static_cast<int64_t>(r.variant);
    trial[t] = static_cast<int64_t>(r.trial);
    seed[t] = static_cast<int64_t>(r.seed);
    ok[t] = r.ok;
    p.errors.push_back(r.error);
  }
  auto ints = [](const std::vector<int64_t>& xs) {
    return ScalarArray<int64_t>(xs, [](int64_t x) { return x; });
  };
  p.trials["variant"] = ints(variant);
  p.trials["trial"] = ints(trial);
  p.trials["seed"] = ints(seed);
  p.trials["ok"] = ReadOnlyArray<bool>({static_cast<py::ssize_t>(n)}, [&](bool* d) {
    for (size_t t = 0; t < n; ++t) d[t] = ok[t];
  });
  // the summary keys of the first trial that ran, in its order
  const controllers::Summary* first = nullptr;
  for (const auto& r : b.trials) {
    if (r.ok) {
      first = &r.summary;
      break;
    }
  }
  if (first != nullptr) {
    for (const auto& [key, prototype] : *first) {
      if (std::holds_alternative<std::string>(prototype)) {
        py::list texts;
        for (const auto& r : b.trials) {
          const controllers::SummaryValue* v = scenarios::FindEntry(r.summary, key);
          texts.append(v != nullptr && std::holds_alternative<std::string>(*v)
                           ? py::str(std::get<std::string>(*v))
                           : py::str(""));
        }
        p.trials[py::str(key)] = texts;
      } else if (std::holds_alternative<bool>(prototype)) {
        p.trials[py::str(key)] = ReadOnlyArray<bool>({static_cast<py::ssize_t>(n)}, [&](bool* d) {
          for (const auto& r : b.trials) {
            const controllers::SummaryValue* v = scenarios::FindEntry(r.summary, key);
            *d++ = r.ok && v != nullptr && std::holds_alternative<bool>(*v) && std::get<bool>(*v);
          }
        });
      } else if (!std::holds_alternative<std::vector<double>>(prototype)) {
        // numbers as floats; NaN where the trial failed (−1 "never" values are kept as they are)
        p.trials[py::str(key)] =
            ScalarArray<double>(b.trials, [&](const scenarios::TrialRecord& r) {
              const controllers::SummaryValue* v = scenarios::FindEntry(r.summary, key);
              double x = std::numeric_limits<double>::quiet_NaN();
              if (!r.ok || v == nullptr || !scenarios::NumericValue(*v, x)) {
                return std::numeric_limits<double>::quiet_NaN();
              }
              return x;
            });
      }
    }
  }
  const std::vector<scenarios::VariantSummary> summaries = scenarios::SummarizeBatch(b);
  for (const auto& s : summaries) {
    py::dict metrics;
    for (const auto& m : s.metrics) {
      py::dict d;
      d["n"] = m.stats.n;
      d["mean"] = m.stats.mean;
      d["sd"] = m.stats.sd;
      d["median"] = m.stats.median;
      d["min"] = m.stats.min;
      d["max"] = m.stats.max;
      d["ci95"] = py::make_tuple(m.stats.ci95_low, m.stats.ci95_high);
      metrics[py::str(m.metric)] = d;
    }
    py::dict variant_stats;
    variant_stats["label"] = s.label;
    variant_stats["trials"] = s.trials;
    variant_stats["failures"] = s.failures;
    variant_stats["successes"] = s.successes;
    variant_stats["metrics"] = metrics;
    p.stats.append(variant_stats);
  }
  p.table = scenarios::BatchTable(summaries);
  return p;
}

PyBatchResult Batch(const PyScenario& s, uint64_t trials, unsigned jobs, unsigned threads,
                    const std::vector<std::string>& vary) {
  if (trials == 0) throw py::value_error("trials: must be >= 1 (got 0)");
  if (jobs == 0) throw py::value_error("jobs: must be >= 1 (got 0)");
  if (threads == 0) throw py::value_error("threads: must be >= 1 (got 0)");
  scenarios::BatchSpec spec;
  spec.path = s.path;
  spec.sets = s.sets;
  spec.variants = scenarios::ExpandVariants(vary);
  spec.trials = trials;
  spec.jobs = jobs;
  spec.threads = threads;
  SignalWatch watch;
  spec.interrupt = watch.flag();
  spec.progress = [&watch](size_t, size_t, double) { watch.Poll(); };
  scenarios::BatchResult result;
  {
    py::gil_scoped_release release;
    result = scenarios::RunBatch(spec);
  }
  watch.RaiseIfInterrupted();
  return Convert(result);
}

}  // namespace

py::object ToPython(const controllers::SummaryValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

py::dict SummaryDict(const controllers::Summary& summary) {
  py::dict d;
  for (const auto& [key, value] : summary) d[py::str(key)] = ToPython(value);
  return d;
}

py::dict MetricsDict(const std::vector<std::string>& columns,
                     const std::vector<std::vector<double>>& rows) {
  py::dict d;
  for (size_t c = 0; c < columns.size(); ++c) {
    d[py::str(columns[c])] = ScalarArray<double>(
        rows, [c](const std::vector<double>& row) { return c < row.size() ? row[c] : 0.0; });
  }
  return d;
}

void BindRun(py::module_& m) {
  py::register_exception<scenarios::LoadError>(m, "LoadError", PyExc_ValueError);
  py::register_exception<scenarios::UsageError>(m, "UsageError", PyExc_ValueError);

  py::class_<PyScenario>(m, "Scenario", "A validated scenario (swarm3d.load makes one).")
      .def_readonly("path", &PyScenario::path)
      .def_readonly("sets", &PyScenario::sets, "the key=value overrides it was loaded with")
      .def_readonly("warnings", &PyScenario::warnings)
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario.name; })
      .def_property_readonly("algorithm",
                             [](const PyScenario& s) { return s.scenario.algorithm.name; })
      .def_property_readonly("seed", [](const PyScenario& s) { return s.scenario.world.seed; })
      .def_property_readonly("trial", [](const PyScenario& s) { return s.scenario.world.trial; })
      .def_property_readonly("vehicle_count",
                             [](const PyScenario& s) { return s.scenario.world.vehicle_count; })
      .def_property_readonly("dt_s", [](const PyScenario& s) { return s.scenario.world.dt_s; })
      .def_property_readonly("profile",
                             [](const PyScenario& s) { return s.scenario.world.profile.name; })
      .def_property_readonly("region",
                             [](const PyScenario& s) {
                               const engine::Box& b = s.scenario.world.region;
                               return py::make_tuple(ToArray(b.min), ToArray(b.max));
                             })
      .def_property_readonly("sensing_range_m",
                             [](const PyScenario& s) { return s.scenario.world.sensing.range_m; })
      .def_property_readonly("comm_range_m",
                             [](const PyScenario& s) { return s.scenario.world.comms.range_m; })
      .def("__repr__", [](const PyScenario& s) {
        return "<swarm3d.Scenario " + s.scenario.name + " (" + s.scenario.algorithm.name + ", " +
               std::to_string(s.scenario.world.vehicle_count) + " vehicles, seed " +
               std::to_string(s.scenario.world.seed) + ")>";
      });

  py::class_<PyRunResult>(m, "Result", "What a run produced (swarm3d.run, World.finish).")
      .def_readonly("summary", &PyRunResult::summary, "summary.json's entries, in order")
      .def_readonly("metrics", &PyRunResult::metrics, "metrics.csv: column -> float array")
      .def_readonly("columns", &PyRunResult::columns)
      .def_readonly("state_hash", &PyRunResult::state_hash)
      .def_readonly("stop_reason", &PyRunResult::stop_reason)
      .def_readonly("success", &PyRunResult::success)
      .def_readonly("rounds", &PyRunResult::rounds)
      .def_readonly("sim_time_s", &PyRunResult::sim_time_s)
      .def_readonly("wall_time_s", &PyRunResult::wall_time_s)
      .def_readonly("frames_written", &PyRunResult::frames_written)
      .def_readonly("out", &PyRunResult::out, "the folder written, or None")
      .def_readonly("video_message", &PyRunResult::video_message)
      .def("__repr__", [](const PyRunResult& r) {
        return "<swarm3d.Result success=" + std::string(r.success ? "True" : "False") +
               " rounds=" + std::to_string(r.rounds) + " stop_reason=" + r.stop_reason + ">";
      });

  py::class_<PyBatchResult>(m, "BatchResult", "A batch's trials (swarm3d.batch).")
      .def_readonly("variants", &PyBatchResult::variants)
      .def_readonly("trials", &PyBatchResult::trials,
                    "column -> one value per trial (variant-major): arrays, lists for text")
      .def_readonly("errors", &PyBatchResult::errors)
      .def_readonly("stats", &PyBatchResult::stats)
      .def_readonly("table", &PyBatchResult::table);

  m.def("_load", &Load, py::arg("path"), py::arg("sets"));
  m.def("_run", &Run, py::arg("scenario"), py::arg("out"), py::arg("frames"), py::arg("threads"));
  m.def("_batch", &Batch, py::arg("scenario"), py::arg("trials"), py::arg("jobs"),
        py::arg("threads"), py::arg("vary"));
}

py::object ResultObject(const scenarios::RunResult& result) { return py::cast(Convert(result)); }

}  // namespace swarm3d::python
