#include <sph/water_height.hpp>

#include <cmath>
#include <vector>

namespace sph {

template <int D>
Real water_height(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& base, const Vec<D>& up,
                  Real start, Real top, Real step) {
  const Real radius = kernel.support_radius();
  // The particles (fluid and wall) within the support of some point of the line segment [base, base + top up].
  struct Near {
    Real along;   // coordinate along the line
    Real across2;  // squared distance from the line
    Real volume;
  };
  std::vector<Near> near;
  for (std::size_t j = 0; j < particles.size(); ++j) {
    const Vec<D> r = particles.x[j] - base;
    const Real along = r.dot(up);
    if (along < start - radius || along > top + radius) continue;
    const Real across2 = (r - along * up).squaredNorm();
    if (across2 >= radius * radius) continue;
    near.push_back({along, across2, particles.m[j] / particles.rho[j]});
  }
  auto colour = [&](Real z) {
    Real c = 0;
    for (const auto& q : near) {
      const Real dz = q.along - z;
      const Real r2 = q.across2 + dz * dz;
      if (r2 < radius * radius) c += q.volume * kernel.W(std::sqrt(r2));
    }
    return c;
  };
  Real z0 = start, c0 = colour(start);
  if (c0 < Real(0.5)) return 0;
  for (Real z = start + step; z <= top + Real(1e-9) * step; z += step) {
    const Real c = colour(z);
    if (c < Real(0.5)) return z0 + (z - z0) * (c0 - Real(0.5)) / (c0 - c);
    z0 = z;
    c0 = c;
  }
  return top;
}

template Real water_height<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&, const Vec<2>&, Real, Real, Real);
template Real water_height<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&, const Vec<3>&, Real, Real, Real);

}  // namespace sph
