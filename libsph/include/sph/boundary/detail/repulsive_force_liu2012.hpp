#pragma once
/// The soft repulsive force of the coupled dynamic treatment (Liu, Shao & Chang 2012, eqs 15-18),
/// acting on a fluid particle i from a repulsive particle j:
///   F_ij = 0.01 c^2 chi f(eta) x_ij / r_ij^2                      (15)  [m/s^2]
///   chi = 1 - r_ij / (1.5 dd) for 0 < r_ij < 1.5 dd, else 0        (16)
///   eta = r_ij / (0.75 h_ij)                                       (17)
///   f = 2/3 (eta <= 2/3); 2 eta - 1.5 eta^2 (<= 1); 0.5 (2 - eta)^2 (< 2); 0   (18)
/// with dd the initial particle spacing and h_ij = (h_i + h_j)/2. Eq (15) is an acceleration
/// (c^2 x / r^2), added to dv/dt of the fluid particle directly.
#include <sph/real.hpp>

namespace sph::liu2012 {

/// chi of eq (16): 1 at contact, 0 from 1.5 dd on; continuous.
inline Real chi(Real r, Real dd) {
  const Real range = Real(1.5) * dd;
  return r > 0 && r < range ? 1 - r / range : Real(0);
}

/// f(eta) of eq (18): continuous (2/3 at eta = 2/3, 1/2 at eta = 1, 0 at eta = 2).
inline Real f(Real eta) {
  if (eta <= 0) return 0;
  if (eta <= Real(2) / 3) return Real(2) / 3;
  if (eta <= 1) return 2 * eta - Real(1.5) * eta * eta;
  if (eta < 2) return Real(0.5) * (2 - eta) * (2 - eta);
  return 0;
}

/// Magnitude factor of eq (15): the acceleration is factor * x_ij with x_ij = x_i - x_j.
inline Real repulsion_factor(Real r, Real c, Real dd, Real h_ij) {
  if (!(r > 0)) return 0;
  return Real(0.01) * c * c * chi(r, dd) * f(r / (Real(0.75) * h_ij)) / (r * r);
}

/// Factor of the contact variant (our addition, option `repulsion = "contact"`): eq (15) less its
/// magnitude at the lattice spacing dd, so |a| = 0.01 c^2 (chi f / r - chi f / dd |_{r = dd}) for
/// r < dd and 0 beyond. |eq 15| falls monotonically in r (chi and f do not rise, 1/r falls), so
/// this is positive below dd, continuous at dd, and grows like 1/r at contact: a particle resting
/// at the initial spacing feels nothing, one pushed closer a spring that stiffens.
inline Real contact_factor(Real r, Real c, Real dd, Real h_ij) {
  if (!(r > 0) || !(r < dd)) return 0;
  return repulsion_factor(r, c, dd, h_ij) - repulsion_factor(dd, c, dd, h_ij) * dd / r;
}

}  // namespace sph::liu2012
