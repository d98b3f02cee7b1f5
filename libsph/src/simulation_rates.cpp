// Simulation: the rates of one stage. The fluid's continuity (eq 5) and momentum (eq 6) sums with
// the kernel gradient correction, the treatments' virtual particles and extra forces, and the
// bodies' loads as the exact reaction of what their particles add to the fluid.
#include <sph/fluid_equations.hpp>
#include <sph/simulation.hpp>
#include <sph/turbulence.hpp>

#include "pair_geometry.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace sph {

namespace {

/// Constants of the pair terms between fluid particles, and between a fluid and a virtual
/// particle (artificial viscosity with the wall only if the settings say so).
template <int D>
PairConstants fluid_pair_constants(const Settings<D>& settings, const Kernel<D>& kernel) {
  const Real h = kernel.h();
  return PairConstants{h, Real(0.01) * h * h, settings.alpha * settings.eos.c0 * h, settings.viscosity};
}
template <int D>
PairConstants wall_pair_constants(const Settings<D>& settings, const Kernel<D>& kernel) {
  // Artificial viscosity regularises the fluid; between fluid and virtual particles it acts as a
  // wall friction of viscosity ~ alpha c0 h / 8, unless the walls are told to take it.
  PairConstants k = fluid_pair_constants(settings, kernel);
  if (!settings.wall_artificial_viscosity) k.alpha_c0_h = 0;
  return k;
}



/// The fluid's continuity and momentum sums with the kernel and the switches fixed at compile
/// time, so the pair loop has no branch on them. With the kernel gradient correction, each fluid
/// particle's matrix L_i is built from the same neighbours just before its sums (it needs only
/// i's own neighbours), and stored in kgc for the bodies' reactions. With TURBULENCE the eddy
/// stress's divergence sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij is added
/// (sph/turbulence.hpp: tau_rho2 from its pass, a virtual particle taking the fluid particle's
/// own; the plain gradient, so the pair term is antisymmetric and conserves momentum).
template <int D, KernelType K, bool KGC, bool DIFFUSION, bool HYDROSTATIC, bool TURBULENCE>
void fluid_sums(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                const Settings<D>& settings, const WorkSplit& split, WorkSplit::Stealing& chunks,
                const std::vector<std::uint8_t>& in_sums,
                const std::vector<Real>& p_rho2, const std::vector<Real>& volume,
                std::vector<Mat<D>>& kgc, std::vector<Vec<D>>& accel, std::vector<Real>& drho,
                const std::vector<Mat<D>>& tau_rho2, const std::vector<std::uint8_t>& skipped) {
  const std::size_t n = P.size();
  const Real h = kernel.h();
  const PairConstants k = fluid_pair_constants(settings, kernel);
  const PairConstants k_wall = wall_pair_constants(settings, kernel);
  const Real delta_h_c0 = settings.delta * h * settings.eos.c0;
  // Hydrostatic density difference rho_j - rho_i of still water: rho0 g . (x_j - x_i) / c0^2.
  const Vec<D> g_rho_c2 = settings.gravity * (settings.eos.rho0 / (settings.eos.c0 * settings.eos.c0));
  const Vec<D> gravity = settings.gravity;
  const bool kgc_walls = settings.kgc_walls;
  const Real min_det = settings.kgc_min_determinant;
  const Real support2 = kernel.support_radius() * kernel.support_radius();
  if constexpr (KGC) kgc.resize(n);

#pragma omp parallel
  {
    PairGeometry<D> pairs;  // this thread's neighbours of its current i
    pairs.hold(64);
    const Kernel<D> local_kernel = kernel;
    // The step's split (WorkSplit): ranges of equal pair work, not of equal particle count (the
    // particles are ordered by cell, so an even split by index gives one thread the floor's
    // rows, full of fluid, and the other the tall walls' rows, with little). Each i's sums are
    // made by one thread in its list's order, so any split gives the same bits. Each thread's
    // time for its own range goes to the split, which follows the threads' speeds; a thread that
    // runs out of its range takes chunks from the end of another's (WorkSplit::Stealing), so a
    // thread the machine slows within a loop (another process on its core) is relieved there.
    const double started = omp_get_wtime();
    bool recorded = false, own = true;
    std::size_t first = 0, last = 0;
    while (chunks.next(first, last, own)) {
      if (!own && !recorded) {  // own range done: its time is this thread's speed
        split.record(omp_get_wtime() - started);
        recorded = true;
      }
      for (std::size_t i = first; i < last; ++i) {
        if (P.kind[i] != Kind::fluid || (!skipped.empty() && skipped[i])) continue;
        const Vec<D> xi = P.x[i], vi = P.v[i];
        // The neighbours in the sums and inside the support (the list may hold a Verlet skin
        // beyond it), kept without a branch per candidate as in the list's build.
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
          np += static_cast<std::size_t>((in_sums[j] != 0) & (r2 < support2));
        }
        // All kept pairs are inside the support: F_inside has no branch, and the loop vectorises
        // (on a local copy of the kernel, which the stores to Fs cannot alias).
        for (std::size_t q = 0; q < np; ++q) Fs[q] = local_kernel.template F_inside<K>(std::sqrt(r2s[q]));
        Mat<D> L;
        if constexpr (KGC) {
          // M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij = -sum_j V_j F x_ij x_ij^T (symmetric), so
          // the corrected gradient L_i grad W with L_i = M_i^-1 differentiates linear fields exactly.
          Mat<D> M = Mat<D>::Zero();
          for (std::size_t q = 0; q < np; ++q) M.noalias() -= (volume[js[q]] * Fs[q]) * xs[q] * xs[q].transpose();
          L = std::abs(M.determinant()) > min_det ? Mat<D>(M.inverse()) : Mat<D>(Mat<D>::Identity());
          kgc[i] = L;
        }
        const Real rhoi = P.rho[i], pri = p_rho2[i];
        // p_i / rho_i^2 in a pair with a virtual particle whose treatment keeps the fluid's tension
        // out (in_sums bit 1: Settings::wall_tension off, or BoundaryTreatment::fluid_tension_enters).
        const Real pri_pushing = std::max(pri, Real(0));
        [[maybe_unused]] Mat<D> taui;
        if constexpr (TURBULENCE) taui = tau_rho2[i];
        Vec<D> a = Vec<D>::Zero();
        Real dr = 0, diff = 0;
        for (std::size_t q = 0; q < np; ++q) {
          const std::uint32_t j = js[q];
          const Vec<D>& xij = xs[q];
          const Real r2 = r2s[q], F = Fs[q];
          Vec<D> grad = F * xij;
          const bool fluid_j = P.kind[j] == Kind::fluid;
          // A virtual particle carries the fluid particle's own stress (sph/turbulence.hpp), the
          // plain gradient.
          if constexpr (TURBULENCE) a.noalias() += P.m[j] * ((taui + (fluid_j ? tau_rho2[j] : taui)) * grad);
          if constexpr (KGC) {
            const Vec<D> corrected = L * grad;
            grad = (fluid_j || kgc_walls) ? corrected : grad;  // a select: fluid and wall neighbours alternate
          }
          const Vec<D> vij = vi - P.v[j];
          const Real mj = P.m[j];
          const Real inv_r2_eta2 = Real(1) / (r2 + k.eta2);
          // eq (5); a treatment may have its particles enter it at the wall's velocity (in_sums bit 2)
          dr += mj * ((in_sums[j] & 4) ? Vec<D>(vi - P.v_wall[j]) : vij).dot(grad);
          a += pair_acceleration<D>(fluid_j ? k : k_wall, xij, r2, inv_r2_eta2, vij, grad, F, rhoi, P.rho[j],
                                    (in_sums[j] & 2) ? pri_pushing : pri, p_rho2[j], mj);
          if constexpr (DIFFUSION) {
            // psi_ji . grad W_ij V_j with psi_ji = 2 (rho_j - rho_i) x_ji / r^2 and x_ji . grad W =
            // -F r^2 (plain gradient): the term is -2 (rho_j - rho_i) F r^2 / (r^2 + eta^2) V_j,
            // between fluid particles only; selected, not branched on (fluid and wall neighbours
            // alternate in no pattern a predictor learns).
            Real d = P.rho[j] - rhoi;
            if constexpr (HYDROSTATIC) d += g_rho_c2.dot(xij);
            const Real term = 2 * d * F * r2 * inv_r2_eta2 * volume[j];
            diff -= fluid_j ? term : Real(0);
          }
        }
        accel[i] = a + gravity;
        drho[i] = dr + delta_h_c0 * diff;
      }
    }
    if (!recorded) split.record(omp_get_wtime() - started);
  }
}

template <int D, KernelType K, bool KGC, bool TURBULENCE>
void fluid_sums_diffusion(DensityDiffusion diffusion, auto&&... args) {
  switch (diffusion) {
    case DensityDiffusion::none: return fluid_sums<D, K, KGC, false, false, TURBULENCE>(args...);
    case DensityDiffusion::molteni: return fluid_sums<D, K, KGC, true, false, TURBULENCE>(args...);
    case DensityDiffusion::fourtakas: return fluid_sums<D, K, KGC, true, true, TURBULENCE>(args...);
  }
}

template <int D, KernelType K, bool KGC>
void fluid_sums_turbulence(bool turbulence, DensityDiffusion diffusion, auto&&... args) {
  if (turbulence) fluid_sums_diffusion<D, K, KGC, true>(diffusion, args...);
  else fluid_sums_diffusion<D, K, KGC, false>(diffusion, args...);
}

template <int D, KernelType K>
void fluid_sums_kgc(bool kgc, bool turbulence, DensityDiffusion diffusion, auto&&... args) {
  if (kgc) fluid_sums_turbulence<D, K, true>(turbulence, diffusion, args...);
  else fluid_sums_turbulence<D, K, false>(turbulence, diffusion, args...);
}

}  // namespace

template <int D>
void Simulation<D>::fluid_rates() {
  const bool kgc = settings_.kernel_gradient_correction;
  const bool turbulence = settings_.turbulence != Turbulence::off;
  // The eddy stress of every fluid particle first: the momentum sum of i reads its neighbours'.
  if (turbulence)
    sph::turbulent_stress<D>(particles_, grid_, kernel_, settings_, split_, fluid_chunks_, in_sums_, volume_, strain_,
                             tau_rho2_);
  fluid_chunks_.prepare(split_, particles_.size(), omp_get_max_threads());
  if (kernel_.type() == KernelType::wendland_c2)
    fluid_sums_kgc<D, KernelType::wendland_c2>(kgc, turbulence, settings_.diffusion, particles_, grid_, kernel_,
                                                settings_, split_, fluid_chunks_, in_sums_, p_rho2_, volume_, kgc_,
                                                accel_, drho_, tau_rho2_, rates_skipped_);
  else
    fluid_sums_kgc<D, KernelType::cubic_spline>(kgc, turbulence, settings_.diffusion, particles_, grid_, kernel_,
                                                 settings_, split_, fluid_chunks_, in_sums_, p_rho2_, volume_, kgc_,
                                                 accel_, drho_, tau_rho2_, rates_skipped_);
}

template <int D>
void Simulation<D>::evaluate_rates(double t, bool fluid_pressures_set) {
  const std::size_t n = particles_.size();
  auto& P = particles_;
  // The fluid's pressure first: treatments that carry it into the wall (generalized_wall's eq 27,
  // coupled_dynamic's hydrostatic virtual pressure) must read p = EOS(rho) of this stage's
  // densities, not those of the step's start, or the wall lags the fluid by half a step. A kick
  // that has just moved the densities makes them in its own pass (fluid_pressures_set), which
  // spares the threads a parallel region of their own every step (a fork and a join, costly
  // beside a loop this short).
  {
    PhaseTimer timer(phase_times_, Phase::virtual_update);
    if (!fluid_pressures_set) {
#pragma omp parallel
      for (auto [i, end] = split_.range(n); i < end; ++i)
        if (P.kind[i] == Kind::fluid) P.p[i] = settings_.eos.pressure(P.rho[i]);
    }
    for (auto& b : boundaries_) {
      auto ctx = context(b, t);
      b.treatment->update_virtual(ctx);
    }
  }
  {
    PhaseTimer timer(phase_times_, Phase::fluid_sums);
#pragma omp parallel
    for (auto [i, end] = split_.range(n); i < end; ++i) {
      p_rho2_[i] = P.p[i] / (P.rho[i] * P.rho[i]);
      volume_[i] = P.m[i] / P.rho[i];
      if (P.kind[i] != Kind::fluid) {
        accel_[i].setZero();
        drho_[i] = 0;
      }
      wall_force_[i].setZero();
    }
    fluid_rates();
  }
  PhaseTimer timer(phase_times_, Phase::boundary_forces);
  for (auto& b : boundaries_) {
    const bool loaded = b.rigid || settings_.wall_loads;
    if (loaded) body_reactions(b);
    auto ctx = context(b, t);
    b.treatment->add_fluid_forces(ctx);
    if (b.treatment->evolves_density()) b.treatment->density_rates(ctx);
    if (!loaded) continue;
    // The body's load: the sum of its particles' forces, the torque about its centre (eq 28 of
    // the paper sums the same forces over the body's boundary particles).
    RigidLoad<D> load;
    for (std::uint32_t j : b.members) {
      if (is_halo(j)) continue;  // its own rank adds it
      load.force += wall_force_[j];
      load.torque += moment_of<D>(P.x[j] - b.pose.centre, wall_force_[j]);
    }
    b.load = load;
  }
  if (ranks_) {
    // Over several ranks a load is the sum of every rank's share, added in rank order, so each
    // rank moves its bodies by the same load (and Bullet steps the same world on every rank).
    std::vector<double> loads;
    for (const auto& b : boundaries_) {
      if (!(b.rigid || settings_.wall_loads)) continue;
      for (int d = 0; d < D; ++d) loads.push_back(double(b.load.force[d]));
      for (Eigen::Index d = 0; d < b.load.torque.size(); ++d) loads.push_back(double(b.load.torque[d]));
    }
    ranks_->sum(loads);
    std::size_t k = 0;
    for (auto& b : boundaries_) {
      if (!(b.rigid || settings_.wall_loads)) continue;
      for (int d = 0; d < D; ++d) b.load.force[d] = Real(loads[k++]);
      for (Eigen::Index d = 0; d < b.load.torque.size(); ++d) b.load.torque[d] = Real(loads[k++]);
    }
  }
}

template <int D>
void Simulation<D>::body_reactions(Boundary<D>& b) {
  // The force of the fluid on each virtual particle j of the body: minus what j adds to its
  // fluid neighbours' momentum in the fluid's sums, m_i a_ij, evaluated with the same pair terms
  // (and the same corrected gradient) as fluid_sums. Each j gathers over its own neighbours, so
  // the sum is thread-count independent.
  const auto& P = particles_;
  const PairConstants k_wall = wall_pair_constants(settings_, kernel_);
  const bool kgc = settings_.kernel_gradient_correction && settings_.kgc_walls;
  const bool turbulence = settings_.turbulence != Turbulence::off;
  const auto& members = b.members;
  const auto& fluid = b.fluid_neighbours;
  const std::size_t n = members.size();
  // Each thread over the members among its own particles (FluidNeighbours' split).
#pragma omp parallel
  for (auto [q, end] = fluid.split().range(n); q < end; ++q) {
    const std::uint32_t j = members[q];
    if (!in_sums_[j]) continue;
    // The fluid's p_i / rho_i^2 as fluid_sums put it into the pair (tension dropped if bit 1).
    const bool pushing = in_sums_[j] & 2;
    // A slot every rank keeps (slots_per_rank) counts its pairs with this rank's own fluid: the
    // copies' pairs are their owners' to count.
    const bool own_fluid_only = is_slot(j);
    auto pi_rho2 = [&](std::uint32_t i) { return pushing ? std::max(p_rho2_[i], Real(0)) : p_rho2_[i]; };
    Vec<D> f = Vec<D>::Zero();
    for (std::uint32_t i : fluid.of(q)) {
      if (own_fluid_only && is_halo(i)) continue;
      const Vec<D> xij = P.x[i] - P.x[j];
      const Real r2 = xij.squaredNorm();
      const Real F = kernel_.F(std::sqrt(r2));
      Vec<D> grad = F * xij;
      // The eddy stress's pair term as fluid_sums adds it (plain gradient, the virtual particle
      // carrying the fluid particle's stress).
      if (turbulence) f -= P.m[i] * P.m[j] * (2 * tau_rho2_[i] * grad);
      if (kgc) grad = kgc_[i] * grad;
      const Vec<D> vij = P.v[i] - P.v[j];
      f -= P.m[i] * pair_acceleration<D>(k_wall, xij, r2, Real(1) / (r2 + k_wall.eta2), vij, grad, F, P.rho[i],
                                          P.rho[j], pi_rho2(i), p_rho2_[j], P.m[j]);
    }
    wall_force_[j] += f;
  }
}

#define SPH_RATES(D)                                        \
  template void Simulation<D>::fluid_rates();               \
  template void Simulation<D>::evaluate_rates(double, bool); \
  template void Simulation<D>::body_reactions(Boundary<D>&);
SPH_RATES(2)
SPH_RATES(3)
#undef SPH_RATES

}  // namespace sph
