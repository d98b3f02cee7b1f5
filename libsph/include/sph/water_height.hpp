#pragma once
/// Water-height gauges: the height of the free surface above a floor point, read on the particle
/// field as a wave gauge reads a tank (the SPHERIC Test 2 gauges H1-H4, Kleefsman et al. 2005).
#include <sph/kernel.hpp>
#include <sph/particles.hpp>

namespace sph {

/// Height of the water standing on the floor point `base`, along the unit vector `up`, at most
/// `top`: the lowest point of the vertical line above `start` (a height above `base`) at which the
/// kernel sum of volumes c(z) = sum_j V_j W(|x(z) - x_j|) (V_j = m_j / rho_j) falls below 1/2,
/// interpolated linearly between samples spaced `step` along the line.
///
/// c is about 1 inside the water and 1/2 on a free surface (half the kernel's support is filled),
/// the usual colour-function reading of an SPH surface (DualSPHysics' MeasureTool gauges use the
/// same threshold on the summed mass). The sum runs over every particle, the wall's too: the floor
/// counts as filled, so c does not dip at the floor, nor in the gap of about a spacing that the
/// dynamic walls keep between the floor's particles and the fluid (at dx = 0.06 m the lowest fluid
/// particles stood 0.08 m above the floor, not dx/2, and a fluid-only sum read 0 under 0.15 m of
/// water). A dry floor reads 0: at `start` = dx/2 above a floor of lattice particles the wall alone
/// gives c = 0.22 (Wendland C2, h = 1.33 dx). Only water connected to the floor counts, as a
/// resistance gauge counts it: a drop passing above the column is not water height.
///
/// A linear scan over the particles keeps the ones within the support radius of the line; the
/// line is then sampled on that short list (gauges are read at output intervals, not every step).
template <int D>
Real water_height(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& base, const Vec<D>& up,
                  Real start, Real top, Real step);

extern template Real water_height<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&, const Vec<2>&, Real,
                                     Real, Real);
extern template Real water_height<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&, const Vec<3>&, Real,
                                     Real, Real);

}  // namespace sph
