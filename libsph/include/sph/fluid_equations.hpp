#pragma once
/// The pair terms of the continuity equation (5) and the momentum equation (6), written once so
/// that the fluid's sums and the reaction on a wall or body (coupling) evaluate the same thing.
#include <sph/real.hpp>

#include <algorithm>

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
/// grad is grad_i W_ij (possibly corrected), F_plain the uncorrected (dW/dr)/r, inv_r2_eta2 is
/// 1 / (r^2 + eta^2) (the caller shares it with the density diffusion), p_rho2_* are p / rho^2.
/// Written with two divisions per pair (1/(r^2 + eta^2) and 1/(rho_i + rho_j)) and no branch:
/// the pair loop is bound by its arithmetic, and the sign of v_ij . x_ij is unpredictable.
template <int D>
inline Vec<D> pair_acceleration(const PairConstants& k, const Vec<D>& xij, Real r2, Real inv_r2_eta2,
                                const Vec<D>& vij, const Vec<D>& grad, Real F_plain, Real rho_i, Real rho_j,
                                Real p_rho2_i, Real p_rho2_j, Real m_j) {
  const Real inv_rs = Real(1) / (rho_i + rho_j);
  // Pi_ij = -alpha c0 h (v_ij . x_ij) / ((r^2 + eta^2) rho_mean) for approaching pairs (v.x < 0),
  // zero otherwise; 1 / rho_mean = 2 / (rho_i + rho_j). a_i -= m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad W.
  const Real vx_approach = std::min(vij.dot(xij), Real(0));
  const Real coef = m_j * (2 * k.alpha_c0_h * vx_approach * inv_r2_eta2 * inv_rs - (p_rho2_i + p_rho2_j));
  // Morris: 4 m_j (mu_i + mu_j) (x_ij . grad W) / ((rho_i + rho_j)^2 (r^2 + eta^2)) v_ij, with
  // x_ij . grad W = F r^2 from the plain gradient (the correction is for first derivatives).
  const Real visc = 8 * m_j * k.mu * F_plain * r2 * inv_r2_eta2 * inv_rs * inv_rs;
  return coef * grad + visc * vij;
}

}  // namespace sph
