#include <sph/probes.hpp>

#include <omp.h>

#include <algorithm>

namespace sph {

template <int D>
std::vector<Real> probe_pressures(const ParticleSet<D>& particles, const Kernel<D>& kernel,
                                  const std::vector<Vec<D>>& points) {
  // A linear scan (probes are sampled at output intervals, not every pair loop), one for all the
  // points: each thread takes a share of the points and reads the particles once for them. Each
  // point's sums run over the particles in their order whatever the threads, so the values are
  // the same bits on any number of threads and point by point.
  const Real r2max = kernel.support_radius() * kernel.support_radius();
  const std::size_t np = points.size();
  std::vector<Real> out(np, 0);
#pragma omp parallel if (np > 1)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t begin = np * t / nt, end = np * (t + 1) / nt;
    std::vector<Real> num(end - begin, 0), den(end - begin, 0);  // this thread's, not shared lines
    if (begin < end) {
      // The box of this thread's points grown by the support radius: a particle outside it
      // reaches none of them (one test instead of one per point; it adds nothing to any sum).
      Vec<D> lo = points[begin], hi = points[begin];
      for (std::size_t q = begin; q < end; ++q) {
        lo = lo.cwiseMin(points[q]);
        hi = hi.cwiseMax(points[q]);
      }
      lo.array() -= kernel.support_radius();
      hi.array() += kernel.support_radius();
      for (std::size_t j = 0; j < particles.size(); ++j) {
        if (particles.kind[j] != Kind::fluid) continue;
        const Vec<D> xj = particles.x[j];
        if ((xj.array() < lo.array()).any() || (xj.array() > hi.array()).any()) continue;
        for (std::size_t q = begin; q < end; ++q) {
          const Real r2 = (xj - points[q]).squaredNorm();
          if (r2 >= r2max) continue;
          const Real w = kernel.W(std::sqrt(r2)) * particles.m[j] / particles.rho[j];
          num[q - begin] += particles.p[j] * w;
          den[q - begin] += w;
        }
      }
      for (std::size_t q = begin; q < end; ++q)
        out[q] = den[q - begin] > 0 ? num[q - begin] / den[q - begin] : Real(0);
    }
  }
  return out;
}

template <int D>
Real probe_pressure(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& point) {
  return probe_pressures<D>(particles, kernel, std::vector<Vec<D>>{point}).front();
}

template std::vector<Real> probe_pressures<2>(const ParticleSet<2>&, const Kernel<2>&, const std::vector<Vec<2>>&);
template std::vector<Real> probe_pressures<3>(const ParticleSet<3>&, const Kernel<3>&, const std::vector<Vec<3>>&);
template Real probe_pressure<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&);
template Real probe_pressure<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&);

}  // namespace sph
