#pragma once
/// Rigid motion of a wall or body: its pose and velocities, the load the fluid puts on it, and the
/// kinematics that carry its virtual particles along (docs/design.md, "Rigid bodies through Bullet"):
///   x_k = x_c + R r_k,   v_k = v_c + omega x (x_k - x_c),
/// with r_k the particle's position in body coordinates (ParticleSet::x_body).
///
/// Angular quantities have one component in 2D (about z) and three in 3D.
#include <sph/real.hpp>

#include <Eigen/Geometry>

#include <cmath>

namespace sph {

template <int D>
using AngularVec = Eigen::Matrix<Real, D == 2 ? 1 : 3, 1>;

/// omega x r: in 2D omega is about z, so the result is omega (-r_y, r_x).
template <int D>
inline Vec<D> angular_cross(const AngularVec<D>& omega, const Vec<D>& r) {
  if constexpr (D == 2) return Vec<2>(-omega[0] * r.y(), omega[0] * r.x());
  else return omega.cross(r);
}

/// r x f, the moment of force f applied at arm r (z component in 2D).
template <int D>
inline AngularVec<D> moment_of(const Vec<D>& r, const Vec<D>& f) {
  if constexpr (D == 2) return AngularVec<2>(r.x() * f.y() - r.y() * f.x());
  else return r.cross(f);
}

/// Where a rigid body is and how it moves: centre of mass, orientation (body to lab), velocity of
/// the centre and angular velocity, and their rates (the treatments whose wall pressure carries
/// the fluid's momentum balance into the wall need the wall's acceleration, Adami et al. 2012
/// eq 27).
template <int D>
struct RigidPose {
  Vec<D> centre = Vec<D>::Zero();
  Mat<D> rotation = Mat<D>::Identity();
  Vec<D> velocity = Vec<D>::Zero();
  AngularVec<D> omega = AngularVec<D>::Zero();
  Vec<D> acceleration = Vec<D>::Zero();     ///< of the centre
  AngularVec<D> alpha = AngularVec<D>::Zero();  ///< angular acceleration

  /// Lab position of body coordinates r.
  Vec<D> to_lab(const Vec<D>& r) const { return centre + rotation * r; }
  /// Body coordinates of lab position x.
  Vec<D> to_body(const Vec<D>& x) const { return rotation.transpose() * (x - centre); }
  /// Velocity of the rigid motion at lab position x.
  Vec<D> velocity_at(const Vec<D>& x) const { return velocity + angular_cross<D>(omega, x - centre); }
  /// Acceleration of the rigid motion at lab position x: a + alpha x r + omega x (omega x r).
  Vec<D> acceleration_at(const Vec<D>& x) const {
    const Vec<D> r = x - centre;
    return acceleration + angular_cross<D>(alpha, r) + angular_cross<D>(omega, angular_cross<D>(omega, r));
  }
};

/// The fluid's load on a body: force and torque about the body's centre [N, N m; per metre of
/// depth in 2D]. The reaction of what the body's virtual particles exert on the fluid.
template <int D>
struct RigidLoad {
  Vec<D> force = Vec<D>::Zero();
  AngularVec<D> torque = AngularVec<D>::Zero();
};

/// Rotation by angle theta about z (2D).
inline Mat<2> rotation_2d(Real theta) {
  Mat<2> R;
  R << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return R;
}

}  // namespace sph
