#include "controllers/registry.h"

#include "controllers/coverage.h"
#include "controllers/formation.h"
#include "controllers/grid_search.h"
#include "controllers/levy_search.h"
#include "controllers/rendezvous.h"
#include "controllers/shape_formation.h"

namespace swarm3d::controllers {

const std::vector<AlgorithmInfo>& Algorithms() {
  // one line per algorithm family, in the order `swarm3d algorithms` lists them
  static const std::vector<AlgorithmInfo> kAlgorithms = {
      RendezvousAlgorithmInfo(),
      FormationAlgorithmInfo(),
      GridSearchAlgorithmInfo(),
      LevySearchAlgorithmInfo(),
      CoverageAlgorithmInfo(),
      ShapeAlgorithmInfo(),
  };
  return kAlgorithms;
}

const AlgorithmInfo* FindAlgorithm(std::string_view name) {
  for (const AlgorithmInfo& info : Algorithms()) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

}  // namespace swarm3d::controllers
