// The strain rate and turbulent stress of each fluid particle (sph/turbulence.hpp), a pass of its
// own before the fluid's sums.
#include <sph/turbulence.hpp>

#include <Eigen/LU>

#include <cmath>

namespace sph {

template <int D>
void turbulent_stress(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                      const Settings<D>& settings, const WorkSplit& split, const std::vector<std::uint8_t>& in_sums,
                      const std::vector<Real>& volume, std::vector<Mat<D>>& strain, std::vector<Mat<D>>& tau_rho2) {
  const std::size_t n = P.size();
  strain.resize(n);
  tau_rho2.resize(n);
  const bool kgc = settings.kernel_gradient_correction;
  const bool kgc_walls = settings.kgc_walls;
  const Real min_det = settings.kgc_min_determinant;
  const Real support2 = kernel.support_radius() * kernel.support_radius();
#pragma omp parallel
  for (auto [i, end] = split.range(n); i < end; ++i) {
    if (P.kind[i] != Kind::fluid) {
      strain[i].setZero();
      tau_rho2[i].setZero();
      continue;
    }
    const Vec<D> xi = P.x[i], vi = P.v[i];
    // The gradient's sums over the pairs the correction applies to (fluid, and walls with
    // kgc_walls) and over the others, and M_i of the correction (as in the fluid's sums).
    Mat<D> G_corrected = Mat<D>::Zero(), G_plain = Mat<D>::Zero(), M = Mat<D>::Zero();
    for (std::uint32_t j : grid.neighbours(i)) {
      if (!in_sums[j]) continue;
      const Vec<D> xij = xi - P.x[j];
      const Real r2 = xij.squaredNorm();
      if (!(r2 < support2) || r2 == 0) continue;
      const Real F = kernel.F(std::sqrt(r2));
      const Real Vj = volume[j];
      const Vec<D> grad = F * xij;
      const Mat<D> term = (Vj * (P.v[j] - vi)) * grad.transpose();
      if (kgc) M.noalias() -= (Vj * F) * xij * xij.transpose();
      if (kgc && (P.kind[j] == Kind::fluid || kgc_walls)) G_corrected += term;
      else G_plain += term;
    }
    Mat<D> G = G_plain;
    if (kgc) {
      // sum_j V_j dv_j (L grad)^T = (sum_j V_j dv_j grad^T) L, L = M^-1 being symmetric.
      const Mat<D> L = std::abs(M.determinant()) > min_det ? Mat<D>(M.inverse()) : Mat<D>(Mat<D>::Identity());
      G.noalias() += G_corrected * L;
    } else {
      G += G_corrected;
    }
    const Mat<D> S = Real(0.5) * (G + G.transpose());
    strain[i] = S;
    tau_rho2[i] = stress_over_density<D>(settings, S) / P.rho[i];
  }
}

template void turbulent_stress<2>(const ParticleSet<2>&, const NeighbourGrid<2>&, const Kernel<2>&, const Settings<2>&,
                                  const WorkSplit&, const std::vector<std::uint8_t>&, const std::vector<Real>&,
                                  std::vector<Mat<2>>&, std::vector<Mat<2>>&);
template void turbulent_stress<3>(const ParticleSet<3>&, const NeighbourGrid<3>&, const Kernel<3>&, const Settings<3>&,
                                  const WorkSplit&, const std::vector<std::uint8_t>&, const std::vector<Real>&,
                                  std::vector<Mat<3>>&, std::vector<Mat<3>>&);

}  // namespace sph
