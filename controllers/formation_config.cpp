#include "controllers/formation_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

namespace swarm3d::controllers {

using engine::Vec3;

namespace {

bool IsWholeIndex(double v, uint32_t n) {
  return v >= 0.0 && v < static_cast<double>(n) && std::floor(v) == v;
}

}  // namespace

FormationFrame FormationFrame::FromHeading(double yaw_rad, double pitch_rad) {
  FormationFrame f;
  f.x = engine::Centreline(yaw_rad, pitch_rad);
  f.y = {-std::sin(yaw_rad), std::cos(yaw_rad), 0.0};
  f.z = engine::Cross(f.x, f.y);
  return f;
}

std::vector<Vec3> LineSlots(uint32_t n, double spacing_m) {
  std::vector<Vec3> slots;
  const double mid = 0.5 * (static_cast<double>(n) - 1.0);
  for (uint32_t i = 0; i < n; ++i) slots.push_back({0.0, (i - mid) * spacing_m, 0.0});
  return slots;
}

std::vector<Vec3> TetrahedronSlots(double edge_m) {
  // base triangle of circumradius a/√3 a quarter height below the centroid, apex above it
  const double height = edge_m * std::sqrt(2.0 / 3.0);
  const double base_r = edge_m / std::sqrt(3.0);
  constexpr double kTwoPi = 6.28318530717958647692;
  std::vector<Vec3> slots;
  for (int k = 0; k < 3; ++k) {
    const double a = kTwoPi * k / 3.0;
    slots.push_back({base_r * std::cos(a), base_r * std::sin(a), -0.25 * height});
  }
  slots.push_back({0.0, 0.0, 0.75 * height});
  return slots;
}

std::vector<Vec3> RandomSlots(uint32_t n, double min_spacing_m, double extent_m, engine::Rng& rng) {
  constexpr int kAttemptsPerSlot = 10000;
  const double h = 0.5 * extent_m;
  const engine::Box box{{-h, -h, -h}, {h, h, h}};
  std::vector<Vec3> slots;
  for (uint32_t i = 0; i < n; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerSlot && !placed; ++attempt) {
      const Vec3 p = rng.InBox(box);
      placed = std::all_of(slots.begin(), slots.end(),
                           [&](const Vec3& q) { return engine::Distance(p, q) >= min_spacing_m; });
      if (placed) slots.push_back(p);
    }
    if (!placed) return {};
  }
  return slots;
}

std::vector<SlotEdge> EdgesWithin(const std::vector<Vec3>& slots_m, double radius_m) {
  std::vector<SlotEdge> edges;
  const auto n = static_cast<uint32_t>(slots_m.size());
  for (uint32_t i = 0; i < n; ++i) {
    for (uint32_t j = i + 1; j < n; ++j) {
      if (engine::Distance(slots_m[i], slots_m[j]) < radius_m) edges.emplace_back(i, j);
    }
  }
  return edges;
}

double ConnectingRadius(const std::vector<Vec3>& slots_m) {
  // prim's minimum spanning tree; its longest edge is the bottleneck distance
  const size_t n = slots_m.size();
  if (n < 2) return 0.0;
  std::vector<double> best(n, std::numeric_limits<double>::infinity());
  std::vector<bool> in_tree(n, false);
  best[0] = 0.0;
  double longest = 0.0;
  for (size_t step = 0; step < n; ++step) {
    size_t u = n;
    for (size_t v = 0; v < n; ++v) {
      if (!in_tree[v] && (u == n || best[v] < best[u])) u = v;
    }
    in_tree[u] = true;
    longest = std::max(longest, best[u]);
    for (size_t v = 0; v < n; ++v) {
      if (!in_tree[v]) best[v] = std::min(best[v], engine::Distance(slots_m[u], slots_m[v]));
    }
  }
  return longest * (1.0 + 1e-9) + 1e-9;
}

bool IsConnected(uint32_t n, const std::vector<SlotEdge>& edges) {
  if (n <= 1) return true;
  std::vector<uint32_t> parent(n);
  for (uint32_t i = 0; i < n; ++i) parent[i] = i;
  auto find = [&](uint32_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  uint32_t components = n;
  for (const auto& [a, b] : edges) {
    const uint32_t ra = find(a), rb = find(b);
    if (ra != rb) {
      parent[ra] = rb;
      --components;
    }
  }
  return components == 1;
}

bool IsPermutation(const std::vector<uint32_t>& slot_of, uint32_t n) {
  if (slot_of.size() != n) return false;
  std::vector<bool> taken(n, false);
  for (uint32_t s : slot_of) {
    if (s >= n || taken[s]) return false;
    taken[s] = true;
  }
  return true;
}

std::vector<ParamSpec> FormationConfigParams() {
  std::vector<ParamSpec> specs;
  specs.push_back(NumberSpec("configuration", ParamKind::kChoice, std::string("edge"),
                             "the configuration C: edge (a line abreast), tetrahedron (regular, "
                             "4), random, or list"));
  specs.back().choices = {"edge", "tetrahedron", "random", "list"};
  specs.push_back(NumberSpec("slots", ParamKind::kNumberList, std::vector<double>{},
                             "configuration list: X_1, Y_1, Z_1, X_2, ... (3n numbers, m, "
                             "formation frame)"));
  specs.push_back(NumberSpec("spacing_m", ParamKind::kNumber, 30.0,
                             "edge: slot spacing; tetrahedron: edge length; random: minimum "
                             "spacing (m)",
                             0.0, true));
  specs.push_back(NumberSpec("random_extent_m", ParamKind::kNumber, 0.0,
                             "random: side of the cube the slots are drawn in (0 = "
                             "2·spacing·n^(1/3))",
                             0.0));
  specs.push_back(NumberSpec("graph_edges", ParamKind::kNumberList, std::vector<double>{},
                             "configuration graph g as slot index pairs i, j, ... (empty = "
                             "derived from graph_radius_m)"));
  specs.push_back(NumberSpec("graph_radius_m", ParamKind::kNumber, 0.0,
                             "g links slots closer than this (0 = the smallest radius that "
                             "connects g)",
                             0.0));
  return specs;
}

FormationConfig BuildFormationConfig(const ParamSet& params, uint32_t n, uint64_t seed,
                                     uint64_t trial) {
  FormationConfig config;
  const std::string& kind = params.Choice("configuration");
  const double spacing_m = params.Number("spacing_m");

  // the slots of C
  if (kind == "edge") {
    config.slots_m = LineSlots(n, spacing_m);
  } else if (kind == "tetrahedron") {
    if (n != 4)
      throw ParamError("configuration", FormatNumbers("tetrahedron needs 4 vehicles (got %g)", n));
    config.slots_m = TetrahedronSlots(spacing_m);
  } else if (kind == "random") {
    const double extent_param = params.Number("random_extent_m");
    const double extent_m =
        extent_param > 0.0 ? extent_param : 2.0 * spacing_m * std::cbrt(static_cast<double>(n));
    engine::Rng rng(seed, trial, engine::StreamKind::kScenario, 0);
    config.slots_m = RandomSlots(n, spacing_m, extent_m, rng);
    if (config.slots_m.size() != n) {
      throw ParamError(
          "random_extent_m",
          FormatNumbers("cannot fit the slots %g m apart in a cube of side %g m", spacing_m, extent_m));
    }
  } else {
    const std::vector<double>& list = params.List("slots");
    if (list.size() != 3u * n) {
      throw ParamError("slots", FormatNumbers("needs 3·n = %g numbers (got %g)", 3.0 * n,
                                       static_cast<double>(list.size())));
    }
    for (uint32_t i = 0; i < n; ++i) {
      config.slots_m.push_back({list[3 * i], list[3 * i + 1], list[3 * i + 2]});
    }
  }

  // the configuration graph g
  const std::vector<double>& edge_list = params.List("graph_edges");
  const char* graph_key = "graph_radius_m";
  if (!edge_list.empty()) {
    graph_key = "graph_edges";
    if (edge_list.size() % 2 != 0) {
      throw ParamError("graph_edges", "needs pairs of slot indices (got an odd count)");
    }
    for (size_t k = 0; k < edge_list.size(); k += 2) {
      const double a = edge_list[k], b = edge_list[k + 1];
      if (!IsWholeIndex(a, n) || !IsWholeIndex(b, n) || a == b) {
        throw ParamError("graph_edges",
                         FormatNumbers("edge (%g, %g) needs two different slot indices in [0, n)", a, b));
      }
      const auto i = static_cast<uint32_t>(std::min(a, b)),
                 j = static_cast<uint32_t>(std::max(a, b));
      config.edges.emplace_back(i, j);
    }
    std::sort(config.edges.begin(), config.edges.end());
    config.edges.erase(std::unique(config.edges.begin(), config.edges.end()), config.edges.end());
  } else {
    const double radius_param = params.Number("graph_radius_m");
    config.edges = EdgesWithin(
        config.slots_m, radius_param > 0.0 ? radius_param : ConnectingRadius(config.slots_m));
  }
  if (!IsConnected(n, config.edges)) {
    throw ParamError(graph_key, "the configuration graph g is not connected");
  }
  config.adjacency.assign(n, {});
  for (const auto& [i, j] : config.edges) {
    config.adjacency[i].push_back(j);
    config.adjacency[j].push_back(i);
  }
  for (auto& list : config.adjacency) std::sort(list.begin(), list.end());
  return config;
}

}  // namespace swarm3d::controllers
