// Grid-based Lévy flight search (thesis ch. 4–5) and its baselines: continuous Lévy flight,
// grid-based normal step lengths, and the ch. 3 neighbouring search (the GridSearchAgent).
#pragma once

#include <cstdint>
#include <string_view>

#include "controllers/grid_search.h"

namespace swarm3d::controllers {

enum class LevyMethod {
  kGridLevy,      ///< power-law step, nearest grid vertex of the endpoint (eq. law1)
  kLevy,          ///< power-law step to the endpoint itself, no grid
  kGridNormal,    ///< normal step length, nearest grid vertex
  kNeighbouring,  ///< the ch. 3 search (unvisited neighbour vertices first)
};

/// Step-length law of a Lévy agent.
struct LevyStepParams {
  double alpha = 2.0;     ///< p(l) ∝ l^−α, 1 < α ≤ 3
  double l_min_m = 10.0;  ///< smallest power-law step
  double normal_mean_m = 20.0;
  double normal_sd_m = 10.0;
  uint32_t max_redraws = 100;  ///< steps drawn per round before the agent stays put
  /// on a grid: a step that lands on a vertex the agent knows visited is redrawn, up to
  /// max_redraws times, before the last such step is taken (the chapter's reading of law1: the
  /// sensors "randomly move to visit unvisited vertices")
  bool prefer_unvisited = false;
};

/// Ch. 4 steps 1–3: a direction uniform on the sphere, a step length from the law, the nearest
/// vertex of the endpoint (or the endpoint itself); redraws steps that leave the region.
class LevySearchAgent : public SearchAgent {
 public:
  LevySearchAgent(const SearchConfig& config, LevyMethod method, const LevyStepParams& step);

  /// Steps drawn and rejected so far (left the region, or landed on the current vertex).
  uint64_t redraws() const { return redraws_; }
  /// Steps redrawn because they landed on a visited vertex (prefer_unvisited).
  uint64_t visited_redraws() const { return visited_redraws_; }

 protected:
  void PickNextGoal(const Vec3& from) override;

 private:
  double DrawLength();

  LevyMethod method_;
  LevyStepParams step_;
  uint64_t redraws_ = 0;
  uint64_t visited_redraws_ = 0;
};

bool ParseLevyMethod(std::string_view name, LevyMethod& method);

/// The "levy_search" algorithm of the registry.
AlgorithmInfo LevySearchAlgorithmInfo();

}  // namespace swarm3d::controllers
