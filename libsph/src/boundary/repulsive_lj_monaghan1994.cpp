#include <sph/boundary/repulsive_lj_monaghan1994.hpp>
#include <sph/boundary/detail/member_forces.hpp>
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
  // From the boundary line to its fluid neighbours, in member order whatever the thread count
  // (detail::add_member_forces).
  const auto& P = ctx.particles;
  const Real r0 = ctx.settings.dx;
  detail::add_member_forces(ctx, [&](std::uint32_t j, std::uint32_t i, Vec<D>& a) {
    const Vec<D> xij = P.x[i] - P.x[j];
    const Real r2 = xij.squaredNorm();
    if (r2 >= r0 * r0 || r2 <= 0) return false;
    const Real s2 = r0 * r0 / r2;  // (r0/r)^2
    const Real s4 = s2 * s2;
    const Real s12 = s4 * s4 * s4;
    a = strength_ * (s12 - s4) / r2 * xij;  // eq (10)
    return true;
  });
}

template class RepulsiveLJBoundary<2>;
template class RepulsiveLJBoundary<3>;

}  // namespace sph
