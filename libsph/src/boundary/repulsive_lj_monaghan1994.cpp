#include <sph/boundary/repulsive_lj_monaghan1994.hpp>
#include <sph/boundary/detail/solid_layout.hpp>

#include <cmath>

namespace sph {

template <int D>
void RepulsiveLJBoundary<D>::lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                                         std::int32_t body, ParticleSet<D>& particles) {
  lay_surface_line<D>(solid, settings, settings.dx / 2, Kind::repulsive, body, particles);
}

template <int D>
void RepulsiveLJBoundary<D>::add_fluid_forces(StageContext<D>& ctx) {
  // Scattered from the boundary line to its fluid neighbours, in member order on one thread:
  // the same sum whatever the thread count.
  auto& P = ctx.particles;
  const Real r0 = ctx.settings.dx;
  for (std::size_t k = 0; k < ctx.members.size(); ++k) {
    const std::uint32_t j = ctx.members[k];
    for (std::uint32_t i : ctx.fluid_neighbours.of(k)) {
      const Vec<D> xij = P.x[i] - P.x[j];
      const Real r2 = xij.squaredNorm();
      if (r2 >= r0 * r0 || r2 <= 0) continue;
      const Real s2 = r0 * r0 / r2;  // (r0/r)^2
      const Real s4 = s2 * s2;
      const Real s12 = s4 * s4 * s4;
      const Vec<D> a = strength_ * (s12 - s4) / r2 * xij;  // eq (10)
      ctx.acceleration[i] += a;
      ctx.wall_force[j] -= P.m[i] * a;  // the reaction on the body
    }
  }
}

template class RepulsiveLJBoundary<2>;
template class RepulsiveLJBoundary<3>;

}  // namespace sph
