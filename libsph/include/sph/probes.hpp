#pragma once
/// Point measurements on the particle field.
#include <sph/kernel.hpp>
#include <sph/particles.hpp>

namespace sph {

/// Pressure at a point: Shepard interpolation over fluid particles, sum p_j V_j W / sum V_j W.
/// Only fluid particles are used, so every boundary treatment is read the same way (a wall
/// probe is placed a little inside the fluid, see the case runner). Returns 0, the atmospheric
/// gauge pressure, where no fluid particle lies within the support radius.
template <int D>
Real probe_pressure(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& point);

extern template Real probe_pressure<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&);
extern template Real probe_pressure<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&);

}  // namespace sph
