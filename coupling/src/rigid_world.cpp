#include <coupling/rigid_world.hpp>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <stdexcept>
#include <string>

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

namespace {

// contact_state(): format, manifolds, then per manifold the world indices of its bodies, its point
// count and kPointSize numbers per point.
constexpr double kContactFormat = 1;
constexpr std::size_t kPointSize = 48;

void put(std::vector<double>& a, const btVector3& v) {
  for (int k = 0; k < 4; ++k) a.push_back(v.m_floats[k]);  // w too: bit for bit
}

void get(const double*& a, btVector3& v) {
  for (int k = 0; k < 4; ++k) v.m_floats[k] = btScalar(*a++);
}

void put_point(std::vector<double>& a, const btManifoldPoint& p) {
  for (const btVector3* v : {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
                             &p.m_normalWorldOnB})
    put(a, *v);
  a.insert(a.end(), {p.m_distance1, p.m_combinedFriction, p.m_combinedRollingFriction, p.m_combinedSpinningFriction,
                     p.m_combinedRestitution, double(p.m_partId0), double(p.m_partId1), double(p.m_index0),
                     double(p.m_index1), double(p.m_contactPointFlags), p.m_appliedImpulse, p.m_prevRHS,
                     p.m_appliedImpulseLateral1, p.m_appliedImpulseLateral2, p.m_contactMotion1, p.m_contactMotion2,
                     p.m_contactCFM, p.m_contactERP, p.m_frictionCFM, double(p.m_lifeTime)});
  put(a, p.m_lateralFrictionDir1);
  put(a, p.m_lateralFrictionDir2);
}

btManifoldPoint get_point(const double* a) {
  btManifoldPoint p;
  for (btVector3* v : {&p.m_localPointA, &p.m_localPointB, &p.m_positionWorldOnB, &p.m_positionWorldOnA,
                       &p.m_normalWorldOnB})
    get(a, *v);
  for (btScalar* s : {&p.m_distance1, &p.m_combinedFriction, &p.m_combinedRollingFriction,
                      &p.m_combinedSpinningFriction, &p.m_combinedRestitution})
    *s = btScalar(*a++);
  for (int* i : {&p.m_partId0, &p.m_partId1, &p.m_index0, &p.m_index1, &p.m_contactPointFlags})
    *i = int(*a++);
  for (btScalar* s : {&p.m_appliedImpulse, &p.m_prevRHS, &p.m_appliedImpulseLateral1, &p.m_appliedImpulseLateral2,
                      &p.m_contactMotion1, &p.m_contactMotion2, &p.m_contactCFM, &p.m_contactERP, &p.m_frictionCFM})
    *s = btScalar(*a++);
  p.m_lifeTime = int(*a++);
  get(a, p.m_lateralFrictionDir1);
  get(a, p.m_lateralFrictionDir2);
  return p;
}

}  // namespace

std::vector<double> RigidWorld::contact_state() const {
  btCollisionDispatcher& d = impl_->dispatcher;
  std::vector<double> a{kContactFormat, double(d.getNumManifolds())};
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    const btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    a.insert(a.end(), {double(m->getBody0()->getWorldArrayIndex()), double(m->getBody1()->getWorldArrayIndex()),
                       double(m->getNumContacts())});
    const std::size_t before = a.size();
    for (int k = 0; k < m->getNumContacts(); ++k) put_point(a, m->getContactPoint(k));
    if (a.size() - before != kPointSize * std::size_t(m->getNumContacts()))
      throw std::logic_error("RigidWorld::contact_state: point size");
  }
  return a;
}

void RigidWorld::restore_contacts(const std::vector<double>& state) {
  if (state.empty()) return;
  auto bad = [](const std::string& why) { return std::runtime_error("RigidWorld::restore_contacts: " + why); };
  if (state.size() < 2 || state[0] != kContactFormat) throw bad("not a contact state of this format");
  btDiscreteDynamicsWorld& w = impl_->world;
  btCollisionDispatcher& d = impl_->dispatcher;
  // The pairs at the restored poses, with their collision algorithms and (empty) manifolds.
  w.performDiscreteCollisionDetection();
  for (int i = 0; i < d.getNumManifolds(); ++i) d.getManifoldByIndexInternal(i)->clearManifold();
  const int objects = w.getNumCollisionObjects();
  std::vector<btPersistentManifold*> order;
  std::size_t at = 2;
  for (long n = 0; n < long(state[1]); ++n) {
    if (at + 3 > state.size()) throw bad("truncated");
    const int i0 = int(state[at]), i1 = int(state[at + 1]), points = int(state[at + 2]);
    at += 3;
    if (i0 < 0 || i0 >= objects || i1 < 0 || i1 >= objects || points < 0 || points > MANIFOLD_CACHE_SIZE ||
        at + kPointSize * std::size_t(points) > state.size())
      throw bad("a manifold does not fit this world");
    const btCollisionObject* b0 = w.getCollisionObjectArray()[i0];
    const btCollisionObject* b1 = w.getCollisionObjectArray()[i1];
    btPersistentManifold* found = nullptr;
    for (int i = 0; i < d.getNumManifolds() && !found; ++i) {
      btPersistentManifold* m = d.getManifoldByIndexInternal(i);
      if (m->getBody0() == b0 && m->getBody1() == b1) found = m;
    }
    if (!found) {
      // A pair that the broadphase had not dropped yet although its boxes separated: it held no
      // points, so only its place in the order is lost.
      if (points > 0) throw bad("bodies " + std::to_string(i0) + " and " + std::to_string(i1) +
                                " were in contact but do not collide at the restored poses");
      continue;
    }
    for (int k = 0; k < points; ++k) found->addManifoldPoint(get_point(&state[at + kPointSize * std::size_t(k)]));
    at += kPointSize * std::size_t(points);
    order.push_back(found);
  }
  if (at != state.size()) throw bad("trailing numbers");
  // The solver visits the manifolds in the dispatcher's order: the stored ones first, as before.
  std::vector<btPersistentManifold*> all = order;
  for (int i = 0; i < d.getNumManifolds(); ++i) {
    btPersistentManifold* m = d.getManifoldByIndexInternal(i);
    if (std::find(order.begin(), order.end(), m) == order.end()) all.push_back(m);
  }
  btPersistentManifold** array = d.getInternalManifoldPointer();
  for (std::size_t i = 0; i < all.size(); ++i) {
    array[i] = all[i];
    all[i]->m_index1a = int(i);  // where releaseManifold looks for it
  }
}

btDiscreteDynamicsWorld& RigidWorld::world() { return impl_->world; }

}  // namespace coupling
