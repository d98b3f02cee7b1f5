#include <sph/boundary/generalized_wall_adami2012.hpp>
#include <sph/boundary/detail/surface_contact.hpp>
#include <sph/boundary/detail/solid_layout.hpp>

#include <algorithm>

namespace sph {

template <int D>
void GeneralizedWallBoundary<D>::lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                                               std::int32_t body, ParticleSet<D>& particles) {
  lay_lattice_layer<D>(solid, settings, 0, support_layers(settings) * settings.dx, Kind::ghost, body, particles);
}

template <int D>
void GeneralizedWallBoundary<D>::update_virtual(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const auto& members = ctx.members;
  const auto& eos = ctx.settings.eos;
  const Vec<D> g = ctx.settings.gravity;
  const auto& fluid = ctx.fluid_neighbours;
  const std::size_t n = members.size();
  // Each thread over the members among its own particles (FluidNeighbours' split).
#pragma omp parallel
  for (auto [k, end] = fluid.split().range(n); k < end; ++k) {
    const std::uint32_t w = members[k];
    Real sw = 0, sp = 0;
    Vec<D> srx = Vec<D>::Zero(), sv = Vec<D>::Zero();
    for (std::uint32_t f : fluid.of(k)) {
      const Vec<D> xwf = P.x[w] - P.x[f];
      const Real W = ctx.kernel.W(xwf.norm());
      sw += W;
      sp += P.p[f] * W;
      srx += P.rho[f] * W * xwf;
      sv += W * P.v[f];
    }
    const Vec<D> vw = P.v_wall[w];
    if (sw <= 0) {
      P.p[w] = 0;
      P.rho[w] = eos.rho0;
      P.v[w] = vw;
      continue;
    }
    const Vec<D> a_wall = ctx.pose ? ctx.pose->acceleration_at(P.x[w]) : Vec<D>(Vec<D>::Zero());
    P.p[w] = std::max(Real(0), (sp + (g - a_wall).dot(srx)) / sw);
    P.rho[w] = eos.density(P.p[w]);
    P.v[w] = no_slip_ ? Vec<D>(2 * vw - sv / sw) : vw;
  }
}

template <int D>
void GeneralizedWallBoundary<D>::add_fluid_forces(StageContext<D>& ctx) {
  add_wall_contact(ctx, contact_);
}

template class GeneralizedWallBoundary<2>;
template class GeneralizedWallBoundary<3>;

}  // namespace sph
