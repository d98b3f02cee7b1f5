#include <coupling/coupled_bodies.hpp>

#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <LinearMath/btTransformUtil.h>

#include <stdexcept>

namespace coupling {

namespace {

template <int D>
btVector3 to_bt(const sph::Vec<D>& v) {
  if constexpr (D == 2) return btVector3(v.x(), v.y(), 0);
  else return btVector3(v.x(), v.y(), v.z());
}

template <int D>
btVector3 angular_to_bt(const sph::AngularVec<D>& w) {
  if constexpr (D == 2) return btVector3(0, 0, w[0]);
  else return btVector3(w[0], w[1], w[2]);
}

template <int D>
sph::Vec<D> from_bt(const btVector3& v) {
  sph::Vec<D> out;
  for (int d = 0; d < D; ++d) out[d] = sph::Real(v[d]);
  return out;
}

template <int D>
sph::AngularVec<D> angular_from_bt(const btVector3& w) {
  if constexpr (D == 2) return sph::AngularVec<2>(sph::Real(w.z()));
  else return sph::AngularVec<3>(sph::Real(w.x()), sph::Real(w.y()), sph::Real(w.z()));
}

template <int D>
sph::RigidPose<D> pose_from(const btTransform& T, const btVector3& v, const btVector3& w) {
  sph::RigidPose<D> pose;
  pose.centre = from_bt<D>(T.getOrigin());
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) pose.rotation(r, c) = sph::Real(T.getBasis()[r][c]);
  pose.velocity = from_bt<D>(v);
  pose.omega = angular_from_bt<D>(w);
  return pose;
}

/// The body's acceleration under the load (force and torque about its centre) and gravity, in the
/// directions its factors leave free (planar in 2D).
struct Rates {
  btVector3 a, alpha;
};
template <int D>
Rates rates_under(const btRigidBody& b, const sph::RigidLoad<D>& load) {
  btVector3 torque = angular_to_bt<D>(load.torque);
  if constexpr (D == 3) {
    // Euler's equations in the lab frame, I alpha = tau - omega x (I omega), with I = R I_body R^T:
    // the gyroscopic term that Bullet's step integrates too (BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY,
    // on by default since Bullet 2.83), so that the midpoint prediction and the step agree. It
    // vanishes when omega is along a principal axis: always in 2D (omega along z), and for a cube
    // or a sphere, whose inertia is isotropic.
    if (b.getFlags() & (BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD |
                        BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY)) {
      const btMatrix3x3& R = b.getCenterOfMassTransform().getBasis();
      const btVector3 w = b.getAngularVelocity();
      torque -= w.cross(R * (b.getLocalInertia() * (R.transpose() * w)));
    }
  }
  return {(to_bt<D>(load.force) * b.getInvMass() + b.getGravity()) * b.getLinearFactor(),
          (b.getInvInertiaTensorWorld() * torque) * b.getAngularFactor()};
}

template <int D>
void set_rates(sph::RigidPose<D>& pose, const Rates& r) {
  pose.acceleration = from_bt<D>(r.a);
  pose.alpha = angular_from_bt<D>(r.alpha);
}

/// A prescribed motion's pose at t with its acceleration by central differences of its velocity
/// (the motion gives positions and velocities only).
template <int D>
sph::RigidPose<D> prescribed(const typename CoupledBodies<D>::Motion& motion, double t) {
  sph::RigidPose<D> pose = motion(t);
  const double e = 1e-6;
  const sph::RigidPose<D> before = motion(t - e), after = motion(t + e);
  pose.acceleration = (after.velocity - before.velocity) / sph::Real(2 * e);
  pose.alpha = (after.omega - before.omega) / sph::Real(2 * e);
  return pose;
}

template <int D>
btTransform transform_of(const sph::RigidPose<D>& pose) {
  btTransform T;
  T.setIdentity();
  T.setOrigin(to_bt<D>(pose.centre));
  btMatrix3x3 basis = btMatrix3x3::getIdentity();
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) basis[r][c] = pose.rotation(r, c);
  T.setBasis(basis);
  return T;
}

}  // namespace

template <int D>
sph::RigidPose<D> pose_of(const btRigidBody& body) {
  return pose_from<D>(body.getCenterOfMassTransform(), body.getLinearVelocity(), body.getAngularVelocity());
}

template <int D>
void set_pose(btRigidBody& body, const sph::RigidPose<D>& pose) {
  body.setCenterOfMassTransform(transform_of<D>(pose));
  body.setLinearVelocity(to_bt<D>(pose.velocity));
  body.setAngularVelocity(angular_to_bt<D>(pose.omega));
}

template <int D>
CoupledBodies<D>::CoupledBodies(std::shared_ptr<RigidWorld> world) : world_(std::move(world)) {
  if (!world_) throw std::invalid_argument("CoupledBodies: no world");
  if (world_->dimension() != D) throw std::invalid_argument("CoupledBodies: the world's dimension differs");
}

template <int D>
std::int32_t CoupledBodies<D>::add(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name, Motion motion,
                                   const std::function<std::int32_t(const sph::RigidPose<D>&)>& lay) {
  if (!body.isInWorld()) world_->add(body);
  sph::RigidPose<D> pose;
  if (motion) {
    pose = prescribed<D>(motion, sim.time());
    set_pose<D>(body, pose);
  } else {
    pose = pose_of<D>(body);
    set_rates<D>(pose, rates_under<D>(body, sph::RigidLoad<D>{}));  // gravity alone until the first load
  }
  const std::int32_t index = lay(pose);
  bodies_.push_back({&body, index, name, std::move(motion)});
  if (!registered_) {
    sim.add_driver(this->shared_from_this());
    registered_ = true;
  }
  return index;
}

template <int D>
std::int32_t CoupledBodies<D>::attach(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name,
                                      std::unique_ptr<sph::BoundaryTreatment<D>> treatment,
                                      const sph::SolidGeometry<D>& solid, Motion motion) {
  return add(sim, body, name, std::move(motion), [&](const sph::RigidPose<D>& pose) {
    return sim.add_body(name, std::move(treatment), solid, pose);
  });
}

template <int D>
std::int32_t CoupledBodies<D>::attach(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name,
                                      std::unique_ptr<sph::BoundaryTreatment<D>> treatment,
                                      const std::vector<sph::VirtualParticle<D>>& particles, Motion motion) {
  return add(sim, body, name, std::move(motion), [&](const sph::RigidPose<D>& pose) {
    return sim.add_body(name, std::move(treatment), particles, pose);
  });
}

template <int D>
void CoupledBodies<D>::advance(sph::Simulation<D>& sim, double t0, double dt, bool final) {
  if (!final) {
    // Midpoint prediction at t0 + dt/2 under the first stage's load, Bullet left untouched.
    for (const auto& c : bodies_) {
      if (c.motion) {
        sim.place_body(c.boundary, prescribed<D>(c.motion, t0 + dt / 2));
        continue;
      }
      btRigidBody& b = *c.body;
      const Rates r = rates_under<D>(b, sim.load(c.boundary));
      const btVector3 a = r.a, alpha = r.alpha;
      const double half = dt / 2;
      btTransform predicted;
      // Position under constant acceleration: x + (v + a dt/4) dt/2.
      btTransformUtil::integrateTransform(b.getCenterOfMassTransform(), b.getLinearVelocity() + a * (half / 2),
                                          b.getAngularVelocity() + alpha * (half / 2), half, predicted);
      auto pose = pose_from<D>(predicted, b.getLinearVelocity() + a * half, b.getAngularVelocity() + alpha * half);
      set_rates<D>(pose, r);
      sim.place_body(c.boundary, pose);
    }
    return;
  }
  std::vector<Rates> rates(bodies_.size());
  step_loads_.assign(bodies_.size(), sph::RigidLoad<D>{});
  struct Start {
    btTransform T;
    btVector3 v, w;
  };
  std::vector<Start> start(bodies_.size());
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const auto& c = bodies_[k];
    btRigidBody& b = *c.body;
    start[k] = {b.getCenterOfMassTransform(), b.getLinearVelocity(), b.getAngularVelocity()};
    if (c.motion) {
      // Kinematic: Bullet reads the new transform and derives the velocity it pushes with.
      b.setWorldTransform(transform_of<D>(c.motion(t0 + dt)));
      continue;
    }
    const auto& load = sim.load(c.boundary);
    step_loads_[k] = load;
    rates[k] = rates_under<D>(b, load);
    b.applyCentralForce(to_bt<D>(load.force));
    b.applyTorque(angular_to_bt<D>(load.torque));
  }
  world_->step(dt);
  // The new pose carries the acceleration under the last load (contacts left out): the best
  // estimate of the wall acceleration until the next stage's load.
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const auto& c = bodies_[k];
    if (c.motion) {
      sim.place_body(c.boundary, prescribed<D>(c.motion, t0 + dt));
      continue;
    }
    btRigidBody& b = *c.body;
    if (!world_->in_contact(b)) {
      // Bullet's semi-implicit Euler moved the body by dt v_new, first order in dt. Without
      // contact points the velocities changed over the step by the midpoint load and gravity
      // alone, so the trapezoidal rule x_new = x_old + dt (v_old + v_new) / 2 (and the rotation
      // by the mean angular velocity, Bullet's exponential map) is second order like the fluid's
      // scheme, and exact for a constant acceleration: y0 - g t^2 / 2 in free fall. With contacts
      // Bullet's position is kept: its impulses are meant for x_old + dt v_new.
      btTransform T;
      btTransformUtil::integrateTransform(start[k].T, (start[k].v + b.getLinearVelocity()) * btScalar(0.5),
                                          (start[k].w + b.getAngularVelocity()) * btScalar(0.5), dt, T);
      b.proceedToTransform(T);
    }
    auto pose = pose_of<D>(b);
    set_rates<D>(pose, rates[k]);
    sim.place_body(c.boundary, pose);
  }
}

template <int D>
void CoupledBodies<D>::corrected(sph::Simulation<D>& sim, double /*t0*/, double dt) {
  if (step_loads_.size() != bodies_.size()) return;  // advance() did not run this step
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const auto& c = bodies_[k];
    if (c.motion) continue;
    btRigidBody& b = *c.body;
    const auto& load = sim.load(c.boundary);
    // advance() gave the body v^n + dt (a_load^n + a_rest); the trapezoidal rule wants
    // v^n + dt ((a_load^n + a_load^{n+1}) / 2 + a_rest): the difference is dt/2 of the change.
    sph::RigidLoad<D> change;
    change.force = load.force - step_loads_[k].force;
    change.torque = load.torque - step_loads_[k].torque;
    const btScalar half = btScalar(dt / 2);
    b.setLinearVelocity(b.getLinearVelocity() +
                        (to_bt<D>(change.force) * b.getInvMass()) * b.getLinearFactor() * half);
    b.setAngularVelocity(b.getAngularVelocity() +
                         (b.getInvInertiaTensorWorld() * angular_to_bt<D>(change.torque)) * b.getAngularFactor() * half);
    auto pose = pose_of<D>(b);
    set_rates<D>(pose, rates_under<D>(b, load));
    sim.place_body(c.boundary, pose);
  }
  step_loads_.clear();
}

template <int D>
void CoupledBodies<D>::restored(sph::Simulation<D>& sim) {
  for (const auto& c : bodies_) {
    btRigidBody& b = *c.body;
    set_pose<D>(b, sim.boundaries().at(static_cast<std::size_t>(c.boundary)).pose);
    // What a step leaves in Bullet besides the pose: the interpolation transform, from which a
    // kinematic body's velocity is derived at the next step (saveKinematicState), and the
    // interpolation velocities.
    b.setInterpolationWorldTransform(b.getCenterOfMassTransform());
    b.setInterpolationLinearVelocity(b.getLinearVelocity());
    b.setInterpolationAngularVelocity(b.getAngularVelocity());
  }
  world_->restore_contacts(restored_contacts_);
  restored_contacts_.clear();
}

template <int D>
std::vector<double> CoupledBodies<D>::state() const {
  return world_->contact_state();
}

template <int D>
void CoupledBodies<D>::restore_state(const std::vector<double>& state) {
  restored_contacts_ = state;
}

template sph::RigidPose<2> pose_of<2>(const btRigidBody&);
template sph::RigidPose<3> pose_of<3>(const btRigidBody&);
template void set_pose<2>(btRigidBody&, const sph::RigidPose<2>&);
template void set_pose<3>(btRigidBody&, const sph::RigidPose<3>&);
template class CoupledBodies<2>;
template class CoupledBodies<3>;

}  // namespace coupling
