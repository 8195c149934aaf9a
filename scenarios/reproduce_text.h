// What the experiment files of `swarm3d reproduce` share (scenarios/reproduce_cases.cpp, chapters
// 2, 3 and 6; scenarios/reproduce_levy_cases.cpp, chapters 4 and 5): the wording of remarks built
// from measured rows, and the constructors of each chapter's experiments.
#pragma once

#include <string>
#include <vector>

#include "scenarios/reproduce_cases.h"

namespace swarm3d::scenarios::reproduce {

/// A statistic with data.
inline bool Known(const Stats& s) { return s.n > 0; }
/// x inside the 95 % interval of s (at least two trials).
inline bool Inside(const Stats& s, double x) {
  return s.n >= 2 && x >= s.ci95_low && x <= s.ci95_high;
}
/// The 95 % intervals of a and b overlap: the trials do not tell them apart.
bool Overlap(const Stats& a, const Stats& b);
/// "12.3 % [4.5, 20.1]".
std::string Percent(const Interval& d);
/// "48/50": successful trials over trials.
std::string Successes(const RowResult& r);
/// The rows ordered by the mean of one statistic, rows without data last.
std::vector<const RowResult*> Order(const std::vector<RowResult>& rows, Stats RowResult::*which);
/// "a < b < c" from the rows' labels.
std::string Join(const std::vector<const RowResult*>& order);
/// Our order by mean steps beside the thesis's, and which neighbours in ours overlap.
std::string OrderRemark(const std::vector<RowResult>& rows);
/// Each row's mean steps against the thesis's figure, and whether it is inside our interval.
std::string VersusThesis(const std::vector<RowResult>& rows);

/// What the table's trials kept, from their summaries: vehicle contacts, the closest gap, rounds
/// ended by their timeout and, for searches, how many ended on one agreed grid.
std::string KeptRemark(const std::vector<RowResult>& rows);

/// A search experiment counted as the thesis counts it: search steps after the consensus to the
/// union of first sightings, and the simulated seconds to find all.
Experiment SearchExperiment(std::string id, std::string title, std::string claim,
                            std::string extra_key = "stop_correct",
                            std::string extra_header = "stop correct");

// chapters 4 and 5 (scenarios/reproduce_levy_cases.cpp)
Experiment LevyMethodsExperiment();
Experiment LevyReadingsExperiment();
Experiment ClusteredExperiment(bool by_vehicles);
Experiment MovingExperiment();

}  // namespace swarm3d::scenarios::reproduce
