// Maps a scenario's `algorithm:` name to its parameter schema and factory.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "controllers/algorithm.h"
#include "controllers/params.h"

namespace swarm3d::controllers {

struct AlgorithmInfo {
  std::string name;
  std::string doc;  ///< one line for `swarm3d algorithms`
  std::vector<ParamSpec> params;
  /// Builds the algorithm; throws ParamError for a parameter that is wrong in context.
  std::function<std::unique_ptr<Algorithm>(const ParamSet&, const RunContext&)> make;
  /// Remarks on parameters legal but doubtful in context (the loader's warnings); may be empty.
  std::function<std::vector<ParamWarning>(const ParamSet&, const RunContext&)> remarks;
};

/// Every algorithm swarm3d knows, in a fixed order.
const std::vector<AlgorithmInfo>& Algorithms();
/// The algorithm of that name, or nullptr.
const AlgorithmInfo* FindAlgorithm(std::string_view name);

}  // namespace swarm3d::controllers
