#include "engine/physics.h"

#include <mutex>

// Bullet's fattening of moving dbvt leaves, process-wide (BulletCollision/btDbvtBroadphase.cpp)
extern btScalar gDbvtMargin;

namespace swarm3d::engine {

// (a named namespace: Physics::Parts, which has external linkage, holds these)
namespace physics_parts {

// btDiscreteDynamicsWorld whose per-body passes assume bodies that only translate (physics.h)
class LinearMotionWorld final : public btDiscreteDynamicsWorld {
 public:
  LinearMotionWorld(btDispatcher* dispatcher, btBroadphaseInterface* broadphase,
                    btConstraintSolver* solver, btCollisionConfiguration* config, bool linear_only)
      : btDiscreteDynamicsWorld(dispatcher, broadphase, solver, config),
        linear_only_(linear_only) {}

  void addRigidBody(btRigidBody* body) override {
    Admit(body);
    btDiscreteDynamicsWorld::addRigidBody(body);
  }
  void addRigidBody(btRigidBody* body, int group, int mask) override {
    Admit(body);
    btDiscreteDynamicsWorld::addRigidBody(body, group, mask);
  }
  // with gravity, bodies accelerate: Bullet's passes apply it
  void setGravity(const btVector3& gravity) override {
    if (gravity != btVector3(0, 0, 0)) linear_only_ = false;
    btDiscreteDynamicsWorld::setGravity(gravity);
  }

 protected:
  // the interpolation transform (the swept AABB's far end) is the one the step will reach
  void predictUnconstraintMotion(btScalar dt) override {
    if (!linear_only_) return btDiscreteDynamicsWorld::predictUnconstraintMotion(dt);
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      btTransform predicted = body->getWorldTransform();
      predicted.setOrigin(predicted.getOrigin() + body->getLinearVelocity() * dt);
      body->setInterpolationWorldTransform(predicted);
    }
  }
  // predictive (CCD) contacts come only from bodies with a CCD threshold
  void createPredictiveContacts(btScalar dt) override {
    if (!linear_only_) return btDiscreteDynamicsWorld::createPredictiveContacts(dt);
    releasePredictiveContacts();
  }
  void integrateTransforms(btScalar dt) override {
    if (!linear_only_) return btDiscreteDynamicsWorld::integrateTransforms(dt);
    for (int i = 0; i < m_nonStaticRigidBodies.size(); ++i) {
      btRigidBody* body = m_nonStaticRigidBodies[i];
      body->setHitFraction(1);
      btTransform next = body->getWorldTransform();
      next.setOrigin(next.getOrigin() + body->getLinearVelocity() * dt);
      // proceedToTransform also recomputes the world inverse inertia, which an angular factor
      // of 0 multiplies away in every contact
      body->setInterpolationWorldTransform(next);
      body->setWorldTransform(next);
    }
  }
  // a step without a contact point or a constraint leaves every velocity and transform as the
  // solver found it (it would write back v + 0, which only turns a −0 component into +0, and
  // the next tick's actuation sets every velocity anew), so neither the islands nor the solver
  // need to run
  void calculateSimulationIslands() override {
    skip_solve_ = linear_only_ && NothingToSolve();
    if (!skip_solve_) btDiscreteDynamicsWorld::calculateSimulationIslands();
  }
  void solveConstraints(btContactSolverInfo& info) override {
    if (!skip_solve_) btDiscreteDynamicsWorld::solveConstraints(info);
  }
  // no kinematic bodies, no motion states, no body that may sleep
  void saveKinematicState(btScalar dt) override {
    if (!linear_only_) btDiscreteDynamicsWorld::saveKinematicState(dt);
  }
  void updateActivationState(btScalar dt) override {
    if (!linear_only_) btDiscreteDynamicsWorld::updateActivationState(dt);
  }

 public:
  void synchronizeMotionStates() override {
    if (!linear_only_) btDiscreteDynamicsWorld::synchronizeMotionStates();
  }

 protected:
  void applyGravity() override {
    if (!linear_only_) btDiscreteDynamicsWorld::applyGravity();
  }
  void clearForces() override {
    if (!linear_only_) btDiscreteDynamicsWorld::clearForces();
  }

 private:
  // a moving body that may rotate, is damped, needs CCD, has a motion state, is kinematic or
  // may sleep sends the whole world down Bullet's general passes
  void Admit(const btRigidBody* body) {
    if (body->isStaticObject()) return;
    if (body->getAngularFactor() != btVector3(0, 0, 0) || body->getLinearDamping() != 0 ||
        body->getAngularDamping() != 0 || body->getCcdMotionThreshold() > 0 ||
        body->getMotionState() != nullptr || body->isKinematicObject() ||
        body->getActivationState() != DISABLE_DEACTIVATION) {
      linear_only_ = false;
    }
  }

  // no constraint, and no manifold (a pair the narrowphase follows) holds a contact point
  bool NothingToSolve() const {
    if (m_constraints.size() > 0) return false;
    const int manifolds = m_dispatcher1->getNumManifolds();
    for (int k = 0; k < manifolds; ++k) {
      if (m_dispatcher1->getManifoldByIndexInternal(k)->getNumContacts() > 0) return false;
    }
    return true;
  }

  bool linear_only_;
  bool skip_solve_ = false;
};

// the sequential-impulse solver, skipping islands it would leave as they are
class ContactSolver final : public btSequentialImpulseConstraintSolver {
 public:
  explicit ContactSolver(bool skip_free) : skip_free_(skip_free) {}
  btScalar solveGroup(btCollisionObject** bodies, int body_count, btPersistentManifold** manifolds,
                      int manifold_count, btTypedConstraint** constraints, int constraint_count,
                      const btContactSolverInfo& info, btIDebugDraw* draw,
                      btDispatcher* dispatcher) override {
    if (skip_free_ && manifold_count == 0 && constraint_count == 0) return 0;
    return btSequentialImpulseConstraintSolver::solveGroup(
        bodies, body_count, manifolds, manifold_count, constraints, constraint_count, info, draw,
        dispatcher);
  }

 private:
  bool skip_free_;
};

}  // namespace physics_parts

using physics_parts::ContactSolver;
using physics_parts::LinearMotionWorld;

struct Physics::Parts {
  explicit Parts(bool linear_only)
      : solver(linear_only),
        world(&dispatcher, &broadphase, &solver, &collision_config, linear_only) {}
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  ContactSolver solver;
  LinearMotionWorld world;
};

Physics::Physics(bool tuned) {
  if (tuned) {
    // one value for the whole process, set before this world's broadphase sees a proxy
    static std::once_flag margin_set;
    std::call_once(margin_set, [] { gDbvtMargin = static_cast<btScalar>(kBroadphaseMarginM); });
  }
  parts_ = std::make_unique<Parts>(tuned);
  parts_->world.setGravity(btVector3(0, 0, 0));
  // each island on its own, so the solver sees the islands without contacts apart and skips them
  if (tuned) parts_->world.getSolverInfo().m_minimumSolverBatchSize = 1;
}

Physics::~Physics() {
  // every overlapping pair first, each in O(1); the world's destructor then finds none to clean
  // as it destroys each proxy (it scans the whole pair cache per proxy: O(N·pairs))
  btOverlappingPairCache* cache = parts_->world.getPairCache();
  btBroadphasePairArray& pairs = cache->getOverlappingPairArray();
  while (pairs.size() > 0) {
    const btBroadphasePair& last = pairs[pairs.size() - 1];
    btBroadphaseProxy* a = last.m_pProxy0;
    btBroadphaseProxy* b = last.m_pProxy1;
    const int before = pairs.size();
    cache->removeOverlappingPair(a, b, &parts_->dispatcher);
    if (pairs.size() == before) break;  // not in the cache's hash: leave the rest to Bullet
  }
}

btDiscreteDynamicsWorld& Physics::world() { return parts_->world; }

void Physics::Step(double dt_s) {
  const auto dt = static_cast<btScalar>(dt_s);
  parts_->world.stepSimulation(dt, 1, dt);
}

}  // namespace swarm3d::engine
