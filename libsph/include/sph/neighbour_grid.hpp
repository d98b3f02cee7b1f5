#pragma once
/// Cell-linked-list neighbour search (cell size = search radius), rebuilt every step by a counting
/// sort, and the resulting compact neighbour list (CSR: for particle i, its neighbours j != i with
/// |x_i - x_j| < radius, in a fixed order).
///
/// The list is built with a static partition of particles over threads, each thread writing its
/// own block, and the blocks are joined in particle order: the list, and every gather loop over it,
/// is the same whatever the number of threads.
#include <sph/real.hpp>
#include <sph/work_split.hpp>

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace sph {

template <int D>
class NeighbourGrid {
 public:
  /// Permutation that orders particles by cell (new index k takes old index order[k]); apply it
  /// with ParticleSet::permute for cache locality.
  std::vector<std::uint32_t> cell_order(const std::vector<Vec<D>>& x, Real radius);

  /// Builds the neighbour list of positions x for the given search radius (bin, then build_list).
  void build(const std::vector<Vec<D>>& x, Real radius);

  /// The two halves of build, for a caller that reorders the particles in between.
  /// bin: each particle's cell and the particles ordered by cell (a stable counting sort).
  /// owners: the threads' ranges of the particles in the caller's other loops; each thread reads
  /// the positions of its own (an even split by index without it, WorkSplit's fall-back).
  void bin(const std::vector<Vec<D>>& x, Real radius, const WorkSplit& owners = WorkSplit{});
  /// The order of the last bin by cell (new index k takes old index order[k]).
  const std::vector<std::uint32_t>& binned_order() const { return sorted_; }
  /// How far the binned particles are from that order: the number of i > 0 whose cell comes
  /// before i - 1's. Zero when they are in cell order; about the number of particles that
  /// changed cell since they were ordered.
  std::size_t out_of_cell_order() const { return out_of_order_; }
  /// The particles were permuted by binned_order(): the bin follows them (cells unchanged, each
  /// particle's cell moved with it, the order by cell now the identity), as binning the permuted
  /// positions anew would give, without a second pass over them.
  void follow_binned_order();
  /// The neighbour list of x, which must be the positions of the last bin (or their permutation
  /// by binned_order() after follow_binned_order()). role, one byte per particle (optional):
  /// bit 0, the particle lists every neighbour; bit 1, it is listed by every particle. A
  /// particle without bit 0 lists only its neighbours with bit 1, in the same order (Simulation:
  /// a wall particle lists its fluid neighbours alone unless its treatment reads others). Empty:
  /// every particle lists every neighbour.
  void build_list(const std::vector<Vec<D>>& x, std::span<const std::uint8_t> role = {});

  std::span<const std::uint32_t> neighbours(std::size_t i) const {
    return {indices_.data() + offsets_[i], indices_.data() + offsets_[i + 1]};
  }
  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  std::size_t pair_count() const { return indices_.size(); }
  double mean_neighbours() const { return size() ? double(indices_.size()) / double(size()) : 0.0; }
  Real radius() const { return radius_; }
  /// The axes in the order the last bin numbered the cells: fastest first (the one with the
  /// fewest cells), slowest last (the most; ties keep the lower axis faster).
  const std::array<int, D>& axes() const { return axes_; }

 private:
  Real radius_ = 0;
  std::size_t out_of_order_ = 0;
  Vec<D> lo_;
  Eigen::Matrix<std::int64_t, D, 1> ncell_;
  std::array<int, D> axes_{};
  std::vector<std::uint32_t> cell_of_;       // cell index per particle
  std::vector<std::uint32_t> cell_start_;    // CSR over cells
  std::vector<std::uint32_t> sorted_;        // particles ordered by cell
  std::vector<std::uint32_t> followed_;      // follow_binned_order's scratch, kept between builds
  std::vector<std::uint32_t> offsets_, indices_;
  std::vector<std::vector<std::uint32_t>> block_indices_;
  std::vector<std::vector<std::uint32_t>> block_counts_;
  std::vector<std::size_t> block_used_;      // filled length of each block_indices_
  std::vector<std::size_t> block_begin_;     // first particle of each block
  WorkSplit split_;                          // the build's ranges, following the threads' speeds
  struct alignas(64) BoxSlot {               // one thread's part of the bin, a cache line each
    Vec<D> lo, hi;
    bool finite = true;
    std::size_t out_of_order = 0;
  };
  std::vector<BoxSlot> box_slots_;
};

extern template class NeighbourGrid<2>;
extern template class NeighbourGrid<3>;

}  // namespace sph
