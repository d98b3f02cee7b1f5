#include <sph/neighbour_grid.hpp>

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph {

template <int D>
void NeighbourGrid<D>::bin(const std::vector<Vec<D>>& x, Real radius, const WorkSplit& owners) {
  if (!(radius > 0)) throw std::invalid_argument("neighbour search radius must be positive");
  radius_ = radius;
  const std::size_t n = x.size();
  const int nthreads = omp_get_max_threads();
  box_slots_.resize(static_cast<std::size_t>(nthreads));
  cell_of_.resize(n);
  bool finite = true, too_many = false;
  std::size_t team = 1;     // the threads the region got
  std::int64_t total = 1;  // cells
  // The two passes over the positions (their box, then each one's cell) are shared among the
  // threads, each over the range it owns in the caller's other loops (owners): a position read
  // here by another core would have to be taken back from it by the owner's next kick, which
  // would wait for those lines. The box is a min and a max, exact in any order: the cells are
  // those of a one-thread bin.
#pragma omp parallel num_threads(nthreads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    const auto [first, end] = owners.range(n);
    BoxSlot& mine = box_slots_[t];
    mine.lo = Vec<D>::Constant(std::numeric_limits<Real>::infinity());
    mine.hi = Vec<D>::Constant(-std::numeric_limits<Real>::infinity());
    mine.finite = true;
    for (std::size_t i = first; i < end; ++i) {
      mine.finite = mine.finite && x[i].allFinite();  // Eigen's min/max would silently drop a NaN
      mine.lo = mine.lo.cwiseMin(x[i]);
      mine.hi = mine.hi.cwiseMax(x[i]);
    }
#pragma omp barrier
    Vec<D> lo = Vec<D>::Constant(0), hi = Vec<D>::Constant(0);
    bool all_finite = true;
    if (n) {
      lo = box_slots_[0].lo;
      hi = box_slots_[0].hi;
      for (std::size_t s = 0; s < nt; ++s) {
        all_finite = all_finite && box_slots_[s].finite;
        lo = lo.cwiseMin(box_slots_[s].lo);
        hi = hi.cwiseMax(box_slots_[s].hi);
      }
    }
    // Every thread makes the same cells from the same box.
    Eigen::Matrix<std::int64_t, D, 1> ncell = Eigen::Matrix<std::int64_t, D, 1>::Ones();
    std::int64_t cells = 1;
    for (int d = 0; all_finite && d < D; ++d) {
      ncell[d] = static_cast<std::int64_t>(std::floor((hi[d] - lo[d]) / radius)) + 1;
      cells *= ncell[d];
    }
    // The cells are numbered along the axis with the fewest cells first and the one with the
    // most last. A thread's share of the particles (a contiguous range of this order) is then a
    // slab across the longest side, and the faces between the threads' slabs, where each reads
    // the particles the other writes, are the smallest cross-sections of the particles' box.
    // (Along x first, the dam break's threads met across the whole 3.2 m of its floor.)
    std::array<int, D> axes;
    for (int d = 0; d < D; ++d) axes[d] = d;
    std::stable_sort(axes.begin(), axes.end(), [&ncell](int a, int b) { return ncell[a] < ncell[b]; });
    const bool fits = all_finite && cells <= std::int64_t(1) << 31;
    auto cell = [&](const Vec<D>& p) {
      std::int64_t c = 0;
      for (int r = D - 1; r >= 0; --r) {
        const int d = axes[r];
        auto k = static_cast<std::int64_t>((p[d] - lo[d]) / radius);
        k = std::clamp<std::int64_t>(k, 0, ncell[d] - 1);
        c = c * ncell[d] + k;  // axes[0] is the fastest index: cells along it are contiguous
      }
      return c;
    };
    std::size_t out_of_order = 0;
    if (fits) {
      std::int64_t previous = first > 0 && first < end ? cell(x[first - 1]) : 0;
      for (std::size_t i = first; i < end; ++i) {
        const std::int64_t c = cell(x[i]);
        cell_of_[i] = static_cast<std::uint32_t>(c);
        out_of_order += static_cast<std::size_t>(c < previous);
        previous = c;
      }
    }
    mine.out_of_order = out_of_order;
    if (t == 0) {
      team = nt;
      finite = all_finite;
      too_many = !fits;
      total = cells;
      lo_ = lo;
      ncell_ = ncell;
      axes_ = axes;
    }
  }
  if (!finite) throw std::runtime_error("neighbour search: a particle position is not finite");
  if (too_many) throw std::runtime_error("neighbour search: domain spans too many cells (a particle flew away?)");
  out_of_order_ = 0;
  for (std::size_t s = 0; s < team; ++s) out_of_order_ += box_slots_[s].out_of_order;
  // The counting sort, by one thread: it reads only the cells.
  cell_start_.assign(static_cast<std::size_t>(total) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++cell_start_[cell_of_[i] + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  sorted_.resize(n);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) sorted_[fill[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
}

template <int D>
std::vector<std::uint32_t> NeighbourGrid<D>::cell_order(const std::vector<Vec<D>>& x, Real radius) {
  bin(x, radius);
  return sorted_;
}

template <int D>
void NeighbourGrid<D>::follow_binned_order() {
  const std::size_t n = sorted_.size();
  // Counting sort is stable, so particle k of the new order is the k-th by cell: its cell is
  // that of old particle sorted_[k], and the new order by cell is 0, 1, ..., n - 1.
  followed_.resize(n);
  for (std::size_t k = 0; k < n; ++k) followed_[k] = cell_of_[sorted_[k]];
  cell_of_.swap(followed_);
  for (std::size_t k = 0; k < n; ++k) sorted_[k] = static_cast<std::uint32_t>(k);
  out_of_order_ = 0;
}

template <int D>
void NeighbourGrid<D>::build(const std::vector<Vec<D>>& x, Real radius) {
  bin(x, radius);
  build_list(x);
}

template <int D>
void NeighbourGrid<D>::build_list(const std::vector<Vec<D>>& x, std::span<const std::uint8_t> role) {
  const std::size_t n = x.size();
  if (n != cell_of_.size()) throw std::logic_error("NeighbourGrid::build_list: positions differ from the bin's");
  if (!role.empty() && role.size() != n) throw std::logic_error("NeighbourGrid::build_list: a role per particle");
  const std::uint8_t* const roles = role.empty() ? nullptr : role.data();
  const Real radius = radius_;
  const Real r2max = radius * radius;
  const int nthreads = omp_get_max_threads();
  block_indices_.resize(static_cast<std::size_t>(nthreads));
  block_counts_.resize(static_cast<std::size_t>(nthreads));
  block_used_.resize(static_cast<std::size_t>(nthreads));
  block_begin_.resize(static_cast<std::size_t>(nthreads));
  offsets_.resize(n + 1);
  int team = 1;  // the threads the region got
  // The threads' ranges hold as many particles as their speeds in the last builds allow: on a
  // virtual machine one core can run slower than the other for minutes (the host's other work),
  // and an even split then leaves the faster one waiting for the difference. Each block is joined in
  // particle order below, so the cut changes no entry of the list.
  split_.balance_count(n, nthreads);

#pragma omp parallel num_threads(nthreads)
  {
    const double started = omp_get_wtime();
    const int t = omp_get_thread_num();
    if (t == 0) team = omp_get_num_threads();
    const auto [begin, end] = split_.range(n);
    block_begin_[static_cast<std::size_t>(t)] = begin;
    // The cell counts in the cells' order (fastest axis first), a local copy: the candidate
    // stores below could otherwise alias them and make the compiler reload them.
    std::array<std::int64_t, D> nc;
    for (int r = 0; r < D; ++r) nc[static_cast<std::size_t>(r)] = ncell_[axes_[static_cast<std::size_t>(r)]];
    auto& idx = block_indices_[static_cast<std::size_t>(t)];
    auto& cnt = block_counts_[static_cast<std::size_t>(t)];
    // idx is written past its used part without a branch per candidate (below), so it keeps
    // its size between builds (no allocation or zero fill per step) and grows geometrically;
    // `used` is its filled length.
    std::size_t used = 0;  // a local, not block_used_[t]: the threads' counters share a cache line
    cnt.assign(end - begin, 0);
    for (std::size_t i = begin; i < end; ++i) {
      const Vec<D> xi = x[i];
      // Cell coordinates of i, fastest axis first.
      std::int64_t c = cell_of_[i];
      Eigen::Matrix<std::int64_t, D, 1> k;
      for (int r = 0; r < D; ++r) {
        k[r] = c % nc[r];
        c /= nc[r];
      }
      const std::int64_t n0 = nc[0];
      const std::int64_t x_lo = std::max<std::int64_t>(k[0] - 1, 0);
      const std::int64_t x_hi = std::min<std::int64_t>(k[0] + 1, n0 - 1);
      const std::size_t before = used;
      const bool lists_all = !roles || (roles[i] & 1);
      // Iterate the 3^(D-1) rows of cells; each row of three cells along the fastest axis is
      // contiguous in sorted_.
      constexpr int rows = D == 2 ? 3 : 9;
      for (int r = 0; r < rows; ++r) {
        std::int64_t cell = 0;
        bool inside = true;
        int rr = r;
        for (int q = D - 1; q >= 1; --q) {
          const std::int64_t nq = nc[q];
          const std::int64_t kq = k[q] + (rr % 3) - 1;
          rr /= 3;
          if (kq < 0 || kq >= nq) {
            inside = false;
            break;
          }
          cell = cell * nq + kq;
        }
        if (!inside) continue;
        const std::int64_t row = cell * n0;
        const std::uint32_t jb = cell_start_[row + x_lo];
        const std::uint32_t je = cell_start_[row + x_hi + 1];
        if (used + (je - jb) > idx.size()) idx.resize(std::max<std::size_t>(2 * idx.size(), used + (je - jb)));
        std::uint32_t* out = idx.data();
        // About a third of the candidates are kept, in no predictable pattern: every candidate is
        // written and the fill advances only if it is a neighbour, so the loop has no branch to
        // mispredict (a branch kept one time in three at random mispredicts on most candidates).
        if (lists_all) {
          for (std::uint32_t s = jb; s < je; ++s) {
            const std::uint32_t j = sorted_[s];
            out[used] = j;
            used += static_cast<std::size_t>((j != i) & ((x[j] - xi).squaredNorm() < r2max));
          }
        } else {
          for (std::uint32_t s = jb; s < je; ++s) {
            const std::uint32_t j = sorted_[s];
            out[used] = j;
            used += static_cast<std::size_t>((j != i) & ((x[j] - xi).squaredNorm() < r2max) & ((roles[j] >> 1) & 1));
          }
        }
      }
      cnt[i - begin] = static_cast<std::uint32_t>(used - before);
    }
    block_used_[static_cast<std::size_t>(t)] = used;
    split_.record(omp_get_wtime() - started);
  }
  offsets_[0] = 0;
  std::size_t i = 0;
  for (int t = 0; t < team; ++t)
    for (std::uint32_t c : block_counts_[static_cast<std::size_t>(t)]) {
      offsets_[i + 1] = offsets_[i] + c;
      ++i;
    }
  indices_.resize(offsets_[n]);
#pragma omp parallel for schedule(static) num_threads(team)
  for (int t = 0; t < team; ++t) {
    const std::size_t begin = block_begin_[static_cast<std::size_t>(t)];
    const auto& idx = block_indices_[static_cast<std::size_t>(t)];
    std::copy(idx.begin(), idx.begin() + static_cast<std::ptrdiff_t>(block_used_[static_cast<std::size_t>(t)]),
              indices_.begin() + offsets_[begin]);
  }
}

template class NeighbourGrid<2>;
template class NeighbourGrid<3>;

}  // namespace sph
