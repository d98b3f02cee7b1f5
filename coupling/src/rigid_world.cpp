#include <coupling/rigid_world.hpp>

#include <btBulletDynamicsCommon.h>

#include <stdexcept>

namespace coupling {

struct RigidWorld::Impl {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  // What the world owns (created by create_body / add_static_box).
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  ~Impl() {
    // Bodies leave the world before anything is destroyed (user-owned ones too).
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i)
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
  }
};

RigidWorld::RigidWorld(double gx, double gy, double gz, int dimension)
    : impl_(std::make_unique<Impl>()), dimension_(dimension) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("RigidWorld: dimension must be 2 or 3");
  impl_->world.setGravity(btVector3(gx, gy, gz));
}

RigidWorld::RigidWorld(const sph::Vec<2>& g) : RigidWorld(g.x(), g.y(), 0, 2) {}

RigidWorld::RigidWorld(const sph::Vec<3>& g) : RigidWorld(g.x(), g.y(), g.z(), 3) {}

RigidWorld::~RigidWorld() = default;

void RigidWorld::add(btRigidBody& body) {
  if (dimension_ == 2) {
    body.setLinearFactor(btVector3(1, 1, 0));
    body.setAngularFactor(btVector3(0, 0, 1));
  }
  body.setActivationState(DISABLE_DEACTIVATION);
  impl_->world.addRigidBody(&body);
}

btRigidBody& RigidWorld::create_body(std::unique_ptr<btCollisionShape> shape, double mass, const btTransform& start,
                                     std::optional<std::array<double, 3>> inertia_override) {
  if (!shape) throw std::invalid_argument("RigidWorld::create_body: no shape");
  if (!(mass >= 0)) throw std::invalid_argument("RigidWorld::create_body: mass must be >= 0");
  btVector3 inertia(0, 0, 0);
  if (mass > 0) {
    if (inertia_override) inertia = btVector3((*inertia_override)[0], (*inertia_override)[1], (*inertia_override)[2]);
    else shape->calculateLocalInertia(mass, inertia);
  }
  btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
  info.m_startWorldTransform = start;
  auto body = std::make_unique<btRigidBody>(info);
  if (mass == 0) body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  btRigidBody& ref = *body;
  impl_->shapes.push_back(std::move(shape));
  impl_->bodies.push_back(std::move(body));
  add(ref);
  return ref;
}

void RigidWorld::add_static_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  btVector3 l(lo[0], lo[1], lo[2]), h(hi[0], hi[1], hi[2]);
  if (dimension_ == 2) {
    l.setZ(-0.5);
    h.setZ(0.5);
  }
  auto shape = std::make_unique<btBoxShape>((h - l) / 2);
  btTransform at;
  at.setIdentity();
  at.setOrigin((l + h) / 2);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, shape.get());
  info.m_startWorldTransform = at;
  auto body = std::make_unique<btRigidBody>(info);
  impl_->world.addRigidBody(body.get());
  impl_->shapes.push_back(std::move(shape));
  impl_->bodies.push_back(std::move(body));
}

void RigidWorld::step(double dt) { impl_->world.stepSimulation(dt, 0); }

bool RigidWorld::in_contact(const btRigidBody& body) const {
  btCollisionDispatcher& d = impl_->dispatcher;  // Bullet's accessors are not const
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    if ((m->getBody0() == &body || m->getBody1() == &body) && m->getNumContacts() > 0) return true;
  }
  return false;
}

btDiscreteDynamicsWorld& RigidWorld::world() { return impl_->world; }

}  // namespace coupling
