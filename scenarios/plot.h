// Plots with gnuplot: a run's headline metric over rounds or time (metrics.png) and a batch's
// headline figure across its trials (trials.png), plus the helpers reproduce's plots share.
#pragma once

#include <filesystem>
#include <string>

#include "scenarios/batch.h"
#include "scenarios/runner.h"

namespace swarm3d::scenarios {

/// True when gnuplot is on PATH.
bool HaveGnuplot();
/// Runs a gnuplot script in its own folder (the files it names are relative to it); "" on
/// success, else what went wrong (its log is kept beside it).
std::string RunGnuplot(const std::filesystem::path& script);
/// Text as a gnuplot single-quoted string ('it''s').
std::string GnuplotQuote(const std::string& text);

/// Writes png: the run's headline metric (RunResult::headline) over rounds or simulated time,
/// titled with the scenario, seed, trial and outcome. "" on success, else why there is no plot.
/// Its scratch files live beside png and are removed.
std::string PlotRun(const RunResult& run, const std::string& scenario_name,
                    const std::filesystem::path& png);

/// Writes png: per variant, the share of trials whose headline summary figure is at most x (an
/// empirical distribution; trials where it never happened are counted in the legend). "" on
/// success, else why there is no plot.
std::string PlotTrials(const BatchResult& batch, const std::filesystem::path& png);

}  // namespace swarm3d::scenarios
