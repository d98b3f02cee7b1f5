#pragma once
/// The pair terms of the continuity equation (5) and the momentum equation (6), written once so
/// that the fluid's sums and the reaction on a wall or body (coupling) evaluate the same thing.
#include <sph/real.hpp>

namespace sph {

/// Constants of the pair terms for one stage.
struct PairConstants {
  Real h;          ///< smoothing length
  Real eta2;       ///< 0.01 h^2, keeps 1/r^2 finite (eq 6)
  Real alpha_c0_h; ///< alpha c0 h of the artificial viscosity (0 switches it off for a pair)
  Real mu;         ///< dynamic viscosity of the fluid [Pa s]
};

/// Acceleration of particle i due to neighbour j (everything but gravity and wall-specific forces):
/// the symmetric pressure term of eq (6), Morris's laminar viscosity (second term of eq (6)) and
/// Monaghan's artificial viscosity with the linear term only (alpha, paper section 2).
/// grad is grad_i W_ij (possibly corrected), F_plain the uncorrected (dW/dr)/r.
/// p_rho2_* are p / rho^2.
template <int D>
inline Vec<D> pair_acceleration(const PairConstants& k, const Vec<D>& xij, Real r2, const Vec<D>& vij,
                                const Vec<D>& grad, Real F_plain, Real rho_i, Real rho_j,
                                Real p_rho2_i, Real p_rho2_j, Real m_j) {
  Real coef = -m_j * (p_rho2_i + p_rho2_j);
  const Real vx = vij.dot(xij);
  if (vx < 0) {
    // Pi_ij = -alpha c0 h (v_ij . x_ij) / ((r^2 + eta^2) rho_mean); a_i -= m_j Pi_ij grad W
    const Real rho_mean = Real(0.5) * (rho_i + rho_j);
    coef += m_j * k.alpha_c0_h * vx / ((r2 + k.eta2) * rho_mean);
  }
  // Morris: 4 m_j (mu_i + mu_j) (x_ij . grad W) / ((rho_i + rho_j)^2 (r^2 + eta^2)) v_ij, with
  // x_ij . grad W = F r^2 from the plain gradient (the correction is for first derivatives).
  const Real rs = rho_i + rho_j;
  const Real visc = 8 * m_j * k.mu * F_plain * r2 / (rs * rs * (r2 + k.eta2));
  return coef * grad + visc * vij;
}

}  // namespace sph
