#include <sph/boundary/dynamic_crespo2007.hpp>
#include <sph/boundary/detail/surface_contact.hpp>
#include <sph/boundary/detail/solid_layout.hpp>

#include <algorithm>
#include <cmath>

namespace sph {

template <int D>
void DynamicBoundary<D>::lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                                       std::int32_t body, ParticleSet<D>& particles) {
  // Layers down to the support radius 2h below the surface, so that a fluid particle touching
  // the wall sees a full kernel support.
  lay_lattice_layer<D>(solid, settings, 0, support_layers(settings) * settings.dx, Kind::dynamic, body, particles);
}

template <int D>
void DynamicBoundary<D>::initialize(StageContext<D>& ctx) {
  // Start from the Shepard average of the neighbouring fluid's (hydrostatic) density, so the wall
  // holds the initial pressure instead of absorbing a start-up shock.
  auto& P = ctx.particles;
  for (std::size_t k = 0; k < ctx.members.size(); ++k) {
    const std::uint32_t b = ctx.members[k];
    Real num = 0, den = 0;
    for (std::uint32_t j : ctx.fluid_neighbours.of(k)) {
      const Real W = ctx.kernel.W((P.x[b] - P.x[j]).norm());
      num += P.m[j] * W;
      den += P.m[j] / P.rho[j] * W;
    }
    P.rho[b] = den > 0 ? std::max(num / den, ctx.settings.eos.rho0) : ctx.settings.eos.rho0;
    P.p[b] = ctx.settings.eos.pressure(P.rho[b]);
  }
}

template <int D>
void DynamicBoundary<D>::update_virtual(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const auto& members = ctx.members;
  // Each thread over the members among its own particles (FluidNeighbours' split): written by
  // one thread for all, the walls' p and v would leave their lines, which they share with the
  // other thread's fluid, in the wrong core, and that thread's next kick would wait to take them
  // back. Each member is written by one thread.
#pragma omp parallel
  for (auto [k, end] = ctx.fluid_neighbours.split().range(members.size()); k < end; ++k) {
    const std::uint32_t b = members[k];
    P.p[b] = ctx.settings.eos.pressure(P.rho[b]);
    P.v[b] = P.v_wall[b];
  }
}

template <int D>
void DynamicBoundary<D>::density_rates(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const auto& S = ctx.settings;
  const auto& members = ctx.members;
  const std::size_t n = members.size();
  const bool diffuse = diffused_ && S.diffusion != DensityDiffusion::none;
  const bool hydrostatic = S.diffusion == DensityDiffusion::fourtakas;
  const Real h = ctx.kernel.h(), eta2 = Real(0.01) * h * h;
  const Real delta_h_c0 = S.delta * h * S.eos.c0;
  const Vec<D> g_rho_c2 = S.gravity * (S.eos.rho0 / (S.eos.c0 * S.eos.c0));
  const auto& fluid = ctx.fluid_neighbours;
  // Each thread over the members among its own particles (FluidNeighbours' split).
#pragma omp parallel
  for (auto [k, end] = fluid.split().range(n); k < end; ++k) {
    const std::uint32_t b = members[k];
    Real dr = 0, diff = 0;
    for (std::uint32_t j : fluid.of(k)) {
      const Vec<D> xbj = P.x[b] - P.x[j];
      const Real r2 = xbj.squaredNorm();
      const Real F = ctx.kernel.F(std::sqrt(r2));
      dr += P.m[j] * (P.v[b] - P.v[j]).dot(F * xbj);  // eq (5)
      if (diffuse) {
        // The fluid's diffusion term with the wall particle as i (Simulation's fluid sums): it
        // relaxes rho_b toward the fluid's density carried hydrostatically to the wall particle.
        Real d = P.rho[j] - P.rho[b];
        if (hydrostatic) d += g_rho_c2.dot(xbj);
        diff -= 2 * d * F * r2 / (r2 + eta2) * (P.m[j] / P.rho[j]);
      }
    }
    ctx.density_rate[b] = dr + delta_h_c0 * diff;
  }
}

template <int D>
void DynamicBoundary<D>::after_density_update(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const Real rho0 = ctx.settings.eos.rho0;
  const auto& members = ctx.members;
  // On the members' split, as update_virtual.
#pragma omp parallel
  for (auto [k, end] = ctx.fluid_neighbours.split().range(members.size()); k < end; ++k)
    if (P.rho[members[k]] < rho0) P.rho[members[k]] = rho0;
}

template <int D>
void DynamicBoundary<D>::add_fluid_forces(StageContext<D>& ctx) {
  add_wall_contact(ctx, contact_);
}

template class DynamicBoundary<2>;
template class DynamicBoundary<3>;

}  // namespace sph
