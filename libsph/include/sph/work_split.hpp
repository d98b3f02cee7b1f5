#pragma once
/// The particles cut into contiguous ranges, one per thread, of about equal work, used by every
/// loop of a step over the particles.
///
/// Why one split for all loops: a step writes x, v, rho, p of every particle (integration) and
/// then reads them back (the pair sums). A loop scheduled on its own (a static split by index, a
/// dynamic one by chunks) hands particle i to one thread in one loop and to the other in the next,
/// so each core reads the lines the other core has just written. With the same split everywhere a
/// thread reads mostly what it wrote itself; only the neighbours across a range's edge are the
/// other core's. Each i is still computed by one thread from the same inputs, so the split changes
/// no bit of the results.
#include <omp.h>

#include <cstddef>
#include <utility>
#include <vector>

namespace sph {

class WorkSplit {
 public:
  /// Cuts [0, n) into `threads` contiguous ranges of about equal total weight(i) (>= 0).
  template <class Weight>
  void balance(std::size_t n, int threads, Weight&& weight) {
    const auto t_count = static_cast<std::size_t>(threads > 0 ? threads : 1);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += double(weight(i));
    bounds_.assign(t_count + 1, n);
    bounds_[0] = 0;
    double sum = 0;
    std::size_t t = 1;
    for (std::size_t i = 0; i < n && t < t_count; ++i) {
      sum += double(weight(i));
      // Range t - 1 ends after i once it holds its share of the total.
      while (t < t_count && sum >= total * double(t) / double(t_count)) bounds_[t++] = i + 1;
    }
  }

  /// The calling thread's range [first, second) of [0, n). Inside a parallel region. Where the
  /// split was made for another n or another number of threads (before the first balance, or a
  /// region given fewer threads), an even split by index.
  std::pair<std::size_t, std::size_t> range(std::size_t n) const {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    if (bounds_.size() == nt + 1 && bounds_.back() == n) return {bounds_[t], bounds_[t + 1]};
    return {n * t / nt, n * (t + 1) / nt};
  }

 private:
  std::vector<std::size_t> bounds_;
};

}  // namespace sph
