// WorkSplit: contiguous ranges of about equal weight, one per thread, the even fall-back, and the
// shares that follow the threads' recorded speeds.
#include <catch2/catch.hpp>

#include <sph/work_split.hpp>

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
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

TEST_CASE("work split: the shares follow the threads' recorded speeds", "[split]") {
  const std::size_t n = 1200;
  auto weight = [](std::size_t) { return 1.0; };
  sph::WorkSplit split;
  split.balance(n, 2, weight);
  REQUIRE(split.shares() == std::vector<double>{0.5, 0.5});  // nothing recorded yet: even
  // Thread 1 takes twice as long for the same work: it gets a third of the work. Recorded in
  // a region of two threads, each thread its own time.
  auto record = [&](double t0, double t1) {
    bool two = false;
#pragma omp parallel num_threads(2)
    {
      if (omp_get_num_threads() == 2) {
        two = true;
        split.record(omp_get_thread_num() == 0 ? t0 : t1);
      }
    }
    return two;
  };
  if (!record(1.0, 2.0)) return;  // one thread only on this runtime
  split.balance(n, 2, weight);
  CHECK(split.shares()[0] == Approx(2.0 / 3.0));
  CHECK(split.shares()[1] == Approx(1.0 / 3.0));
  const auto r = ranges(split, n, 2);
  CHECK(r[0].second == 800);  // two thirds of the 1200 equal weights
  CHECK(r[1] == std::pair<std::size_t, std::size_t>{800, 1200});
  // Both now take 1 s for their ranges of 800 and 400: speeds 800 and 400 per second, in the
  // ratio of the last (600 and 300); smoothed (half old, half new: 700 and 350) the shares stay.
  REQUIRE(record(1.0, 1.0));
  split.balance(n, 2, weight);
  CHECK(split.shares()[0] == Approx(2.0 / 3.0));
  // A thread far slower is held at half its even share.
  REQUIRE(record(1.0, 100.0));
  split.balance(n, 2, weight);
  CHECK(split.shares()[1] == Approx(0.25));
  CHECK(split.shares()[0] == Approx(0.75));
  // No record since the last balance: the shares stay as they are.
  split.balance(n, 2, weight);
  CHECK(split.shares()[1] == Approx(0.25));
  // Another thread count: even shares again.
  split.balance(n, 3, weight);
  CHECK(split.shares() == std::vector<double>(3, 1.0 / 3.0));
}

TEST_CASE("work split: balance_count cuts by index count in proportion to the recorded speeds", "[split]") {
  const std::size_t n = 1200;
  sph::WorkSplit by_count, by_weight;
  by_count.balance_count(n, 2);
  const auto even = ranges(by_count, n, 2);
  if (even[1].second != 0) CHECK(even[0].second == 600);  // nothing recorded: even
  bool two = false;
#pragma omp parallel num_threads(2)
  {
    if (omp_get_num_threads() == 2) {
      two = true;
      // Thread 0 takes three times as long as thread 1 for its 600.
      by_count.record(omp_get_thread_num() == 0 ? 3.0 : 1.0);
    }
  }
  if (!two) return;  // one thread only on this runtime
  by_count.balance_count(n, 2);
  CHECK(by_count.shares()[0] == Approx(0.25));
  const auto r = ranges(by_count, n, 2);
  CHECK(r[0] == std::pair<std::size_t, std::size_t>{0, 300});
  CHECK(r[1] == std::pair<std::size_t, std::size_t>{300, 1200});
  // The same as balance with every weight 1 at the same shares: three threads, even.
  by_count.balance_count(n, 3);
  by_weight.balance(n, 3, [](std::size_t) { return 1.0; });
  const auto a = ranges(by_count, n, 3), b = ranges(by_weight, n, 3);
  if (a[2].second == 0) return;  // fewer than three threads on this runtime
  CHECK(a == b);
  // An empty range set: every bound 0.
  by_count.balance_count(0, 2);
  CHECK(ranges(by_count, 0, 2)[1] == std::pair<std::size_t, std::size_t>{0, 0});
}

TEST_CASE("work split: follow cuts a sorted index list where the particles are cut", "[split]") {
  const std::size_t n = 1000;
  sph::WorkSplit particles;
  particles.balance(n, 3, [](std::size_t i) { return i < 600 ? 25.0 : 1.0; });
  // Every seventh particle, and the ones at the particles' cuts and just before them.
  const auto cut = ranges(particles, n, 3);
  if (cut.back().second == 0) return;  // fewer threads on this runtime
  std::vector<std::uint32_t> members;
  for (std::uint32_t i = 0; i < n; ++i)
    if (i % 7 == 0 || i == cut[1].first || i + 1 == cut[1].first || i == cut[2].first) members.push_back(i);
  sph::WorkSplit follow;
  follow.follow(members, particles);
  const auto r = ranges(follow, members.size(), 3);
  for (std::size_t t = 0; t < 3; ++t) {
    CHECK(r[t].first == (t == 0 ? 0 : r[t - 1].second));  // contiguous, covering every member
    for (std::size_t k = r[t].first; k < r[t].second; ++k) {
      CHECK(members[k] >= cut[t].first);
      CHECK(members[k] < cut[t].second);
    }
  }
  CHECK(r[2].second == members.size());
  // Before the particles are balanced, an even split (range's fall-back).
  sph::WorkSplit none, early;
  early.follow(members, none);
  CHECK(ranges(early, members.size(), 2)[0].second == members.size() / 2);
}

TEST_CASE("work split: stealing takes every index once, from the owner's front first", "[split]") {
  // A thread held up (here: thread 0 busy elsewhere before its first chunk) leaves the end of
  // its range to the others; every index is still taken exactly once, and a thread's first chunk
  // of its own range is its front, so each thread starts where it works in the step's other loops.
  const std::size_t n = 10000;
  for (int threads : {1, 2, 3, 4}) {
    sph::WorkSplit split;
    split.balance(n, threads, [](std::size_t i) { return i < 3000 ? 5.0 : 1.0; });
    sph::WorkSplit::Stealing chunks;
    chunks.prepare(split, n, threads);
    std::vector<int> taken(n, 0);
    std::vector<std::pair<std::size_t, std::size_t>> first_chunk(static_cast<std::size_t>(threads), {n, n});
    std::vector<std::pair<std::size_t, std::size_t>> own(static_cast<std::size_t>(threads), {n, n});
    std::vector<std::size_t> stolen(static_cast<std::size_t>(threads), 0);
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      own[t] = split.range(n);
      if (t == 0 && omp_get_num_threads() > 1) {
        const double until = omp_get_wtime() + 0.05;
        while (omp_get_wtime() < until) {
        }
      }
      std::size_t first = 0, last = 0;
      bool mine = true, started = false;
      while (chunks.next(first, last, mine)) {
        // The owner's first chunk of its own range is its front (thieves take from the back).
        if (!started && mine) first_chunk[t] = {first, last};
        started = true;
        if (!mine) stolen[t] += last - first;
        for (std::size_t i = first; i < last; ++i) {
#pragma omp atomic
          ++taken[i];
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) REQUIRE(taken[i] == 1);
    for (std::size_t t = 0; t < first_chunk.size(); ++t) {
      if (own[t].first == n || own[t].first == own[t].second || first_chunk[t].first == n) continue;
      CHECK(first_chunk[t].first == own[t].first);
    }
    // The threads that were not held up took part of thread 0's range (it slept for longer
    // than the whole loop takes the others).
    std::size_t others = 0;
    for (std::size_t t = 1; t < stolen.size(); ++t) others += stolen[t];
    if (threads > 1 && own.size() > 1 && own[1].first != n) CHECK(others > 0);
  }
}
