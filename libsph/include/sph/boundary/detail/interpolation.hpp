#pragma once
/// Corrected kernel interpolation of density and velocity at a virtual particle from its
/// neighbours (Liu, Shao & Chang 2012, eqs 19-24):
/// - Shepard, eq (21): W^S_ij = W_ij / sum_j V_j W_ij, reproduces a constant field;
/// - MLS, eqs (22)-(24): W^M_ij = (beta_0 + beta . x_ij) W_ij with
///   beta = (sum_j V_j W_ij A_ij)^-1 e_1, A_ij = [1, x_ij^T; x_ij, x_ij x_ij^T], x_ij = x_i - x_j,
///   reproduces a linear field. Where the moment matrix is singular (neighbours on one line, or
///   too few) MLS falls back to Shepard.
/// Density follows eq (19), rho_i = sum_j m_j W^new_ij. Velocity is always the Shepard average
/// sum_j V_j v_j W^S_ij (the treatment mirrors it, eq 20): with the MLS weights the velocity
/// gradient at the wall is extrapolated into it and amplified by the mirroring, and still water
/// in a tank blew up (docs/boundary_treatments.md, "Choices made": MLS for density only).
#include <sph/kernel.hpp>
#include <sph/particles.hpp>

#include <Eigen/LU>

#include <cmath>
#include <string_view>

namespace sph {

enum class Interpolation { shepard, mls };

std::string_view interpolation_name(Interpolation m);
Interpolation parse_interpolation(std::string_view name);

template <int D>
struct Interpolated {
  Real rho = 0;
  Vec<D> v = Vec<D>::Zero();
  int count = 0;  ///< neighbours used; 0 means nothing to interpolate from
};

/// Interpolates at point xi over the neighbours j for which accept(j) holds, taking the density
/// rho_of(j) and velocity v_of(j) (so a treatment can feed what it stored for its own particles).
template <int D, class Neighbours, class Accept, class RhoOf, class VOf>
Interpolated<D> interpolate(const ParticleSet<D>& P, const Kernel<D>& kernel, const Vec<D>& xi,
                            const Neighbours& neighbours, Interpolation method, Accept accept, RhoOf rho_of,
                            VOf v_of) {
  using Moment = Eigen::Matrix<Real, D + 1, D + 1>;
  Interpolated<D> out;
  Real sum_vw = 0;
  Moment M = Moment::Zero();
  const Real inv_h = Real(1) / kernel.h();
  for (std::uint32_t j : neighbours) {
    if (!accept(j)) continue;
    const Vec<D> xij = xi - P.x[j];
    const Real W = kernel.W(xij.norm());
    if (W <= 0) continue;
    ++out.count;
    const Real vw = P.m[j] / rho_of(j) * W;
    sum_vw += vw;
    if (method == Interpolation::mls) {
      // Moments in units of h keep the matrix well scaled.
      Eigen::Matrix<Real, D + 1, 1> a;
      a[0] = 1;
      a.template tail<D>() = xij * inv_h;
      M.noalias() += vw * a * a.transpose();
    }
  }
  if (out.count == 0) return out;
  Real beta0 = 1 / sum_vw;
  Vec<D> beta = Vec<D>::Zero();
  bool mls = method == Interpolation::mls;
  if (mls) {
    Eigen::PartialPivLU<Moment> lu(M);
    // A relative determinant test: the moment matrix of a full support is about diag(S, S c, ...)
    // with S = sum V W and c ~ 0.2; neighbours on a line make it singular.
    const Real scale = std::pow(sum_vw, Real(D + 1));
    if (std::abs(lu.determinant()) > Real(1e-3) * scale) {
      const Eigen::Matrix<Real, D + 1, 1> b = lu.solve(Eigen::Matrix<Real, D + 1, 1>::Unit(0));
      beta0 = b[0];
      beta = b.template tail<D>() * inv_h;
    } else {
      mls = false;
    }
  }
  for (std::uint32_t j : neighbours) {
    if (!accept(j)) continue;
    const Vec<D> xij = xi - P.x[j];
    const Real W = kernel.W(xij.norm());
    if (W <= 0) continue;
    const Real Wn = (mls ? beta0 + beta.dot(xij) : beta0) * W;
    out.rho += P.m[j] * Wn;
    out.v += P.m[j] / rho_of(j) * W / sum_vw * v_of(j);
  }
  return out;
}

}  // namespace sph
