#include "controllers/orca.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::controllers {
namespace {

using engine::Vec3;

constexpr double kTau = 2.0;
constexpr double kStep = 0.01;

bool Inside(const OrcaPlane& plane, const Vec3& v, double slack = 1e-9) {
  return Dot(plane.normal, v - plane.point) >= -slack;
}

// the smallest distance of two constant-velocity points over [0, horizon]
double ClosestApproach(const Vec3& p, const Vec3& v, double horizon) {
  const double vv = Dot(v, v);
  const double t = vv > 0 ? std::clamp(-Dot(p, v) / vv, 0.0, horizon) : 0.0;
  return Norm(p + v * t);
}

TEST(OrcaHalfSpaceTest, FarApartAndSlowLeavesTheVelocityFree) {
  // 50 m apart at 1 m/s: nothing within a 2 s horizon, the current velocity stays permitted
  const OrcaPlane plane = OrcaHalfSpace({50, 0, 0}, {1, 0, 0}, {0, 0, 0}, 1.0, kTau, kStep, 0.5);
  EXPECT_TRUE(Inside(plane, {1, 0, 0}));
}

TEST(OrcaHalfSpaceTest, ReciprocalPlanesTogetherAvoidTheCollision) {
  // random encounters: if A and B each take a velocity in their half-space, they do not come
  // closer than the combined radius within the horizon (the ORCA guarantee)
  engine::Rng rng(7);
  int constrained = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec3 p = rng.UnitSphere() * (1.5 + 8.0 * rng.Uniform());
    // most pairs head roughly at each other, so most planes constrain
    const Vec3 toward = Normalized(p);
    const Vec3 va = toward * (5.0 * rng.Uniform()) + rng.UnitSphere() * (2.0 * rng.Uniform());
    const Vec3 vb = toward * (-5.0 * rng.Uniform()) + rng.UnitSphere() * (2.0 * rng.Uniform());
    const double radius = 1.0;
    const OrcaPlane a = OrcaHalfSpace(p, va, vb, radius, kTau, kStep, 0.5);
    const OrcaPlane b = OrcaHalfSpace(p * -1.0, vb, va, radius, kTau, kStep, 0.5);
    // B's plane is A's mirrored: opposite normals
    EXPECT_NEAR(Dot(a.normal, b.normal), -1.0, 1e-9);
    const Vec3 na = SolveOrca(std::vector<OrcaPlane>{a}, 10.0, va);
    const Vec3 nb = SolveOrca(std::vector<OrcaPlane>{b}, 10.0, vb);
    if (Norm(na - va) > 1e-9) ++constrained;
    EXPECT_GE(ClosestApproach(p, nb - na, kTau), radius - 1e-6) << "trial " << trial;
  }
  EXPECT_GT(constrained, 600);  // the test exercises the constraint, not just free space
}

TEST(OrcaHalfSpaceTest, ExactHeadOnPassesRightSides) {
  // A at the origin flying +x, B 10 m ahead flying −x: each deviates to its own right (z up)
  const OrcaPlane a = OrcaHalfSpace({10, 0, 0}, {4, 0, 0}, {-4, 0, 0}, 1.0, kTau, kStep, 0.5);
  const OrcaPlane b = OrcaHalfSpace({-10, 0, 0}, {-4, 0, 0}, {4, 0, 0}, 1.0, kTau, kStep, 0.5);
  const Vec3 na = SolveOrca(std::vector<OrcaPlane>{a}, 5.0, {4, 0, 0});
  const Vec3 nb = SolveOrca(std::vector<OrcaPlane>{b}, 5.0, {-4, 0, 0});
  EXPECT_LT(na.y, -1e-3);  // A's right is −y
  EXPECT_GT(nb.y, 1e-3);   // B's right is +y
  EXPECT_NEAR(na.y, -nb.y, 1e-9);
  EXPECT_GT(na.x, 0.0);  // both keep going, neither brakes to a standstill
  EXPECT_LT(nb.x, 0.0);
}

TEST(SolveOrcaTest, KeepsThePreferredVelocityWhenPermitted) {
  const std::vector<OrcaPlane> planes = {{{-1, 0, 0}, {1, 0, 0}}, {{0, -1, 0}, {0, 1, 0}}};
  const Vec3 v = SolveOrca(planes, 5.0, {1, 2, 3});
  EXPECT_NEAR(Norm(v - Vec3{1, 2, 3}), 0.0, 1e-12);
}

TEST(SolveOrcaTest, ProjectsOntoTheNearestPermittedVelocity) {
  // permitted: x ≥ 1; preferred (0, 2, 0) → (1, 2, 0)
  bool feasible = false;
  const Vec3 v = SolveOrca(std::vector<OrcaPlane>{{{1, 0, 0}, {1, 0, 0}}}, 5.0, {0, 2, 0}, &feasible);
  EXPECT_TRUE(feasible);
  EXPECT_NEAR(v.x, 1.0, 1e-9);
  EXPECT_NEAR(v.y, 2.0, 1e-9);
  // two planes: x ≥ 1 and y ≥ 1, preferred 0 → (1, 1, 0); the speed sphere caps |v| at 5
  const Vec3 w = SolveOrca(std::vector<OrcaPlane>{{{1, 0, 0}, {1, 0, 0}}, {{0, 1, 0}, {0, 1, 0}}},
                           5.0, {0, 0, 0});
  EXPECT_NEAR(Norm(w - Vec3{1, 1, 0}), 0.0, 1e-9);
  const Vec3 capped = SolveOrca(std::vector<OrcaPlane>{}, 5.0, {30, 40, 0});
  EXPECT_NEAR(Norm(capped), 5.0, 1e-9);
}

TEST(SolveOrcaTest, InfeasibleMinimisesTheWorstViolation) {
  // x ≥ 1 and x ≤ −1 cannot both hold: the least worst violation is x = 0
  bool feasible = true;
  const Vec3 v = SolveOrca(std::vector<OrcaPlane>{{{1, 0, 0}, {1, 0, 0}}, {{-1, 0, 0}, {-1, 0, 0}}},
                           5.0, {3, 0, 0}, &feasible);
  EXPECT_FALSE(feasible);
  EXPECT_NEAR(v.x, 0.0, 1e-6);
}

}  // namespace
}  // namespace swarm3d::controllers
