#include <coupling/rigid_world.hpp>

#include <btBulletDynamicsCommon.h>

namespace coupling {

struct RigidWorld::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
};

RigidWorld::RigidWorld(double gx, double gy, double gz, int dimension)
    : impl_(std::make_unique<Impl>()), dimension_(dimension) {
  impl_->world.setGravity(btVector3(gx, gy, gz));
}

RigidWorld::~RigidWorld() = default;

void RigidWorld::add(btRigidBody& body) {
  if (dimension_ == 2) {
    body.setLinearFactor(btVector3(1, 1, 0));
    body.setAngularFactor(btVector3(0, 0, 1));
  }
  body.setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(&body);
}

void RigidWorld::step(double dt) { impl_->world.stepSimulation(dt, 0); }

btDiscreteDynamicsWorld& RigidWorld::world() { return impl_->world; }

}  // namespace coupling
