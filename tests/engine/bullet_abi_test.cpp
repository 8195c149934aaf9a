// Debian's libbullet is single precision; a BT_USE_DOUBLE_PRECISION mismatch would link and crash.
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

namespace {

TEST(BulletAbi, ScalarIsSinglePrecision) { EXPECT_EQ(sizeof(btScalar), sizeof(float)); }

TEST(BulletAbi, LibraryAgreesOnLayout) {
  // a body moved by the library lands where our headers' layout says it should
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);
  world.setGravity(btVector3(0, 0, 0));
  btSphereShape sphere(0.5f);
  btRigidBody::btRigidBodyConstructionInfo info(1.0f, nullptr, &sphere);
  btRigidBody body(info);
  body.setLinearVelocity(btVector3(1, 2, 3));
  world.addRigidBody(&body);
  for (int i = 0; i < 100; ++i) world.stepSimulation(0.01f, 1, 0.01f);
  const btVector3 p = body.getWorldTransform().getOrigin();
  EXPECT_NEAR(p.x(), 1.0, 1e-4);
  EXPECT_NEAR(p.y(), 2.0, 1e-4);
  EXPECT_NEAR(p.z(), 3.0, 1e-4);
  world.removeRigidBody(&body);
}

}  // namespace
