#pragma once
/// RigidWorld: owns a Bullet btDiscreteDynamicsWorld (Dbvt broadphase, sequential impulse solver)
/// whose gravity is the SPH case's (build it from Settings::gravity, so that the bodies and the
/// fluid fall alike). The per-step exchange with libsph (forces to Bullet, poses back
/// to the virtual particles) is CoupledBodies (coupled_bodies.hpp); see docs/design.md, "Rigid bodies
/// through Bullet".
///
/// In 2D a body is its outline extruded over a unit depth along z (|z| <= 0.5 m), so its mass and
/// inertia are per metre of depth, like the fluid's 2D particle masses.
/// In 3D a body is free in all six degrees of freedom; its mass is in kg and its inertia in
/// kg m^2 (principal moments about its centre of mass), like the fluid's particle masses rho0 dx^3.
#include <sph/real.hpp>

#include <array>
#include <memory>
#include <optional>
#include <vector>

class btCollisionShape;
class btDiscreteDynamicsWorld;
class btRigidBody;
class btTransform;

namespace coupling {

class RigidWorld {
 public:
  /// gravity in m/s^2; dimension 2 restricts every added body to the x-y plane, dimension 3
  /// leaves it free.
  RigidWorld(double gx, double gy, double gz, int dimension);
  /// The world of an SPH case: its gravity is the fluid's (Settings::gravity, z = 0 in 2D) and its
  /// dimension that of the vector, e.g. std::make_shared<RigidWorld>(settings.gravity).
  explicit RigidWorld(const sph::Vec<2>& gravity);
  explicit RigidWorld(const sph::Vec<3>& gravity);
  ~RigidWorld();
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;

  /// Adds a body the caller owns (it must outlive the world). In 2D its motion is restricted to
  /// the plane: linear factor (1,1,0), angular factor (0,0,1); in 3D its factors are left as they
  /// are (Bullet's default (1,1,1): free). Bodies never sleep.
  void add(btRigidBody& body);

  /// Creates, adds and owns a body of the given shape: mass > 0 a dynamic body (inertia from the
  /// shape, or the principal moments `inertia` about the centre of mass when given), mass 0 a
  /// kinematic one (moved by its prescribed motion, pushes others).
  btRigidBody& create_body(std::unique_ptr<btCollisionShape> shape, double mass, const btTransform& start,
                           std::optional<std::array<double, 3>> inertia = std::nullopt);

  /// A static box [lo, hi] (a tank wall) that bodies touch through Bullet's contact. In 2D z
  /// spans the unit depth (lo[2] and hi[2] are ignored); in 3D all three are used.
  void add_static_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi);

  /// Advances exactly one step of dt seconds (stepSimulation(dt, 0): no substeps, no
  /// interpolation). Forces must be applied before every call: Bullet clears them.
  void step(double dt);

  /// Whether the last step had contact points on the body: a persistent manifold of Bullet's
  /// dispatcher between it and another body holds at least one point (within Bullet's contact
  /// breaking threshold, so touching or about to).
  bool in_contact(const btRigidBody& body) const;

  /// Bullet's contact cache as numbers: every persistent manifold of the dispatcher, in its order,
  /// by the indices of its two bodies in the world, with every field of its contact points (the
  /// impulses cached for warm starting, lifetimes, friction directions). A restart needs it to
  /// continue a body in contact bit for bit: the solver starts from the cached impulses, and a
  /// manifold gathers its points (up to 4) over several steps.
  std::vector<double> contact_state() const;
  /// After a restart, with every body back at its pose: finds the colliding pairs at these poses
  /// (Bullet's collision detection, which creates the pairs' manifolds), puts back the points of
  /// contact_state() into the manifolds of the same pairs, empties the others, and orders the
  /// dispatcher's manifolds as they were. Nothing for an empty state (an older checkpoint).
  /// Bit for bit as long as the broadphase tracks the same pairs as before the restart (pairs of
  /// bodies whose boxes separated may linger in the uninterrupted run, empty; their place in the
  /// order is then lost). Throws std::runtime_error for a state that does not fit this world.
  void restore_contacts(const std::vector<double>& state);

  int dimension() const { return dimension_; }
  btDiscreteDynamicsWorld& world();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int dimension_;
};

}  // namespace coupling
