#include <sph/boundary/detail/contact_spring.hpp>
#include <sph/boundary/detail/member_forces.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>

#include <cmath>

namespace sph {

template <int D>
void add_contact_spring(StageContext<D>& ctx) {
  const auto& P = ctx.particles;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const Real dd2 = dd * dd;
  // The force on fluid particle i from wall particle w, when i is closer than dx.
  detail::add_member_forces(ctx, [&](std::uint32_t w, std::uint32_t i, Vec<D>& a) {
    const Vec<D> xiw = P.x[i] - P.x[w];
    const Real r2 = xiw.squaredNorm();
    if (!(r2 < dd2)) return false;
    a = liu2012::contact_factor(std::sqrt(r2), c0, dd, h) * xiw;
    return true;
  });
}

template void add_contact_spring<2>(StageContext<2>&);
template void add_contact_spring<3>(StageContext<3>&);

}  // namespace sph
