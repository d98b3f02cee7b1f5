#pragma once
/// Forces that a boundary's members put on their fluid neighbours, pair by pair, with the exact
/// reaction on the members: the soft repulsive force of Liu, Shao & Chang (eq 15), Monaghan's
/// Lennard-Jones force (eq 10) and the wall contact spring all have this form.
///
/// The sums take their terms in one order whatever the number of threads: a member's reaction
/// over its fluid neighbours in their order, a fluid particle's acceleration over the members in
/// member order, the order a single loop over the members scatters them in. So the bits are
/// those of that loop.
///
/// Why not that loop on one thread: it writes the acceleration of every fluid particle near the
/// walls, and in cell order half of them belong to the other thread. Its next kick would then
/// wait for those lines to come back from the core that wrote them. Here each thread takes its range of the
/// members (the members' split), adds their reactions and keeps its pairs, in member order. Then
/// each thread adds, from every thread's pairs in thread order (that is, member order), those whose
/// fluid particle lies in its own range of the step's split: each fluid entry is written by the
/// core that writes it in every other loop of the step, and no entry has two writers.
#include <sph/boundary/boundary_treatment.hpp>

#include <omp.h>

#include <cstdint>
#include <vector>

namespace sph::detail {

/// For every member w = ctx.members[k] and fluid neighbour i in ctx.fluid_neighbours.of(k) for
/// which pair(w, i, a) returns true with the acceleration a of i: ctx.acceleration[i] += a and
/// ctx.wall_force[w] -= m_i a.
template <int D, class Pair>
void add_member_forces(StageContext<D>& ctx, Pair&& pair) {
  struct Term {
    std::uint32_t i;
    Vec<D> a;
  };
  auto& P = ctx.particles;
  const auto& fluid = ctx.fluid_neighbours;
  const std::size_t members = ctx.members.size(), n = P.size();
  if (omp_get_max_threads() == 1) {  // the same sums in the same order, without the lists
    Vec<D> a;
    for (std::size_t k = 0; k < members; ++k) {
      const std::uint32_t w = ctx.members[k];
      for (std::uint32_t i : fluid.of(k))
        if (pair(w, i, a)) {
          ctx.acceleration[i] += a;
          ctx.wall_force[w] -= P.m[i] * a;
        }
    }
    return;
  }
  // One list of terms per thread, and the calling thread's table of them, both kept between
  // calls (no allocation per step once they have grown; each thread clears its own list).
  static thread_local std::vector<Term> mine;
  static thread_local std::vector<const std::vector<Term>*> tables;
  auto& lists = tables;  // the calling thread's table, shared with the region's threads
  lists.assign(static_cast<std::size_t>(omp_get_max_threads()), nullptr);
#pragma omp parallel
  {
    mine.clear();
    Vec<D> a;
    for (auto [k, end] = fluid.split().range(members); k < end; ++k) {
      const std::uint32_t w = ctx.members[k];
      for (std::uint32_t i : fluid.of(k))
        if (pair(w, i, a)) {
          ctx.wall_force[w] -= P.m[i] * a;
          mine.push_back({i, a});
        }
    }
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    lists[static_cast<std::size_t>(omp_get_thread_num())] = &mine;
#pragma omp barrier
    const auto [lo, hi] = ctx.particle_split.range(n);
    for (std::size_t t = 0; t < nt; ++t)
      for (const Term& term : *lists[t])
        if (term.i >= lo && term.i < hi) ctx.acceleration[term.i] += term.a;
  }
}

}  // namespace sph::detail
