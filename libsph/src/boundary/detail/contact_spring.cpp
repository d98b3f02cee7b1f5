#include <sph/boundary/detail/contact_spring.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>

#include <cmath>

namespace sph {

template <int D>
void add_contact_spring(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const Real dd2 = dd * dd;
  // Scattered from the wall's particles to their fluid neighbours in member order, on one thread:
  // the same sums in the same order whatever the thread count.
  for (std::size_t k = 0; k < ctx.members.size(); ++k) {
    const std::uint32_t w = ctx.members[k];
    for (std::uint32_t i : ctx.fluid_neighbours.of(k)) {
      const Vec<D> xiw = P.x[i] - P.x[w];
      const Real r2 = xiw.squaredNorm();
      if (!(r2 < dd2)) continue;
      const Vec<D> a = liu2012::contact_factor(std::sqrt(r2), c0, dd, h) * xiw;
      ctx.acceleration[i] += a;
      ctx.wall_force[w] -= P.m[i] * a;
    }
  }
}

template void add_contact_spring<2>(StageContext<2>&);
template void add_contact_spring<3>(StageContext<3>&);

}  // namespace sph
