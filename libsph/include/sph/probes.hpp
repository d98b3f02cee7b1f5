#pragma once
/// Point measurements on the particle field.
#include <sph/kernel.hpp>
#include <sph/particles.hpp>
#include <sph/work_split.hpp>

#include <vector>

namespace sph {

/// Pressure at a point: Shepard interpolation over fluid particles, sum p_j V_j W / sum V_j W.
/// Only fluid particles are used, so every boundary treatment is read the same way (a wall
/// probe is placed a little inside the fluid, see the case runner). Returns 0, the atmospheric
/// gauge pressure, where no fluid particle lies within the support radius.
template <int D>
Real probe_pressure(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& point);

/// probe_pressure at each of `points`, in one pass over the particles shared among the threads
/// (each value the same bits as probe_pressure's at that point, for any number of threads).
/// Each thread reads the particles of its range of `split` (Simulation::split(), so that each
/// core reads the lines it writes in the steps; an even split by index without it).
template <int D>
std::vector<Real> probe_pressures(const ParticleSet<D>& particles, const Kernel<D>& kernel,
                                  const std::vector<Vec<D>>& points, const WorkSplit& split = WorkSplit{});

extern template std::vector<Real> probe_pressures<2>(const ParticleSet<2>&, const Kernel<2>&, const std::vector<Vec<2>>&,
                                                     const WorkSplit&);
extern template std::vector<Real> probe_pressures<3>(const ParticleSet<3>&, const Kernel<3>&, const std::vector<Vec<3>>&,
                                                     const WorkSplit&);
extern template Real probe_pressure<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&);
extern template Real probe_pressure<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&);

}  // namespace sph
