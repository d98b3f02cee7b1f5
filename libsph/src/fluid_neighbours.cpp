#include <sph/fluid_neighbours.hpp>

#include <omp.h>

namespace sph {

template <int D>
void FluidNeighbours<D>::build(std::span<const std::uint32_t> members, const NeighbourGrid<D>& grid,
                               const std::vector<Kind>& kind) {
  const std::size_t n = members.size();
  offsets_.assign(n + 1, 0);
  // Count, sum, fill: each member's entries are written by one thread in the list's order, so
  // the sub-list is the same for any number of threads.
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t c = 0;
    for (std::uint32_t j : grid.neighbours(members[k])) c += static_cast<std::uint32_t>(kind[j] == Kind::fluid);
    offsets_[k + 1] = c;
  }
  for (std::size_t k = 0; k < n; ++k) offsets_[k + 1] += offsets_[k];
  indices_.resize(offsets_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    std::uint32_t* out = indices_.data() + offsets_[k];
    for (std::uint32_t j : grid.neighbours(members[k]))
      if (kind[j] == Kind::fluid) *out++ = j;
  }
  split_.balance(n, omp_get_max_threads(), [this](std::size_t k) { return 1 + offsets_[k + 1] - offsets_[k]; });
}

template class FluidNeighbours<2>;
template class FluidNeighbours<3>;

}  // namespace sph
