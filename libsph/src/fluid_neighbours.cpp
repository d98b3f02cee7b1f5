#include <sph/fluid_neighbours.hpp>

#include <omp.h>

namespace sph {

template <int D>
void FluidNeighbours<D>::build(std::span<const std::uint32_t> members, const NeighbourGrid<D>& grid,
                               const std::vector<Kind>& kind, const WorkSplit& particles) {
  const std::size_t n = members.size();
  split_.follow(members, particles);
  offsets_.assign(n + 1, 0);
  // Count, sum, fill, each thread over its members: each member's entries are written by one
  // thread in the list's order, so the sub-list is the same for any number of threads.
#pragma omp parallel
  for (auto [k, end] = split_.range(n); k < end; ++k) {
    std::uint32_t c = 0;
    for (std::uint32_t j : grid.neighbours(members[k])) c += static_cast<std::uint32_t>(kind[j] == Kind::fluid);
    offsets_[k + 1] = c;
  }
  for (std::size_t k = 0; k < n; ++k) offsets_[k + 1] += offsets_[k];
  indices_.resize(offsets_[n]);
#pragma omp parallel
  for (auto [k, end] = split_.range(n); k < end; ++k) {
    std::uint32_t* out = indices_.data() + offsets_[k];
    for (std::uint32_t j : grid.neighbours(members[k]))
      if (kind[j] == Kind::fluid) *out++ = j;
  }
  // Where the members do not lie among every thread's particles (particles kept in their lay
  // order, reorder_interval = 0, by a case that lays its walls before its fluid: all the members
  // in the first thread's range; every other run reorders at its first build),
  // following the particles would leave the members' loops to one thread. A member
  // weighs 1 plus its fluid neighbours; past half as much again as an even share on one thread,
  // the members are cut by their own work instead, and their lines cross the cores.
  const int threads = omp_get_max_threads();
  if (threads > 1 && n > 0) {
    auto weight = [this](std::size_t k) { return 1 + offsets_[k + 1] - offsets_[k]; };
    double total = 0, heaviest = 0;
    for (std::size_t k = 0; k < n; ++k) total += double(weight(k));
#pragma omp parallel reduction(max : heaviest)
    {
      double w = 0;
      for (auto [k, end] = split_.range(n); k < end; ++k) w += double(weight(k));
      heaviest = w;
    }
    if (heaviest > 1.5 * total / threads) split_.balance(n, threads, weight);
  }
}

template class FluidNeighbours<2>;
template class FluidNeighbours<3>;

}  // namespace sph
