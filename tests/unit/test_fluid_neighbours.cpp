// FluidNeighbours: the fluid part of each boundary member's list, in the list's order, and the
// members' split where the particles' split cuts.
#include <catch2/catch.hpp>

#include <sph/fluid_neighbours.hpp>
#include <sph/work_split.hpp>

#include <omp.h>

#include <random>
#include <tuple>
#include <vector>

using sph::FluidNeighbours;
using sph::Kind;
using sph::NeighbourGrid;
using sph::Real;
using sph::Vec;

TEST_CASE("fluid neighbours: each member's fluid neighbours in the list's order", "[neighbours]") {
  // A cloud whose lower half is fluid and upper half wall (a wall of which the lower rows touch
  // the fluid and the upper rows do not), with a few fluid particles scattered among the walls.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x;
  std::vector<Kind> kind;
  for (int i = 0; i < 3000; ++i) {
    const Vec<2> p(Real(u(rng)), Real(u(rng)));
    x.push_back(p);
    kind.push_back(p.y() < 0.5 || u(rng) < 0.02 ? Kind::fluid : Kind::ghost);
  }
  NeighbourGrid<2> grid;
  grid.build(x, Real(0.04));
  std::vector<std::uint32_t> members;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (kind[i] != Kind::fluid) members.push_back(static_cast<std::uint32_t>(i));
  REQUIRE(members.size() > 1000);
  for (const int threads : {1, 2}) {
    INFO(threads << " threads");
    omp_set_num_threads(threads);
    // The particles' split: by weight, the fluid heavier, as Simulation cuts them.
    sph::WorkSplit particles;
    particles.balance(x.size(), threads, [&](std::size_t i) { return kind[i] == Kind::fluid ? 20 : 1; });
    FluidNeighbours<2> fluid;
    fluid.build(members, grid, kind, particles);
    REQUIRE(fluid.size() == members.size());
    std::size_t wrong = 0, without = 0, pairs = 0;
    for (std::size_t k = 0; k < members.size(); ++k) {
      std::vector<std::uint32_t> expected;
      for (auto j : grid.neighbours(members[k]))
        if (kind[j] == Kind::fluid) expected.push_back(j);
      const auto got = fluid.of(k);
      wrong += std::vector<std::uint32_t>(got.begin(), got.end()) != expected;
      without += got.empty();
      pairs += got.size();
    }
    CHECK(wrong == 0);
    CHECK(without > members.size() / 2);  // most wall particles are out of the fluid's reach
    CHECK(pairs > 0);
    // The split: contiguous ranges covering the members, thread t's the members among the
    // particles of its range of the particles' split.
    std::vector<std::size_t> first(threads), last(threads), lo(threads), hi(threads);
#pragma omp parallel num_threads(threads)
    {
      const auto t = static_cast<std::size_t>(omp_get_thread_num());
      std::tie(first[t], last[t]) = fluid.split().range(members.size());
      std::tie(lo[t], hi[t]) = particles.range(x.size());
    }
    CHECK(first[0] == 0);
    CHECK(last.back() == members.size());
    std::size_t outside = 0;
    for (int t = 0; t < threads; ++t) {
      if (t > 0) CHECK(last[t - 1] == first[t]);
      for (std::size_t k = first[t]; k < last[t]; ++k) outside += members[k] < lo[t] || members[k] >= hi[t];
    }
    CHECK(outside == 0);
    if (threads == 2) {
      // The members' cut is the particles' cut: the last member below it, the first above.
      CHECK(last[0] > 0);
      CHECK(last[0] < members.size());
      CHECK(members[last[0] - 1] < hi[0]);
      CHECK(members[last[0]] >= hi[0]);
    }
    if (threads == 2) {
      // Members that all lie in the first thread's particles (walls laid before the fluid and
      // never reordered by cell): following the particles would leave their loops to one
      // thread, so they are cut by their own work, each range within one member of half.
      std::vector<std::uint32_t> low;
      for (const auto m : members)
        if (m < hi[0]) low.push_back(m);
      REQUIRE(low.size() > 100);
      FluidNeighbours<2> one_side;
      one_side.build(low, grid, kind, particles);
      std::size_t cut = 0;
#pragma omp parallel num_threads(2)
      if (omp_get_thread_num() == 1) cut = one_side.split().range(low.size()).first;
      std::size_t w0 = 0, total = 0, heaviest = 0;
      for (std::size_t k = 0; k < low.size(); ++k) {
        const std::size_t w = 1 + one_side.of(k).size();
        total += w;
        if (k < cut) w0 += w;
        heaviest = std::max(heaviest, w);
      }
      CHECK(cut > 0);
      CHECK(cut < low.size());
      CHECK(2 * w0 + 2 * heaviest >= total);
      CHECK(2 * w0 <= total + 2 * heaviest);
    }
  }
  omp_set_num_threads(1);
}
