// The strain rate and turbulent stress of each fluid particle (sph/turbulence.hpp), a pass of its
// own before the fluid's sums, with the fluid sums' loop structure: the kernel type fixed at
// compile time, each i's pairs inside the support kept in arrays so that the kernel factors
// vectorise, and chunks a finished thread takes from a slower one's range.
#include <sph/turbulence.hpp>

#include "pair_geometry.hpp"

#include <Eigen/LU>

#include <cmath>

namespace sph {

namespace {

template <int D, KernelType K, bool KGC>
void strain_and_stress(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                       const Settings<D>& settings, WorkSplit::Stealing& chunks,
                       const std::vector<std::uint8_t>& in_sums, const std::vector<Real>& volume,
                       std::vector<Mat<D>>& strain, std::vector<Mat<D>>& tau_rho2) {
  const bool kgc_walls = settings.kgc_walls;
  const Real min_det = settings.kgc_min_determinant;
  const Real support2 = kernel.support_radius() * kernel.support_radius();
#pragma omp parallel
  {
    PairGeometry<D> pairs;
    pairs.hold(64);
    const Kernel<D> local_kernel = kernel;
    std::size_t first = 0, last = 0;
    bool own = true;
    // Which thread computes an i changes no bit: each i is made by one thread in its list's order.
    while (chunks.next(first, last, own)) {
      for (std::size_t i = first; i < last; ++i) {
        if (P.kind[i] != Kind::fluid) {
          strain[i].setZero();
          tau_rho2[i].setZero();
          continue;
        }
        const Vec<D> xi = P.x[i], vi = P.v[i];
        const auto candidates = grid.neighbours(i);
        pairs.hold(candidates.size());
        Vec<D>* const xs = pairs.xij.data();
        Real* const r2s = pairs.r2.data();
        Real* const Fs = pairs.F.data();
        std::uint32_t* const js = pairs.j.data();
        std::size_t np = 0;
        for (std::uint32_t j : candidates) {
          const Vec<D> xij = xi - P.x[j];
          const Real r2 = xij.squaredNorm();
          xs[np] = xij;
          r2s[np] = r2;
          js[np] = j;
          np += static_cast<std::size_t>((in_sums[j] != 0) & (r2 < support2) & (r2 > 0));
        }
        for (std::size_t q = 0; q < np; ++q) Fs[q] = local_kernel.template F_inside<K>(std::sqrt(r2s[q]));
        // The gradient's sums over the pairs the correction applies to (fluid, and walls with
        // kgc_walls) and over the others, and M_i of the correction (as in the fluid's sums).
        // Component by component in scalars: a small matrix accumulated through Eigen's
        // temporaries goes through memory every pair and stalls on its own stores.
        Real gc[D][D] = {}, gp[D][D] = {}, m[D][D] = {};
        for (std::size_t q = 0; q < np; ++q) {
          const std::uint32_t j = js[q];
          const Real VF = volume[j] * Fs[q];
          const Vec<D> dv = VF * (P.v[j] - vi);
          const Vec<D>& x = xs[q];
          // which sum the pair goes to, selected without a branch (fluid and wall neighbours
          // alternate in no pattern a predictor learns)
          const Real corrected = (KGC && (P.kind[j] == Kind::fluid || kgc_walls)) ? Real(1) : Real(0);
          for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) {
              const Real t = dv[a] * x[b];
              gc[a][b] += corrected * t;
              gp[a][b] += (1 - corrected) * t;
              if constexpr (KGC) m[a][b] -= VF * x[a] * x[b];
            }
        }
        Mat<D> G, G_corrected, M;
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) {
            G(a, b) = gp[a][b];
            G_corrected(a, b) = gc[a][b];
            M(a, b) = m[a][b];
          }
        if constexpr (KGC) {
          // sum_j V_j dv_j (L grad)^T = (sum_j V_j dv_j grad^T) L, L = M^-1 being symmetric.
          const Mat<D> L = std::abs(M.determinant()) > min_det ? Mat<D>(M.inverse()) : Mat<D>(Mat<D>::Identity());
          G.noalias() += G_corrected * L;
        }
        const Mat<D> S = Real(0.5) * (G + G.transpose());
        strain[i] = S;
        tau_rho2[i] = stress_over_density<D>(settings, S) / P.rho[i];
      }
    }
  }
}

template <int D, KernelType K>
void strain_and_stress_kgc(bool kgc, auto&&... args) {
  if (kgc) strain_and_stress<D, K, true>(args...);
  else strain_and_stress<D, K, false>(args...);
}

}  // namespace

template <int D>
void turbulent_stress(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                      const Settings<D>& settings, const WorkSplit& split, WorkSplit::Stealing& chunks,
                      const std::vector<std::uint8_t>& in_sums, const std::vector<Real>& volume,
                      std::vector<Mat<D>>& strain, std::vector<Mat<D>>& tau_rho2) {
  const std::size_t n = P.size();
  strain.resize(n);
  tau_rho2.resize(n);
  chunks.prepare(split, n, omp_get_max_threads());
  const bool kgc = settings.kernel_gradient_correction;
  if (kernel.type() == KernelType::wendland_c2)
    strain_and_stress_kgc<D, KernelType::wendland_c2>(kgc, P, grid, kernel, settings, chunks, in_sums, volume, strain,
                                                      tau_rho2);
  else
    strain_and_stress_kgc<D, KernelType::cubic_spline>(kgc, P, grid, kernel, settings, chunks, in_sums, volume, strain,
                                                       tau_rho2);
}

template void turbulent_stress<2>(const ParticleSet<2>&, const NeighbourGrid<2>&, const Kernel<2>&, const Settings<2>&,
                                  const WorkSplit&, WorkSplit::Stealing&, const std::vector<std::uint8_t>&,
                                  const std::vector<Real>&, std::vector<Mat<2>>&, std::vector<Mat<2>>&);
template void turbulent_stress<3>(const ParticleSet<3>&, const NeighbourGrid<3>&, const Kernel<3>&, const Settings<3>&,
                                  const WorkSplit&, WorkSplit::Stealing&, const std::vector<std::uint8_t>&,
                                  const std::vector<Real>&, std::vector<Mat<3>>&, std::vector<Mat<3>>&);

}  // namespace sph
