// The Bullet world the vehicles fly in: Bullet's own discrete dynamics world, broadphase and
// sequential-impulse solver, with the per-body work of a step cut to what bodies that only
// translate need. What the World and bench_engine's bare-Bullet column both step.
//
// A vehicle body never rotates under Bullet (angular factor 0; the heading is set, eq. 2), has no
// damping, no gravity and no applied force, never sleeps and has no motion state: its velocity
// is set each tick (eq. 1) and changed only by contacts. For such bodies most of Bullet's
// per-body passes reduce to one line or to nothing, with the same positions, bit for bit
// (tests/engine/physics_test.cpp):
//  - predicting and integrating the transform is origin + v·dt (btTransformUtil::integrateTransform
//    with ω = 0 also round-trips the basis through a quaternion, which a sphere never notices, and
//    proceedToTransform recomputes a world inertia that the angular factor 0 multiplies away);
//  - applying gravity and damping and clearing forces add or scale by zero; saving kinematic
//    state, updating activation and synchronizing motion states find nothing to do;
//  - an island without a contact manifold or constraint needs no solver pass (its solver bodies
//    would be written back unchanged). Islands are solved one at a time, as they are independent;
//    a step in which no manifold holds a contact point builds no islands at all.
// A body with a CCD motion threshold, a motion state, a kinematic flag or the right to sleep
// sends the world back to Bullet's general passes.
//
// The dbvt broadphase refits a moving proxy's tree leaf when its AABB leaves the leaf's fattened
// box; Bullet's default fattening (gDbvtMargin, 5 cm) is one tick of a quadrotor's travel, so it
// refitted and re-collided every proxy every tick. kBroadphaseMarginM lets a leaf be reused for
// ~20 ticks; the pairs it adds are rejected by the exact sphere narrowphase.
#pragma once

#include <btBulletDynamicsCommon.h>

#include <memory>

namespace swarm3d::engine {

/// Fattening of the dbvt broadphase's moving leaves (Bullet's process-wide gDbvtMargin), m:
/// the cheapest of 0.05 / 0.5 / 1 / 2 m for 10 000 moving spheres, sparse or crowded.
inline constexpr double kBroadphaseMarginM = 1.0;

class Physics {
 public:
  /// tuned: every non-static body added obeys the contract above (the World's vehicles), and
  /// the broadphase margin is kBroadphaseMarginM; false: Bullet's stock world and passes, for
  /// comparison (the margin stays whatever this process has set).
  explicit Physics(bool tuned);
  /// Bodies still in the world must outlive it (it leaves them unchanged); removing them one by
  /// one before is not needed.
  ~Physics();
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  btDiscreteDynamicsWorld& world();
  /// One fixed step of dt_s.
  void Step(double dt_s);

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace swarm3d::engine
