#pragma once
/// CoupledBodies: the two-way coupling of Bullet rigid bodies with a libsph simulation
/// (docs/design.md, "Rigid bodies through Bullet"; Liu, Shao & Chang 2012, section 5.3).
///
/// Each coupled body is a btRigidBody plus its virtual particles in the simulation, laid by any
/// boundary treatment and held in body coordinates. At every stage of the SPH step the fluid's
/// load on a body is the exact reaction of what its particles exert on the fluid
/// (Simulation::load). The driver then
///   - after the half stage, predicts each body at t0 + dt/2 from its state at t0 and the load of
///     the first stage (constant acceleration), without touching Bullet;
///   - after the full stage, applies the midpoint load (applyCentralForce/applyTorque), advances
///     the world by exactly dt (stepSimulation(dt, 0): contacts with walls and other bodies are
///     resolved there) and reads the new centre-of-mass transform and velocities; a body without
///     contact points is then moved from its start by the mean of its old and new velocities
///     (trapezoidal rule, second order like the fluid) instead of Bullet's dt v_new;
/// and moves the body's particles: x_k = x_c + R r_k, v_k = v_c + omega x (x_k - x_c).
/// Kinematic bodies follow a prescribed motion and push the others through Bullet's contacts.
///
/// The same code serves 2D and 3D. In 2D a body moves in the x-y plane (RigidWorld restricts it)
/// and its mass, inertia and load are per metre of depth; in 3D it has all six degrees of freedom,
/// its mass is in kg, its inertia a tensor in kg m^2 and the torque a vector.
///
/// Usage (2D):
///   auto world = std::make_shared<coupling::RigidWorld>(settings.gravity);  // the fluid's gravity
///   btRigidBody& box = world->create_body(coupling::polygon_shape(outline), mass, start);
///   auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
///   bodies->attach(sim, box, "box", sph::make_boundary_treatment<2>("coupled_dynamic"), solid);
/// Usage (3D, apps/examples/floating_box_3d.cpp):
///   auto world = std::make_shared<coupling::RigidWorld>(settings.gravity);  // a Vec<3>: 3D
///   btRigidBody& cube = world->create_body(std::make_unique<btBoxShape>(half), mass, start);
///   auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
///   bodies->attach(sim, cube, "cube", sph::make_boundary_treatment<3>("coupled_dynamic"),
///                  coupling::box_solid(coupling::pose_of<3>(cube), half));  // shapes.hpp
/// attach() registers the driver with the simulation the first time, so create it with
/// std::make_shared.
#include <coupling/rigid_world.hpp>

#include <sph/boundary/boundary_treatment.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/rigid_motion.hpp>
#include <sph/simulation.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

class btRigidBody;

namespace coupling {

/// The coupled_dynamic options measured best on rigid bodies (docs/water_entry.md), for
/// sph::make_boundary_treatment<D>("coupled_dynamic", body_treatment_options()):
///   - slip = free_slip: no boundary layer is resolved at body scales of tens of dx, and a
///     no-slip wall with artificial viscosity acts as a strong friction;
///   - repulsion = approaching_contact: eq (15) on approaching fluid, only its excess over the
///     value at the spacing dx on the rest, so a body at rest is left alone (a neutrally buoyant
///     cylinder stays put: docs/water_entry.md, "Bodies at rest") and slowly pushed fluid cannot
///     creep in;
///   - virtual_pressure = hydrostatic: the virtual pressure carried from the fluid with g - a_body.
/// The water_entry case's defaults are the same three keys.
inline sph::TreatmentOptions body_treatment_options() {
  sph::TreatmentOptions o;
  o.words = {{"slip", "free_slip"}, {"repulsion", "approaching_contact"}, {"virtual_pressure", "hydrostatic"}};
  return o;
}

/// Pose and velocities of a Bullet body's centre of mass, in libsph's terms (x-y plane in 2D; in
/// 3D the full rotation and the angular velocity vector).
template <int D>
sph::RigidPose<D> pose_of(const btRigidBody& body);

/// Sets a Bullet body's centre-of-mass transform and velocities from a pose.
template <int D>
void set_pose(btRigidBody& body, const sph::RigidPose<D>& pose);

template <int D>
class CoupledBodies final : public sph::BodyDriver<D>, public std::enable_shared_from_this<CoupledBodies<D>> {
 public:
  /// A prescribed motion: the pose (with its velocities) at time t.
  using Motion = std::function<sph::RigidPose<D>(double t)>;

  explicit CoupledBodies(std::shared_ptr<RigidWorld> world);

  /// Couples `body` to the simulation. `solid` is the body's solid in the lab frame with the body
  /// where it is now (its centre-of-mass transform; velocities as set on the btRigidBody). The
  /// body is added to the world if it is not in it yet. With `motion` the body is kinematic and
  /// follows it from the simulation's current time (its btRigidBody should be kinematic too,
  /// mass 0). Returns the body's boundary index in the simulation.
  std::int32_t attach(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name,
                      std::unique_ptr<sph::BoundaryTreatment<D>> treatment, const sph::SolidGeometry<D>& solid,
                      Motion motion = {});

  /// The same with your own virtual particles instead of a solid (Simulation::add_body).
  std::int32_t attach(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name,
                      std::unique_ptr<sph::BoundaryTreatment<D>> treatment,
                      const std::vector<sph::VirtualParticle<D>>& particles, Motion motion = {});

  void advance(sph::Simulation<D>& sim, double t0, double dt, bool final) override;
  /// Velocity Verlet: each dynamic body's velocities corrected by dt/2 times the change of the
  /// fluid load's accelerations since advance(), so that over the step the load enters by the
  /// trapezoidal rule (gravity and Bullet's contacts as Bullet integrated them).
  void corrected(sph::Simulation<D>& sim, double t0, double dt) override;
  /// After a restart: sets every Bullet body from the pose the simulation restored, and Bullet's
  /// contact points from restore_state().
  void restored(sph::Simulation<D>& sim) override;
  /// Bullet's contact points (RigidWorld::contact_state), for the checkpoint.
  std::vector<double> state() const override;
  /// Keeps them for restored().
  void restore_state(const std::vector<double>& state) override;

  struct Coupled {
    btRigidBody* body;
    std::int32_t boundary;  ///< index in Simulation::boundaries()
    std::string name;
    Motion motion;  ///< empty for a dynamic body
  };
  const std::vector<Coupled>& bodies() const { return bodies_; }
  RigidWorld& world() { return *world_; }

 private:
  std::shared_ptr<RigidWorld> world_;
  std::vector<Coupled> bodies_;
  bool registered_ = false;
  std::vector<double> restored_contacts_;
  std::vector<sph::RigidLoad<D>> step_loads_;  ///< the loads advance() stepped Bullet with
  std::int32_t add(sph::Simulation<D>& sim, btRigidBody& body, const std::string& name, Motion motion,
                   const std::function<std::int32_t(const sph::RigidPose<D>&)>& lay);
};

extern template class CoupledBodies<2>;
extern template class CoupledBodies<3>;

}  // namespace coupling
