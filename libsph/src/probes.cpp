#include <sph/probes.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace sph {

template <int D>
std::vector<Real> probe_pressures(const ParticleSet<D>& particles, const Kernel<D>& kernel,
                                  const std::vector<Vec<D>>& points, const WorkSplit& split) {
  // A linear scan (probes are sampled at output intervals, not every pair loop), one for all the
  // points. Each thread reads only the particles of its range of the step's split: a thread that
  // read the others' positions would leave their lines shared in its core, and each core's next
  // kick, writing the positions it owns, would first have to take them back and wait for them.
  // Each thread keeps its terms, particle by particle in its range's order; each
  // point then adds every thread's terms in thread order, which is the particles' order: the
  // same sums, the same bits as probe_pressure's on any number of threads.
  const Real r2max = kernel.support_radius() * kernel.support_radius();
  const std::size_t np = points.size(), n = particles.size();
  std::vector<Real> out(np, 0);
  if (np == 0) return out;
  // The box of the points grown by the support radius: a particle outside it reaches none of
  // them (one test instead of one per point; it adds nothing to any sum).
  Vec<D> lo = points.front(), hi = points.front();
  for (const auto& q : points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  lo.array() -= kernel.support_radius();
  hi.array() += kernel.support_radius();
  struct Term {
    std::uint32_t q;
    Real p, w;  // p_j and V_j W: the sums take p * w as probe_pressure's does (the same rounding)
  };
  std::vector<std::vector<Term>> terms(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    auto& mine = terms[t];
    for (auto [j, end] = split.range(n); j < end; ++j) {
      if (particles.kind[j] != Kind::fluid) continue;
      const Vec<D> xj = particles.x[j];
      if ((xj.array() < lo.array()).any() || (xj.array() > hi.array()).any()) continue;
      for (std::size_t q = 0; q < np; ++q) {
        const Real r2 = (xj - points[q]).squaredNorm();
        if (r2 >= r2max) continue;
        const Real w = kernel.W(std::sqrt(r2)) * particles.m[j] / particles.rho[j];
        mine.push_back({static_cast<std::uint32_t>(q), particles.p[j], w});
      }
    }
#pragma omp barrier
    // This thread's share of the points, each summed over every thread's terms in thread order.
    const std::size_t begin = np * t / nt, last = np * (t + 1) / nt;
    std::vector<Real> num(last - begin, 0), den(last - begin, 0);  // this thread's, not shared lines
    for (std::size_t s = 0; s < nt; ++s)
      for (const Term& c : terms[s])
        if (c.q >= begin && c.q < last) {
          num[c.q - begin] += c.p * c.w;
          den[c.q - begin] += c.w;
        }
    for (std::size_t q = begin; q < last; ++q) out[q] = den[q - begin] > 0 ? num[q - begin] / den[q - begin] : Real(0);
  }
  return out;
}

template <int D>
Real probe_pressure(const ParticleSet<D>& particles, const Kernel<D>& kernel, const Vec<D>& point) {
  return probe_pressures<D>(particles, kernel, std::vector<Vec<D>>{point}).front();
}

template std::vector<Real> probe_pressures<2>(const ParticleSet<2>&, const Kernel<2>&, const std::vector<Vec<2>>&,
                                              const WorkSplit&);
template std::vector<Real> probe_pressures<3>(const ParticleSet<3>&, const Kernel<3>&, const std::vector<Vec<3>>&,
                                              const WorkSplit&);
template Real probe_pressure<2>(const ParticleSet<2>&, const Kernel<2>&, const Vec<2>&);
template Real probe_pressure<3>(const ParticleSet<3>&, const Kernel<3>&, const Vec<3>&);

}  // namespace sph
