// The World's Bullet world (engine/physics.h) against Bullet's stock one: the same bodies, pushed
// the way the World pushes them, must end every step at the same positions, bit for bit, with
// and without contacts; a body Bullet must sweep (CCD) sends the world back to the stock passes.
#include "engine/physics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "engine/rng.h"

namespace swarm3d::engine {
namespace {

constexpr int kVehicles = 1 << 6, kWalls = 1 << 7;  // the World's collision groups
constexpr double kDtS = 0.01;

// n spheres of radius 0.3 in a closed box of side_m, each flying its own wobbling heading
struct Crowd {
  Physics physics;
  btSphereShape sphere{0.3f};
  btBoxShape wall{btVector3(50, 50, 1)};
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // walls first
  std::vector<double> yaw, pitch;
  Rng rng{7, 0, StreamKind::kAgent, 0};

  Crowd(bool tuned, int n, double side_m, double speed_m_s, double ccd_threshold_m = 0)
      : physics(tuned) {
    btDiscreteDynamicsWorld& world = physics.world();
    for (int axis = 0; axis < 3; ++axis) {
      for (double at : {-1.0, side_m + 1.0}) {
        btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &wall);
        btTransform t = btTransform::getIdentity();
        t.setOrigin(btVector3(btScalar(axis == 0 ? at : side_m / 2),
                              btScalar(axis == 1 ? at : side_m / 2),
                              btScalar(axis == 2 ? at : side_m / 2)));
        if (axis == 0) t.setRotation(btQuaternion(btVector3(0, 1, 0), SIMD_HALF_PI));
        if (axis == 1) t.setRotation(btQuaternion(btVector3(1, 0, 0), SIMD_HALF_PI));
        info.m_startWorldTransform = t;
        bodies.push_back(std::make_unique<btRigidBody>(info));
        world.addRigidBody(bodies.back().get(), kWalls, kVehicles);
      }
    }
    for (int i = 0; i < n; ++i) {
      btVector3 inertia(0, 0, 0);
      sphere.calculateLocalInertia(1.5f, inertia);
      btRigidBody::btRigidBodyConstructionInfo info(1.5f, nullptr, &sphere, inertia);
      info.m_friction = 0;
      info.m_restitution = 0;
      const Vec3 p = rng.InBox({{1, 1, 1}, {side_m - 1, side_m - 1, side_m - 1}});
      info.m_startWorldTransform.setOrigin(btVector3(btScalar(p.x), btScalar(p.y), btScalar(p.z)));
      bodies.push_back(std::make_unique<btRigidBody>(info));
      btRigidBody* b = bodies.back().get();
      b->setAngularFactor(0);
      b->setFlags(b->getFlags() & ~BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY);
      b->setActivationState(DISABLE_DEACTIVATION);
      if (ccd_threshold_m > 0) {
        b->setCcdMotionThreshold(btScalar(ccd_threshold_m));
        b->setCcdSweptSphereRadius(btScalar(ccd_threshold_m));
      }
      world.addRigidBody(b, kVehicles, kVehicles | kWalls);
      yaw.push_back(rng.Uniform(-3, 3));
      pitch.push_back(0);
    }
    speed = speed_m_s;
  }

  // as Vehicle::Actuate: a new heading (rotation and centreline velocity) every step
  void Step() {
    for (size_t i = 0; i < yaw.size(); ++i) {
      yaw[i] += rng.Uniform(-0.05, 0.05);
      pitch[i] = std::clamp(pitch[i] + rng.Uniform(-0.05, 0.05), -0.5, 0.5);
      btRigidBody* b = bodies[6 + i].get();
      btQuaternion q;
      q.setEulerZYX(btScalar(yaw[i]), btScalar(pitch[i]), 0);
      b->getWorldTransform().setRotation(q);
      const Vec3 c = Centreline(yaw[i], pitch[i]) * speed;
      b->setLinearVelocity(btVector3(btScalar(c.x), btScalar(c.y), btScalar(c.z)));
    }
    physics.Step(kDtS);
  }
  btVector3 Position(size_t i) const { return bodies[6 + i]->getWorldTransform().getOrigin(); }
  int Manifolds() { return physics.world().getDispatcher()->getNumManifolds(); }
  int Touching() {
    int touching = 0;
    btDispatcher* d = physics.world().getDispatcher();
    for (int m = 0; m < d->getNumManifolds(); ++m)
      touching += d->getManifoldByIndexInternal(m)->getNumContacts() > 0;
    return touching;
  }
  double speed = 0;
};

void ExpectSamePositions(Crowd& tuned, Crowd& stock, int steps, int& touching_steps) {
  touching_steps = 0;
  for (int k = 0; k < steps; ++k) {
    tuned.Step();
    stock.Step();
    touching_steps += stock.Touching() > 0 ? 1 : 0;
    for (size_t i = 0; i < tuned.yaw.size(); ++i) {
      const btVector3 a = tuned.Position(i), b = stock.Position(i);
      ASSERT_TRUE(a.x() == b.x() && a.y() == b.y() && a.z() == b.z())
          << "step " << k << " body " << i << ": (" << a.x() << ", " << a.y() << ", " << a.z()
          << ") vs (" << b.x() << ", " << b.y() << ", " << b.z() << ")";
    }
  }
}

TEST(Physics, FreeFlightEndsWhereBulletsStockWorldDoes) {
  // sparse: no two bodies meet
  Crowd tuned(true, 200, 200.0, 5.0), stock(false, 200, 200.0, 5.0);
  int touching = 0;
  ExpectSamePositions(tuned, stock, 300, touching);
}

TEST(Physics, ContactsAndWallsEndWhereBulletsStockWorldDoes) {
  // 250 bodies in a 10 m box: they hit each other and the walls all the time. (Both worlds
  // share this process's broadphase margin, which only adds pairs the narrowphase rejects.)
  Crowd tuned(true, 250, 10.0, 3.0), stock(false, 250, 10.0, 3.0);
  int touching = 0;
  ExpectSamePositions(tuned, stock, 300, touching);
  EXPECT_GT(touching, 250) << "the crowd should be in contact on most steps";
}

TEST(Physics, StepsWithAndWithoutContactsEndWhereBulletsStockWorldDoes) {
  // a thinner crowd: some steps have a contact point (the islands and the solver run), others
  // only pairs within the broadphase margin (they are skipped)
  Crowd tuned(true, 60, 20.0, 3.0), stock(false, 60, 20.0, 3.0);
  int touching = 0;
  ExpectSamePositions(tuned, stock, 400, touching);
  EXPECT_GT(touching, 20) << "some steps should have a contact";
  EXPECT_LT(touching, 380) << "some steps should have none";
}

TEST(Physics, BodiesThatMayRotateTakeTheStockPasses) {
  // one body with an angular factor: the world steps Bullet's own passes for every body, so a
  // spinning body keeps its spin as in the stock world
  for (bool tuned : {true, false}) {
    Physics physics(tuned);
    btSphereShape sphere(0.3f);
    btVector3 inertia(0, 0, 0);
    sphere.calculateLocalInertia(1.5f, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(1.5f, nullptr, &sphere, inertia);
    btRigidBody body(info);
    body.setActivationState(DISABLE_DEACTIVATION);
    body.setAngularVelocity(btVector3(0, 0, 2));
    physics.world().addRigidBody(&body);
    for (int k = 0; k < 50; ++k) physics.Step(kDtS);
    EXPECT_NEAR(body.getWorldTransform().getRotation().getAngle(), 1.0, 1e-3) << tuned;
    physics.world().removeRigidBody(&body);
  }
}

TEST(Physics, BodiesThatNeedCcdTakeTheStockPasses) {
  // fast small bodies with a CCD threshold: swept-sphere CCD must still stop them at the walls
  Crowd tuned(true, 50, 12.0, 60.0, 0.15), stock(false, 50, 12.0, 60.0, 0.15);
  int touching = 0;
  ExpectSamePositions(tuned, stock, 200, touching);
  for (size_t i = 0; i < tuned.yaw.size(); ++i) {
    const btVector3 p = tuned.Position(i);
    for (int a = 0; a < 3; ++a) {
      EXPECT_GT(p[a], -0.1f);
      EXPECT_LT(p[a], 12.1f);
    }
  }
}

}  // namespace
}  // namespace swarm3d::engine
