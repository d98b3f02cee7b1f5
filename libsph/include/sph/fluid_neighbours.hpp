#pragma once
/// The fluid neighbours of one boundary's particles: for each member of the boundary, the
/// neighbours in the list that are fluid, in the list's order. Made at each list build.
///
/// Why: every treatment's loop over its members (the virtual particles' fields, eq 27 of Adami
/// et al.; the wall's continuity; the repulsive and contact forces; a body's reactions) reads
/// only fluid neighbours, but a wall particle's list is mostly other wall particles, and most
/// wall particles (deep in the wall, high on the tank's sides) have no fluid within reach at
/// all. Scanning the whole list for fluid every stage was most of those loops' time. The
/// sub-list holds the same pairs in the same order, so a loop over it gives the same bits.
///
/// It also carries the split of the members for the treatments' parallel loops: each thread
/// takes the members that lie in its range of the particles (WorkSplit::follow). A split of its
/// own, balanced by the members' fluid neighbours, would cut elsewhere (the members' work is not
/// spread like the particles'): the wall's
/// fields that the member loops write, and the fluid's they read, would then pass between the
/// cores at every step, and each thread's next loop over its own particles would wait for them.
/// The ranges are not balanced by the members' work; the threads wait at this loop's end instead,
/// which costs less than lines passing between the cores in every loop. Only where that wait would be large (one
/// thread's members holding more than one and a half even shares of their work, as when the
/// particles stay in a lay order with every wall first, reorder_interval = 0) are the
/// members cut by their own work, 1 plus their fluid neighbours each.
#include <sph/neighbour_grid.hpp>
#include <sph/particles.hpp>
#include <sph/work_split.hpp>

#include <cassert>
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

template <int D>
class FluidNeighbours {
 public:
  /// From the list of `grid`: member k's neighbours j with kind[j] == Kind::fluid. The members
  /// ascend; their split follows `particles` (the step's split of the particles) unless that
  /// leaves one thread more than one and a half even shares of the members' work.
  void build(std::span<const std::uint32_t> members, const NeighbourGrid<D>& grid, const std::vector<Kind>& kind,
             const WorkSplit& particles);

  /// The fluid neighbours of members[k].
  std::span<const std::uint32_t> of(std::size_t k) const {
    assert(k + 1 < offsets_.size());
    return {indices_.data() + offsets_[k], indices_.data() + offsets_[k + 1]};
  }
  /// Members the list was made for.
  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// The members cut where the particles are (WorkSplit::range(size())).
  const WorkSplit& split() const { return split_; }

 private:
  std::vector<std::uint32_t> offsets_, indices_;
  WorkSplit split_;
};

extern template class FluidNeighbours<2>;
extern template class FluidNeighbours<3>;

}  // namespace sph
