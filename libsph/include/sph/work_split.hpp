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
///
/// The ranges also follow the threads' measured speeds. On a virtual machine one core may run
/// slower than the other for hundreds of steps (the host's other work), and a split by
/// work alone then leaves the faster thread waiting at every loop's end. The pair loop records
/// each thread's time for its range (record); at the next balance each thread's share of the
/// work is set in proportion to its speed (work per second, smoothed over the balances). Which
/// thread computes a particle never changes a bit of it, so this only moves the cut. The speeds
/// are those of the last balance; within a loop, the heaviest loop (the fluid's pair sums) also
/// lets a thread that has finished take chunks from the end of a slower one's range (Stealing).
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace sph {

class WorkSplit {
 public:
  /// Cuts [0, n) into `threads` contiguous ranges of weight(i) (>= 0) in proportion to the
  /// threads' speeds recorded since the last balance (equal shares before any record).
  template <class Weight>
  void balance(std::size_t n, int threads, Weight&& weight) {
    const auto t_count = static_cast<std::size_t>(threads > 0 ? threads : 1);
    update_shares(t_count);
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += double(weight(i));
    bounds_.assign(t_count + 1, n);
    bounds_[0] = 0;
    range_weight_.assign(t_count, 0);
    double sum = 0, target = total * shares_[0];
    std::size_t t = 1;
    for (std::size_t i = 0; i < n; ++i) {
      const double w = double(weight(i));
      sum += w;
      range_weight_[t - 1] += w;
      // Range t - 1 ends after i once the ranges so far hold their shares of the total.
      while (t < t_count && sum >= target) {
        bounds_[t++] = i + 1;
        target += total * shares_[t - 1];
      }
    }
  }

  /// Cuts [0, n) into `threads` contiguous ranges of as many indices as the threads' recorded
  /// speeds ask (balance with every weight 1), without a pass over the indices.
  void balance_count(std::size_t n, int threads) {
    const auto t_count = static_cast<std::size_t>(threads > 0 ? threads : 1);
    update_shares(t_count);
    bounds_.assign(t_count + 1, n);
    bounds_[0] = 0;
    range_weight_.assign(t_count, 0);
    double cumulative = 0;
    for (std::size_t t = 0; t < t_count; ++t) {
      cumulative += shares_[t];
      if (t + 1 < t_count)
        bounds_[t + 1] = std::clamp<std::size_t>(static_cast<std::size_t>(std::llround(cumulative * double(n))),
                                                 bounds_[t], n);
      range_weight_[t] = double(bounds_[t + 1] - bounds_[t]);
    }
  }

  /// Cuts the positions [0, sorted.size()) of a list of ascending particle indices (a boundary's
  /// members) where `particles` cuts the particles: thread t's range holds the entries whose
  /// index falls in its range of the particles, so a loop over the list touches the particles
  /// that thread owns in every other loop of the step (see the class comment). The ranges are
  /// not balanced by the list's own work, and carry no speeds of their own (record does nothing).
  void follow(std::span<const std::uint32_t> sorted, const WorkSplit& particles) {
    bounds_.clear();
    range_weight_.clear();
    shares_ = particles.shares_;
    speed_.clear();
    slots_.clear();
    if (particles.bounds_.empty()) return;
    bounds_.reserve(particles.bounds_.size());
    for (const std::size_t b : particles.bounds_)
      bounds_.push_back(static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), b) - sorted.begin()));
    bounds_.back() = sorted.size();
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

  /// Inside a parallel region, after the calling thread's loop over its range(n) of a loop whose
  /// work the weights measure: how long that loop took it. Each thread writes its own slot.
  void record(double seconds) const {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    if (t >= slots_.size() || static_cast<std::size_t>(omp_get_num_threads()) != slots_.size()) return;
    slots_[t].seconds += seconds;
    ++slots_[t].loops;
  }

  /// A loop over [0, n) in which a thread that finishes its own range takes chunks from the
  /// end of another's (work stealing). Each thread starts on its range(n), from the front, so
  /// it reads what it wrote in the other loops; a thread that the machine runs slower (another
  /// process on its core, a host's other work) is relieved of the rest of its range by the
  /// others instead of holding every thread at the loop's end. Which thread computes an index
  /// changes no bit of the results (each i is computed by one thread from the same inputs).
  /// Set up by one thread (prepare) before the parallel region; each thread then calls
  /// next(first, last) until it returns false. The time a thread takes for its own range is
  /// recorded for the next balance (record's speed), not the time it spends stealing.
  class Stealing {
   public:
    /// Before the region: the ranges for n indices and `threads` threads.
    void prepare(const WorkSplit& split, std::size_t n, int threads);
    /// Inside the region: the calling thread's next chunk [first, last); false when none is left.
    /// `own` tells whether it came from the thread's own range.
    bool next(std::size_t& first, std::size_t& last, bool& own);

   private:
    // front (low 32 bits) and back (high 32 bits) of one thread's range not yet taken; one
    // cache line each, written by its owner from the front and by thieves from the back
    struct alignas(64) Cursor {
      std::atomic<std::uint64_t> span{0};
      std::size_t chunk = 1;
    };
    static std::uint64_t pack(std::uint64_t front, std::uint64_t back) { return front | (back << 32); }
    bool take_front(Cursor& c, std::size_t& first, std::size_t& last);
    bool take_back(Cursor& c, std::size_t& first, std::size_t& last);
    std::vector<Cursor> cursors_;
  };

  /// Each thread's share of the work at the last balance (they sum to 1).
  const std::vector<double>& shares() const { return shares_; }

 private:
  /// The shares from the speeds recorded since the last balance, which are then cleared.
  void update_shares(std::size_t t_count) {
    bool measured = shares_.size() == t_count && slots_.size() == t_count && range_weight_.size() == t_count;
    for (std::size_t t = 0; measured && t < t_count; ++t)
      measured = slots_[t].loops > 0 && slots_[t].seconds > 0 && range_weight_[t] > 0;
    if (measured) {
      // Work per second of each thread, smoothed (half the last value, half the new one) so
      // that one preempted loop does not swing the cut; the shares follow the speeds, each held
      // within half and one and a half of the even share.
      if (speed_.size() != t_count) speed_.assign(t_count, 0);
      double sum = 0;
      for (std::size_t t = 0; t < t_count; ++t) {
        const double v = range_weight_[t] * slots_[t].loops / slots_[t].seconds;
        speed_[t] = speed_[t] > 0 ? 0.5 * (speed_[t] + v) : v;
        sum += speed_[t];
      }
      const double even = 1.0 / double(t_count);
      double norm = 0;
      for (std::size_t t = 0; t < t_count; ++t) {
        shares_[t] = std::clamp(speed_[t] / sum, 0.5 * even, 1.5 * even);
        norm += shares_[t];
      }
      for (auto& s : shares_) s /= norm;
    } else if (shares_.size() != t_count) {
      shares_.assign(t_count, 1.0 / double(t_count));
      speed_.clear();
    }
    slots_.assign(t_count, Slot{});
  }

  struct alignas(64) Slot {  // one cache line per thread: the threads write theirs at once
    double seconds = 0;
    long loops = 0;
  };
  std::vector<std::size_t> bounds_;
  std::vector<double> range_weight_;  // each range's weight at the last balance
  std::vector<double> shares_;        // each thread's share of the total weight
  std::vector<double> speed_;         // each thread's smoothed weight per second
  mutable std::vector<Slot> slots_;   // time recorded since the last balance
};

inline void WorkSplit::Stealing::prepare(const WorkSplit& split, std::size_t n, int threads) {
  const auto nt = static_cast<std::size_t>(threads > 0 ? threads : 1);
  if (cursors_.size() != nt) cursors_ = std::vector<Cursor>(nt);
  const bool fitted = split.bounds_.size() == nt + 1 && split.bounds_.back() == n;
  for (std::size_t t = 0; t < nt; ++t) {
    const std::size_t first = fitted ? split.bounds_[t] : n * t / nt;
    const std::size_t last = fitted ? split.bounds_[t + 1] : n * (t + 1) / nt;
    cursors_[t].span.store(pack(first, last), std::memory_order_relaxed);
    // Chunks of 1/32 of the range: the owner takes 32 of them (an atomic each, nothing beside
    // the pair sums), and a thread stalled on one holds the others back by 1/32 of its range.
    cursors_[t].chunk = std::max<std::size_t>(1, (last - first) / 32);
  }
}

inline bool WorkSplit::Stealing::take_front(Cursor& c, std::size_t& first, std::size_t& last) {
  std::uint64_t s = c.span.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t f = s & 0xffffffffu, b = s >> 32;
    if (f >= b) return false;
    const std::uint64_t e = std::min<std::uint64_t>(b, f + c.chunk);
    if (c.span.compare_exchange_weak(s, pack(e, b), std::memory_order_relaxed)) {
      first = f;
      last = e;
      return true;
    }
  }
}

inline bool WorkSplit::Stealing::take_back(Cursor& c, std::size_t& first, std::size_t& last) {
  std::uint64_t s = c.span.load(std::memory_order_relaxed);
  for (;;) {
    const std::uint64_t f = s & 0xffffffffu, b = s >> 32;
    if (f >= b) return false;
    const std::uint64_t e = b - std::min<std::uint64_t>(b - f, c.chunk);
    if (c.span.compare_exchange_weak(s, pack(f, e), std::memory_order_relaxed)) {
      first = e;
      last = b;
      return true;
    }
  }
}

inline bool WorkSplit::Stealing::next(std::size_t& first, std::size_t& last, bool& own) {
  const auto t = static_cast<std::size_t>(omp_get_thread_num());
  own = t < cursors_.size() && take_front(cursors_[t], first, last);
  if (own) return true;
  // Own range done: from the thread with the most left, from its back end.
  for (;;) {
    std::size_t victim = cursors_.size(), most = 0;
    for (std::size_t k = 0; k < cursors_.size(); ++k) {
      const std::uint64_t s = cursors_[k].span.load(std::memory_order_relaxed);
      const std::uint64_t f = s & 0xffffffffu, b = s >> 32;
      if (b > f && b - f > most) {
        most = b - f;
        victim = k;
      }
    }
    if (victim == cursors_.size()) return false;
    if (take_back(cursors_[victim], first, last)) return true;
  }
}

}  // namespace sph
