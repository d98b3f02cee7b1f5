// WorkSplit: contiguous ranges of about equal weight, one per thread, and the even fall-back.
#include <catch2/catch.hpp>

#include <sph/work_split.hpp>

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace {

/// Every thread's range of [0, n) in a region of `threads` threads, by thread number.
std::vector<std::pair<std::size_t, std::size_t>> ranges(const sph::WorkSplit& split, std::size_t n, int threads) {
  std::vector<std::pair<std::size_t, std::size_t>> out(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    // The runtime may give fewer threads (nested or limited): the unfilled entries stay empty.
    out[static_cast<std::size_t>(omp_get_thread_num())] = split.range(n);
  }
  return out;
}

}  // namespace

TEST_CASE("work split: contiguous ranges of about equal weight cover every particle once", "[split]") {
  // The dam break's shape: a block of heavy particles (fluid, many neighbours) then light ones
  // (walls), so an even split by index would give one thread almost all the work.
  const std::size_t n = 1000;
  auto weight = [](std::size_t i) { return i < 600 ? 25.0 : 1.0; };
  for (int threads : {1, 2, 3}) {
    sph::WorkSplit split;
    split.balance(n, threads, weight);
    const auto r = ranges(split, n, threads);
    if (static_cast<int>(r.size()) != threads || (threads > 1 && r.back().second == 0)) continue;
    std::size_t next = 0;
    double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += weight(i);
    for (const auto& [first, last] : r) {
      CHECK(first == next);  // contiguous, in thread order, no gap and no overlap
      next = last;
      double w = 0;
      for (std::size_t i = first; i < last; ++i) w += weight(i);
      // Each range holds its share to within one particle's weight (the cut falls between
      // particles).
      CHECK(std::abs(w - total / threads) <= 25.0);
    }
    CHECK(next == n);
  }
}

TEST_CASE("work split: an even split by index for another n or another thread count", "[split]") {
  sph::WorkSplit split;
  split.balance(100, 2, [](std::size_t) { return 1.0; });
  // Asked about 90 particles (the split was made for 100): an even split of 90.
  const auto r = ranges(split, 90, 2);
  if (r[1].second == 0) return;  // one thread only on this runtime
  CHECK(r[0] == std::pair<std::size_t, std::size_t>{0, 45});
  CHECK(r[1] == std::pair<std::size_t, std::size_t>{45, 90});
  // Never balanced: even too.
  const sph::WorkSplit none;
  const auto e = ranges(none, 10, 2);
  CHECK(e[0] == std::pair<std::size_t, std::size_t>{0, 5});
  CHECK(e[1] == std::pair<std::size_t, std::size_t>{5, 10});
}
