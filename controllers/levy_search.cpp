// Grid-based Lévy flight (ch. 4 steps 1–4, eqs. law1–law2) and its three baselines.
#include "controllers/levy_search.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace swarm3d::controllers {

namespace {

}  // namespace

LevySearchAgent::LevySearchAgent(const SearchConfig& config, LevyMethod method,
                                 const LevyStepParams& step)
    : SearchAgent(config), method_(method), step_(step) {}

double LevySearchAgent::DrawLength() {
  if (method_ == LevyMethod::kGridNormal)
    return rng_.Normal(step_.normal_mean_m, step_.normal_sd_m);
  // step 2: p(l) ∝ l^−α for l ≥ l_min (the approximated Lévy law of ch. 4)
  return rng_.PowerLaw(step_.l_min_m, step_.alpha);
}

void LevySearchAgent::PickNextGoal(const Vec3& from) {
  const bool on_grid = method_ != LevyMethod::kLevy;
  const Vec3 start_m = on_grid ? lattice_.Position(current_) : from;
  // prefer_unvisited: the last step that landed on a visited vertex, taken if no draw finds a
  // vertex the agent does not know visited
  std::optional<VertexIndex> visited_fallback;
  for (uint32_t attempt = 0; attempt < step_.max_redraws; ++attempt) {
    // step 1: a direction uniform on the sphere
    const Vec3 direction = rng_.UnitSphere();
    const double length_m = DrawLength();
    const Vec3 end_m = start_m + direction * length_m;
    // a step that leaves the region, or a normal draw below zero, is rejected and redrawn
    if (length_m <= 0.0 || !(on_grid ? context_.region.Contains(end_m) : InsideRegion(end_m))) {
      ++redraws_;
      continue;
    }
    if (!on_grid) {
      goal_m_ = end_m;
      return;
    }
    // step 3: the grid vertex nearest the endpoint; a step that does not move is redrawn
    const VertexIndex v = lattice_.Nearest(end_m);
    const std::optional<size_t> index = RegionIndex(VertexKey(v));
    if (v == current_ || !index) {
      ++redraws_;
      continue;
    }
    if (step_.prefer_unvisited && visited(*index)) {
      ++visited_redraws_;
      visited_fallback = v;
      continue;
    }
    current_ = v;
    goal_m_ = GoalFor(v);
    return;
  }
  if (visited_fallback) {
    current_ = *visited_fallback;
    goal_m_ = GoalFor(current_);
  }
  // else every draw was rejected: stay put this round
}

bool ParseLevyMethod(std::string_view name, LevyMethod& method) {
  constexpr std::pair<std::string_view, LevyMethod> kNames[] = {
      {"grid_levy", LevyMethod::kGridLevy},
      {"levy", LevyMethod::kLevy},
      {"grid_normal", LevyMethod::kGridNormal},
      {"neighbouring", LevyMethod::kNeighbouring},
  };
  for (const auto& [known, value] : kNames) {
    if (name == known) {
      method = value;
      return true;
    }
  }
  return false;
}

AlgorithmInfo LevySearchAlgorithmInfo() {
  AlgorithmInfo info;
  info.name = "levy_search";
  info.doc = "ch. 4-5 Lévy flight search: grid_levy, levy (no grid), grid_normal, neighbouring";
  ParamSpec method_spec =
      Spec("method", ParamKind::kChoice, std::string("grid_levy"),
           "grid_levy | levy (continuous) | grid_normal | neighbouring (ch. 3)");
  method_spec.choices = {"grid_levy", "levy", "grid_normal", "neighbouring"};
  info.params.push_back(method_spec);
  for (const ParamSpec& s : SearchGridParams()) info.params.push_back(s);
  ParamSpec alpha = Spec("alpha", ParamKind::kNumber, 2.0, "power-law exponent α of p(l) ∝ l^-α");
  alpha.min = 1.0;
  alpha.min_exclusive = true;
  alpha.max = 3.0;
  info.params.push_back(alpha);
  ParamSpec l_min =
      Spec("l_min_m", ParamKind::kNumber, 10.0, "smallest power-law step length l_min, m");
  l_min.min = 0.0;
  l_min.min_exclusive = true;
  info.params.push_back(l_min);
  ParamSpec mean =
      Spec("normal_mean_m", ParamKind::kNumber, 20.0, "grid_normal: mean step length, m");
  mean.min = 0.0;
  mean.min_exclusive = true;
  info.params.push_back(mean);
  ParamSpec sd = Spec("normal_sd_m", ParamKind::kNumber, 10.0, "grid_normal: step-length sd, m");
  sd.min = 0.0;
  info.params.push_back(sd);
  ParamSpec redraws = Spec("max_redraws", ParamKind::kInt, int64_t{100},
                           "steps drawn per round before an agent whose steps all leave stays put");
  redraws.min = 1;
  info.params.push_back(redraws);
  info.params.push_back(Spec("prefer_unvisited", ParamKind::kBool, false,
                             "grid_levy, grid_normal: redraw steps that land on a vertex known "
                             "visited (up to max_redraws), the chapter's reading of law1"));

  info.make = [](const ParamSet& params, const RunContext& run) -> std::unique_ptr<Algorithm> {
    LevyMethod method = LevyMethod::kGridLevy;
    if (!ParseLevyMethod(params.Choice("method"), method)) {
      throw ParamError("method", "unknown method '" + params.Choice("method") + "'");
    }
    // eq. law2: every variant stops when the agent knows all targets are found
    SearchConfig config = SearchConfigFrom(params, run);
    config.stop_rule = StopRule::kKnownCount;
    config.use_grid = method != LevyMethod::kLevy;
    config.share_visited = method == LevyMethod::kNeighbouring;
    LevyStepParams step;
    step.alpha = params.Number("alpha");
    step.l_min_m = params.Number("l_min_m");
    step.normal_mean_m = params.Number("normal_mean_m");
    step.normal_sd_m = params.Number("normal_sd_m");
    step.max_redraws = static_cast<uint32_t>(params.Int("max_redraws"));
    step.prefer_unvisited = params.Bool("prefer_unvisited");
    SearchAlgorithm::AgentFactory factory;
    if (method == LevyMethod::kNeighbouring) {
      factory = [config](VehicleId) -> std::unique_ptr<SearchAgent> {
        return std::make_unique<GridSearchAgent>(config);
      };
    } else {
      factory = [config, method, step](VehicleId) -> std::unique_ptr<SearchAgent> {
        return std::make_unique<LevySearchAgent>(config, method, step);
      };
    }
    Summary labels = SearchLabels(config, params.Choice("method"));
    labels.emplace_back("prefer_unvisited", step.prefer_unvisited);
    return std::make_unique<SearchAlgorithm>(run, factory, std::move(labels));
  };
  info.remarks = [](const ParamSet&, const RunContext& run) { return KnownCountRemarks(run); };
  return info;
}

}  // namespace swarm3d::controllers
