// FluidNeighbours: the fluid part of each boundary member's list, in the list's order, and the
// members' split by work.
#include <catch2/catch.hpp>

#include <sph/fluid_neighbours.hpp>

#include <omp.h>

#include <random>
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
    FluidNeighbours<2> fluid;
    fluid.build(members, grid, kind);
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
    // The split: contiguous ranges covering the members, each with about half the work.
    std::vector<std::size_t> first(threads), last(threads);
#pragma omp parallel num_threads(threads)
    {
      const auto [b, e] = fluid.split().range(members.size());
      first[static_cast<std::size_t>(omp_get_thread_num())] = b;
      last[static_cast<std::size_t>(omp_get_thread_num())] = e;
    }
    CHECK(first[0] == 0);
    CHECK(last.back() == members.size());
    if (threads == 2) {
      CHECK(last[0] == first[1]);
      auto work = [&](std::size_t b, std::size_t e) {
        std::size_t w = 0;
        for (std::size_t k = b; k < e; ++k) w += 1 + fluid.of(k).size();
        return w;
      };
      const std::size_t total = work(0, members.size());
      // The cut falls between members: each range is within one member's weight of half.
      std::size_t heaviest = 0;
      for (std::size_t k = 0; k < members.size(); ++k) heaviest = std::max(heaviest, 1 + fluid.of(k).size());
      CHECK(work(first[0], last[0]) * 2 + 2 * heaviest >= total);
      CHECK(work(first[0], last[0]) * 2 <= total + 2 * heaviest);
      // Balanced by work, not by count: the first range (the members by the fluid) is the shorter.
      CHECK(last[0] - first[0] < members.size() / 2);
    }
  }
  omp_set_num_threads(1);
}
