#include <sph/boundary/detail/contact_spring.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>

#include <omp.h>

#include <cmath>
#include <vector>

namespace sph {

template <int D>
void add_contact_spring(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const Real dd2 = dd * dd;
  const auto& fluid = ctx.fluid_neighbours;
  const std::size_t members = ctx.members.size(), n = P.size();
  // The force on fluid particle i from wall particle w, when i is closer than dx.
  auto contact = [&](std::uint32_t w, std::uint32_t i, Vec<D>& a) {
    const Vec<D> xiw = P.x[i] - P.x[w];
    const Real r2 = xiw.squaredNorm();
    if (!(r2 < dd2)) return false;
    a = liu2012::contact_factor(std::sqrt(r2), c0, dd, h) * xiw;
    return true;
  };
  // Each sum takes its terms in one order whatever the threads: a wall particle's reaction over
  // its fluid neighbours in their order, a fluid particle's acceleration over the members in
  // member order. Each thread takes a range of the members (their split), adds the reactions of
  // its members and keeps its pairs in contact (few: closer than dx), in member order. Then each
  // thread adds, from every thread's pairs in thread order (that is, member order), those whose
  // fluid particle falls in its own range of the step's split: the fluid's entries are written by
  // the core that writes them in every other loop of the step, and no entry has two writers.
  if (omp_get_max_threads() == 1) {  // the same sums in the same order, without the lists
    Vec<D> a;
    for (std::size_t k = 0; k < members; ++k) {
      const std::uint32_t w = ctx.members[k];
      for (std::uint32_t i : fluid.of(k))
        if (contact(w, i, a)) {
          ctx.acceleration[i] += a;
          ctx.wall_force[w] -= P.m[i] * a;
        }
    }
    return;
  }
  struct Contact {
    std::uint32_t i;
    Vec<D> a;
  };
  static thread_local std::vector<Contact> mine;
  std::vector<const std::vector<Contact>*> lists(static_cast<std::size_t>(omp_get_max_threads()), nullptr);
#pragma omp parallel
  {
    mine.clear();
    Vec<D> a;
    for (auto [k, end] = fluid.split().range(members); k < end; ++k) {
      const std::uint32_t w = ctx.members[k];
      for (std::uint32_t i : fluid.of(k))
        if (contact(w, i, a)) {
          ctx.wall_force[w] -= P.m[i] * a;
          mine.push_back({i, a});
        }
    }
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    lists[static_cast<std::size_t>(omp_get_thread_num())] = &mine;
#pragma omp barrier
    const auto [lo, hi] = ctx.particle_split.range(n);
    for (std::size_t t = 0; t < nt; ++t)
      for (const Contact& c : *lists[t])
        if (c.i >= lo && c.i < hi) ctx.acceleration[c.i] += c.a;
  }
}

template void add_contact_spring<2>(StageContext<2>&);
template void add_contact_spring<3>(StageContext<3>&);

}  // namespace sph
