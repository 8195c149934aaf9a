// The entries of a run's summary.json: a key and a bool, integer, number, text or list of numbers.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace swarm3d::controllers {

using SummaryValue = std::variant<bool, int64_t, double, std::string, std::vector<double>>;
/// Summary entries, in order.
using Summary = std::vector<std::pair<std::string, SummaryValue>>;

}  // namespace swarm3d::controllers
