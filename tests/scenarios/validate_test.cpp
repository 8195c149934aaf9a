// The loader's physics-aware checks (scenarios/validate.cpp, controllers/grid_checks.cpp and the
// algorithms' remarks): each case of issue 13's "nonsense accepted as success" list, on the
// shipped scenarios as a user would change them with --set.
#include "scenarios/validate.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenarios/loader.h"

namespace swarm3d::scenarios {
namespace {

std::string ScenarioPath(const std::string& file) {
  const char* root = std::getenv("SWARM3D_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("SWARM3D_SOURCE_DIR is not set (run via ctest)");
  return std::string(root) + "/scenarios/" + file;
}

/// The one-line LoadError of the shipped scenario with sets, or "" when it loads.
std::string ErrorOf(const std::string& file, const std::vector<std::string>& sets,
                    Warnings* warnings = nullptr) {
  Warnings ignored;
  try {
    LoadScenarioFile(ScenarioPath(file), sets, warnings != nullptr ? warnings : &ignored);
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

/// The warnings of loading it (it must load).
std::string WarningsOf(const std::string& file, const std::vector<std::string>& sets) {
  Warnings warnings;
  EXPECT_EQ(ErrorOf(file, sets, &warnings), "");
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  return all;
}

const char kCoverage[] = "coverage_truncated_octahedron.yaml";

TEST(Validate, EveryShippedScenarioLoadsWithoutAnError) {
  for (const char* file : {kCoverage, "rendezvous.yaml", "formation_tetrahedron_4.yaml",
                           "search_cube.yaml", "shape_sphere.yaml", "levy_sparse.yaml"}) {
    EXPECT_EQ(ErrorOf(file, {}), "") << file;
  }
}

TEST(Validate, RefusesAGridOfOneVertexPerAxis) {
  // R_s = 1000 m over a 66 m region: one vertex, 120 vehicles on it, "success"
  const std::string e = ErrorOf(kCoverage, {"sensing.range=1000", "comms.range=3000"});
  EXPECT_NE(e.find(":<--set>: sensing.range: "), std::string::npos) << e;
  EXPECT_NE(e.find("fewer than two fit inside the region"), std::string::npos) << e;
  EXPECT_NE(ErrorOf("search_cube.yaml", {"sensing.range=1000"}).find("sensing.range"),
            std::string::npos);
  EXPECT_NE(ErrorOf("shape_sphere.yaml", {"sensing.range=1000"}).find("sensing.range"),
            std::string::npos);
}

TEST(Validate, RefusesAGridOverTheVertexLimitAndTheLimitCanBeRaised) {
  // a 2 km cube at R_s = 10 m: about 4e6 vertices
  const std::string e = ErrorOf(kCoverage, {"region.size=[2000, 2000, 2000]"});
  EXPECT_NE(e.find("sensing.range: the truncated_octahedron grid of R_s = 10 m has about"),
            std::string::npos) << e;
  EXPECT_NE(e.find("limits.grid_vertices = 1e+06"), std::string::npos) << e;
  // about 1.2e4 vertices at R_s = 2 m: under the default, over a limit of 1000
  EXPECT_EQ(ErrorOf(kCoverage, {"sensing.range=2", "comms.range=6"}), "");
  EXPECT_NE(ErrorOf(kCoverage, {"sensing.range=2", "comms.range=6", "limits.grid_vertices=1000"})
                .find("more than limits.grid_vertices = 1e+03"),
            std::string::npos);
}

// found by tests/fuzz: a sphere of radius 4e9 m enumerated its bounding ball's vertices for ever
TEST(Validate, RefusesAShapeLargerThanTheRegion) {
  const std::string e = ErrorOf("shape_sphere.yaml", {"algorithm.radius_m=4294967296"});
  EXPECT_NE(e.find("algorithm.shape: the sphere reaches"), std::string::npos) << e;
  EXPECT_NE(e.find("beyond the region"), std::string::npos) << e;
}

TEST(Validate, RefusesVehiclesThatCannotGetGoingWithinTheRun) {
  const std::string e = ErrorOf("rendezvous.yaml", {"vehicles.a_max=1e-300"});
  EXPECT_NE(e.find(":<--set>: vehicles.a_max: reaching v_max takes"), std::string::npos) << e;
}

TEST(Validate, RefusesVehiclesThatCrossTheSafetyDistanceInOneTick) {
  // v_max = 1e308 used to kill every link silently
  std::string e = ErrorOf("rendezvous.yaml", {"vehicles.v_max=1e308"});
  EXPECT_NE(e.find(":<--set>: vehicles.v_max: at v_max = 1e+308 m/s"), std::string::npos) << e;
  e = ErrorOf("formation_tetrahedron_4.yaml", {"dt=1"});
  EXPECT_NE(e.find(":<--set>: dt: at v_max = 8 m/s a vehicle moves 8 m a tick"),
            std::string::npos) << e;
  EXPECT_NE(ErrorOf("rendezvous.yaml", {"vehicles.r_max=1e9"}).find("vehicles.r_max: turns"),
            std::string::npos);
}

TEST(Validate, FormationRefusesACommPeriodBelowTheTick) {
  // formation accepted dt = 1 with comm_period 0.01 (rendezvous refused it)
  const std::string e = ErrorOf("formation_tetrahedron_4.yaml", {"dt=0.05"});
  EXPECT_NE(e.find("algorithm.comm_period: must be at least the time step dt = 0.05 s"),
            std::string::npos) << e;
}

TEST(Validate, RefusesAPlacementThatCannotExistAtLoad) {
  // failed at run time with exit 1 and no line
  const std::string e = ErrorOf("search_cube.yaml", {"region.size=[5,5,5]"});
  EXPECT_NE(e.find("vehicles.placement.min_spacing: 6 vehicles 4 m apart do not fit"),
            std::string::npos) << e;
}

TEST(Validate, RefusesAConnectedPlacementThatCannotBeDrawnAndWarnsPastTheRange) {
  // within 4.001 m of another but 4 m from every other: a shell too thin to be hit
  const std::string e = ErrorOf("search_comm_range.yaml",
                                {"vehicles.placement.connected_within=4.001"});
  EXPECT_NE(e.find("vehicles.placement.connected_within: no vehicle 4 m from the others and "
                   "within 4.001 m of one of them could be drawn"),
            std::string::npos)
      << e;
  // connected at 20 m but hearing only 10 m: the network may start split
  EXPECT_NE(WarningsOf("search_comm_range.yaml", {"comms.range=10"})
                .find("vehicles.placement.connected_within: 20 m is more than comms.range = 10 m"),
            std::string::npos);
}

TEST(Validate, RefusesRunsOfMoreTicksThanCountOrTheWorkLimit) {
  // max_seconds 1e18 "meant as no limit" ran one tick and exited 0
  std::string e = ErrorOf("rendezvous.yaml", {"stop.max_seconds=1e18"});
  EXPECT_NE(e.find("stop.max_seconds: 1e+18 s is 1e+20 ticks"), std::string::npos) << e;
  e = ErrorOf("rendezvous.yaml", {"stop.max_seconds=1e9", "stop.max_rounds=10"});
  EXPECT_NE(e.find("vehicle-ticks, more than limits.vehicle_ticks = 1e+10"), std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf("rendezvous.yaml",
                    {"stop.max_seconds=1e9", "stop.max_rounds=10", "limits.vehicle_ticks=0"}),
            "");
}

TEST(Validate, WarnsOfGoalsMetBeforeAnythingMoves) {
  EXPECT_NE(WarningsOf("rendezvous.yaml", {"algorithm.meet_radius_m=1e9"})
                .find("warning: algorithm.meet_radius_m: 1e+09 m holds the whole placement box"),
            std::string::npos);
  EXPECT_NE(WarningsOf("formation_tetrahedron_4.yaml", {"algorithm.tolerance_m=1e308"})
                .find("warning: algorithm.tolerance_m: 1e+308 m is more than any pair error"),
            std::string::npos);
  EXPECT_NE(WarningsOf("search_cube.yaml", {"targets.static.count=0"})
                .find("warning: targets.static.count: no targets"),
            std::string::npos);
  EXPECT_EQ(WarningsOf("rendezvous.yaml", {}), "");
}

TEST(Validate, WarnsOfKeysTheChosenModeIgnores) {
  // slots were ignored unless configuration: list
  EXPECT_NE(WarningsOf("formation_tetrahedron_4.yaml", {"algorithm.slots=[1, 2, 3]"})
                .find("warning: algorithm.slots: only used with configuration: list"),
            std::string::npos);
}

TEST(Validate, AlgorithmWarningsNameTheFile) {
  const std::string w = WarningsOf(kCoverage, {"comms.range=5"});
  EXPECT_NE(w.find(ScenarioPath(kCoverage) + ": warning: comms.range: R_c/R_s = 0.5 is below"),
            std::string::npos) << w;
}

}  // namespace
}  // namespace swarm3d::scenarios
