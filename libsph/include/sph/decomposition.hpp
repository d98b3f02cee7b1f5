#pragma once
/// The split of space among the ranks of a run (docs/parallel.md): recursive coordinate
/// bisection. The ranks are halved again and again; each half takes the side of a plane across
/// the longest extent of its particles, placed where the work on either side is in proportion to
/// the ranks that side gets. Each rank's region is a box; the outer boxes reach to infinity, so
/// every point has an owner.
#include <sph/collective.hpp>
#include <sph/real.hpp>

#include <span>
#include <vector>

namespace sph {

template <int D>
class Decomposition {
 public:
  struct Region {
    Vec<D> lo, hi;  ///< +-infinity on the faces that bound no other region
  };

  /// All of space to rank 0 of `ranks` (the others own nothing until bisect()).
  explicit Decomposition(int ranks = 1);

  int ranks() const { return static_cast<int>(regions_.size()); }
  const Region& region(int r) const { return regions_[static_cast<std::size_t>(r)]; }
  /// The rank whose region holds x (a point on a plane belongs to the side above it).
  int owner(const Vec<D>& x) const;
  /// Whether x lies within `width` of region r along every axis (the region's box grown by
  /// `width` on every side holds it).
  bool near(int r, const Vec<D>& x, Real width) const;

  /// Cuts space anew from the particles of every rank: this rank's positions x and their work
  /// w (any positive measure: the pairs a particle sums). Collective: every rank calls it, and
  /// every rank gets the same regions. Each plane is placed to 1/bins of its particles' extent.
  void bisect(std::span<const Vec<D>> x, std::span<const double> w, Collective& ranks, int bins = 4096);

  /// This rank's share of the work w over x, against the mean of all ranks: max_r W_r / mean W_r
  /// (1 when balanced). Collective.
  static double imbalance(std::span<const double> w, Collective& ranks);

 private:
  struct Node {
    int axis = -1;  ///< -1: a leaf, region of `rank`
    Real cut = 0;
    int low = -1, high = -1;  ///< children
    int rank = 0;
  };
  int split(std::vector<std::size_t>& subset, int first_rank, int count, Region box, std::span<const Vec<D>> x,
            std::span<const double> w, Collective& ranks, int bins);
  std::vector<Node> nodes_;
  std::vector<Region> regions_;
};

extern template class Decomposition<2>;
extern template class Decomposition<3>;

}  // namespace sph
