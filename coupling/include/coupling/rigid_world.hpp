#pragma once
/// RigidWorld: owns a Bullet btDiscreteDynamicsWorld (Dbvt broadphase, sequential impulse solver)
/// whose gravity is the SPH case's. The per-step exchange with libsph (forces to Bullet, poses back
/// to the virtual particles) is built on top of it; see DESIGN.md "Rigid bodies through Bullet".
#include <memory>

class btDiscreteDynamicsWorld;
class btRigidBody;

namespace coupling {

class RigidWorld {
 public:
  /// gravity in m/s^2; dimension 2 restricts every added body to the x-y plane.
  RigidWorld(double gx, double gy, double gz, int dimension);
  ~RigidWorld();
  RigidWorld(const RigidWorld&) = delete;
  RigidWorld& operator=(const RigidWorld&) = delete;

  /// Adds a body (the world does not take ownership). In 2D its motion is restricted to the plane:
  /// linear factor (1,1,0), angular factor (0,0,1). Bodies never sleep.
  void add(btRigidBody& body);

  /// Advances exactly one step of dt seconds (stepSimulation(dt, 0): no substeps, no
  /// interpolation). Forces must be applied before every call: Bullet clears them.
  void step(double dt);

  int dimension() const { return dimension_; }
  btDiscreteDynamicsWorld& world();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int dimension_;
};

}  // namespace coupling
