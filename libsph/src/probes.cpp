#include <sph/probes.hpp>

namespace sph {

template <int D>
Real probe_pressure(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& point) {
  // A linear scan: probes are sampled at output intervals, not every pair loop.
  const Real r2max = kernel.support_radius() * kernel.support_radius();
  Real num = 0, den = 0;
  for (std::size_t j = 0; j < particles.size(); ++j) {
    if (particles.kind[j] != Kind::fluid) continue;
    const Real r2 = (particles.x[j] - point).squaredNorm();
    if (r2 >= r2max) continue;
    const Real w = kernel.W(std::sqrt(r2)) * particles.m[j] / particles.rho[j];
    num += particles.p[j] * w;
    den += w;
  }
  return den > 0 ? num / den : Real(0);
}

template Real probe_pressure<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&);
template Real probe_pressure<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&);

}  // namespace sph
