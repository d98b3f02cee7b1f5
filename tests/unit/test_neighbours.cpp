// Cell-linked-list neighbour search against brute force, cell_order, and thread independence.
#include <catch2/catch.hpp>

#include <sph/neighbour_grid.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using sph::NeighbourGrid;
using sph::Real;
using sph::Vec;

// Restores the OpenMP thread count when a test ends, even on a failed REQUIRE.
struct ThreadCountGuard {
  int saved = omp_get_max_threads();
  ~ThreadCountGuard() { omp_set_num_threads(saved); }
};

// A few thousand points: a uniform cloud, a tight cluster (many points per cell), duplicated
// points (distance 0), and a handful of isolated points far away (a sparse grid of many empty cells).
template <int D>
std::vector<Vec<D>> point_set(std::uint32_t seed, int n_uniform, int n_cluster) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 0.01);
  std::vector<Vec<D>> x;
  for (int i = 0; i < n_uniform; ++i) {
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = Real(u(rng));
    x.push_back(p);
  }
  Vec<D> centre = Vec<D>::Constant(Real(0.6));
  for (int i = 0; i < n_cluster; ++i) {
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = centre[d] + Real(gauss(rng));
    x.push_back(p);
  }
  // Exact duplicates and points far apart, some of them pairs closer than any radius below.
  for (int i = 0; i < 5; ++i) x.push_back(x[static_cast<std::size_t>(i) * 7]);
  // (In 3D closer in: the grid allocates every cell of the bounding box.)
  const Real s = D == 2 ? Real(1) : Real(0.25);
  Vec<D> far = Vec<D>::Constant(-3 * s);
  x.push_back(far);
  x.push_back(far + Vec<D>::Unit(0) * Real(0.001));
  x.push_back(Vec<D>::Constant(Real(4.5) * s));
  x.push_back(Vec<D>::Unit(D - 1) * Real(7) * s);
  // Shuffle so that nothing about the input order helps.
  std::shuffle(x.begin(), x.end(), rng);
  return x;
}

template <int D>
std::vector<std::vector<std::uint32_t>> brute_force(const std::vector<Vec<D>>& x, Real radius) {
  std::vector<std::vector<std::uint32_t>> out(x.size());
  const Real r2 = radius * radius;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < x.size(); ++j)
      if (j != i && (x[j] - x[i]).squaredNorm() < r2) out[i].push_back(static_cast<std::uint32_t>(j));
  return out;
}

template <int D>
void check_against_brute_force(std::uint32_t seed, int n_uniform, int n_cluster) {
  const auto x = point_set<D>(seed, n_uniform, n_cluster);
  for (const Real radius : {Real(D == 2 ? 0.005 : 0.015), Real(0.03), Real(0.1), Real(0.4)}) {
    INFO(D << "D, " << x.size() << " points, radius " << radius);
    NeighbourGrid<D> grid;
    grid.build(x, radius);
    REQUIRE(grid.size() == x.size());
    CHECK(grid.radius() == radius);
    const auto expected = brute_force<D>(x, radius);
    std::size_t pairs = 0, mismatches = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto span = grid.neighbours(i);
      std::vector<std::uint32_t> got(span.begin(), span.end());
      std::sort(got.begin(), got.end());
      pairs += expected[i].size();
      if (got != expected[i]) {
        if (mismatches++ < 3) {
          UNSCOPED_INFO("particle " << i << ": " << got.size() << " neighbours, brute force "
                                    << expected[i].size());
        }
      }
    }
    CHECK(mismatches == 0);
    CHECK(grid.pair_count() == pairs);
    CHECK(grid.mean_neighbours() == Approx(double(pairs) / double(x.size())));  // same ratio, rounding only
  }
}

template <int D>
void check_cell_order(std::uint32_t seed) {
  const auto x = point_set<D>(seed, 1500, 300);
  NeighbourGrid<D> grid;
  const Real radius = Real(0.05);
  const auto order = grid.cell_order(x, radius);
  REQUIRE(order.size() == x.size());
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> identity(x.size());
  std::iota(identity.begin(), identity.end(), 0u);
  CHECK(bool(sorted == identity));
  // Ordered by cell: the lexicographic cell key (slowest axis first) never decreases.
  Vec<D> lo = x[0];
  for (const auto& p : x) lo = lo.cwiseMin(p);
  const auto axes = grid.axes();
  auto key = [&](std::uint32_t i) {
    std::vector<long> k(D);
    for (int r = 0; r < D; ++r) {
      const int d = axes[static_cast<std::size_t>(r)];
      k[static_cast<std::size_t>(D - 1 - r)] = long((x[i][d] - lo[d]) / radius);
    }
    return k;
  };
  std::size_t decreasing = 0;
  for (std::size_t s = 1; s < order.size(); ++s)
    if (key(order[s]) < key(order[s - 1])) ++decreasing;
  CHECK(decreasing == 0);
  // Neighbour lists are the same (as sets of positions) after applying the permutation.
  std::vector<Vec<D>> xp(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xp[i] = x[order[i]];
  NeighbourGrid<D> a, b;
  a.build(x, radius);
  b.build(xp, radius);
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> na(a.neighbours(order[i]).begin(), a.neighbours(order[i]).end());
    std::vector<std::uint32_t> nb;
    for (auto j : b.neighbours(i)) nb.push_back(order[j]);
    std::sort(na.begin(), na.end());
    std::sort(nb.begin(), nb.end());
    if (na != nb) ++mismatches;
  }
  CHECK(mismatches == 0);
}

std::size_t first_difference(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  const auto m = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return static_cast<std::size_t>(m.first - a.begin());
}

template <int D>
void check_thread_independence(std::uint32_t seed) {
  ThreadCountGuard guard;
  const auto x = point_set<D>(seed, 3000, 500);
  for (const Real radius : {Real(0.02), Real(0.1)}) {
    INFO(D << "D radius " << radius);
    std::vector<std::vector<std::uint32_t>> lists;
    std::vector<std::vector<std::uint32_t>> offsets;
    for (const int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      NeighbourGrid<D> grid;
      grid.build(x, radius);
      std::vector<std::uint32_t> flat, off{0};
      for (std::size_t i = 0; i < grid.size(); ++i) {
        for (auto j : grid.neighbours(i)) flat.push_back(j);  // order kept: the list must be identical
        off.push_back(static_cast<std::uint32_t>(flat.size()));
      }
      lists.push_back(flat);
      offsets.push_back(off);
    }
    // Compared as bools: Catch would print lists of 1e5 entries on failure.
    for (std::size_t t : {std::size_t(1), std::size_t(2)}) {
      INFO((t + 1) << " threads: first difference at entry " << first_difference(lists[t], lists[0]));
      CHECK(lists[t].size() == lists[0].size());
      CHECK(bool(lists[t] == lists[0]));
      CHECK(bool(offsets[t] == offsets[0]));
    }
    // A grid reused with another thread count (its per-thread blocks resized) gives the same list.
    NeighbourGrid<D> reused;
    omp_set_num_threads(2);
    reused.build(x, radius);
    omp_set_num_threads(1);
    reused.build(x, radius);
    std::vector<std::uint32_t> flat;
    for (std::size_t i = 0; i < reused.size(); ++i)
      for (auto j : reused.neighbours(i)) flat.push_back(j);
    CHECK(bool(flat == lists[0]));
  }
}

}  // namespace

TEST_CASE("neighbours: grid equals brute force in 2D", "[neighbours]") {
  check_against_brute_force<2>(12345u, 2500, 800);
  check_against_brute_force<2>(777u, 3000, 0);
}

TEST_CASE("neighbours: grid equals brute force in 3D", "[neighbours]") {
  check_against_brute_force<3>(2024u, 2500, 800);
}

TEST_CASE("neighbours: a particle without role bit 0 lists only the neighbours with bit 1, in order", "[neighbours]") {
  // build_list's roles (Simulation: fluid 3, a wall particle 0 or, where its treatment reads
  // virtual neighbours, 1): the filtered list is the full one with the others taken out, in the
  // full list's order, and the listing particles' lists are unchanged.
  const auto x = point_set<3>(99u, 2000, 500);
  const Real radius = Real(0.1);
  std::vector<std::uint8_t> role(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) role[i] = std::uint8_t(i % 3 == 0 ? 3 : (i % 7 == 1 ? 1 : 0));
  NeighbourGrid<3> full, filtered;
  full.build(x, radius);
  filtered.bin(x, radius);
  filtered.build_list(x, role);
  std::size_t lists_checked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> expected;
    for (std::uint32_t j : full.neighbours(i))
      if ((role[i] & 1) || (role[j] & 2)) expected.push_back(j);
    const auto got = filtered.neighbours(i);
    REQUIRE(std::vector<std::uint32_t>(got.begin(), got.end()) == expected);
    lists_checked += (role[i] & 1) ? 0 : 1;
  }
  CHECK(lists_checked > 1000);
  CHECK(filtered.pair_count() < full.pair_count());
  const std::vector<std::uint8_t> wrong(3, 3);
  CHECK_THROWS_AS(filtered.build_list(x, wrong), std::logic_error);
}

TEST_CASE("neighbours: degenerate inputs (empty, one point, all points equal, on a line)", "[neighbours]") {
  NeighbourGrid<2> grid;
  grid.build({}, Real(0.1));
  CHECK(grid.size() == 0);
  CHECK(grid.pair_count() == 0);
  grid.build({Vec<2>(1, 2)}, Real(0.1));
  REQUIRE(grid.size() == 1);
  CHECK(grid.neighbours(0).empty());
  // All points at one position: everyone neighbours everyone else.
  std::vector<Vec<2>> same(10, Vec<2>(0.5, 0.5));
  grid.build(same, Real(0.1));
  for (std::size_t i = 0; i < same.size(); ++i) CHECK(grid.neighbours(i).size() == 9);
  // Points on a line at spacing 1 with radius exactly 1: |x_ij| < radius is strict.
  std::vector<Vec<2>> line;
  for (int i = 0; i < 20; ++i) line.push_back(Vec<2>(Real(i), 0));
  grid.build(line, Real(1));
  CHECK(grid.pair_count() == 0);
  grid.build(line, Real(1.5));
  CHECK(grid.pair_count() == 38);  // 19 adjacent pairs, each counted from both sides
  CHECK_THROWS(grid.build(line, Real(0)));
  // A particle that flew away: too many cells is an error, not an allocation of 1e14 cells.
  CHECK_THROWS_AS(grid.build({Vec<2>(0, 0), Vec<2>(1e4, 1e4)}, Real(1e-3)), std::runtime_error);
  // An infinite position is rejected (it makes the bounding box infinite).
  CHECK_THROWS_AS(grid.build({Vec<2>(0, 0), Vec<2>(INFINITY, 0)}, Real(0.1)), std::runtime_error);
}

TEST_CASE("neighbours: a NaN position is rejected wherever it is in the list", "[neighbours]") {
  // bin() checks finiteness only on the bounding box; cwiseMin/cwiseMax drop a NaN unless it is
  // the first point, so a NaN anywhere but x[0] goes unnoticed (and is cast to an integer cell).
  NeighbourGrid<2> grid;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  CHECK_THROWS_AS(grid.build({Vec<2>(nan, 0), Vec<2>(0, 0)}, Real(0.1)), std::runtime_error);
  CHECK_THROWS_AS(grid.build({Vec<2>(0, 0), Vec<2>(nan, 0)}, Real(0.1)), std::runtime_error);
  CHECK_THROWS_AS(grid.build({Vec<2>(0, 0), Vec<2>(1, 1), Vec<2>(0, nan)}, Real(0.1)), std::runtime_error);
}

namespace {

// The cells are numbered along the axis with the fewest cells first: stretched along each axis
// in turn, the point set's longest axis is the slowest, and the list still equals brute force.
template <int D>
void check_axes_follow_the_box(std::uint32_t seed) {
  auto base = point_set<D>(seed, 1200, 200);
  // Only the unit cloud and its cluster (the far points would set the box).
  base.erase(std::remove_if(base.begin(), base.end(),
                            [](const Vec<D>& p) { return (p.array() < -0.5).any() || (p.array() > 1.5).any(); }),
             base.end());
  const Real radius = Real(0.08);
  for (int a = 0; a < D; ++a) {
    INFO(D << "D, stretched along axis " << a);
    auto x = base;
    for (auto& p : x) p[a] *= Real(3);
    NeighbourGrid<D> grid;
    grid.build(x, radius);
    const auto& axes = grid.axes();
    CHECK(axes[D - 1] == a);
    std::vector<int> sorted(axes.begin(), axes.end());
    std::sort(sorted.begin(), sorted.end());
    for (int d = 0; d < D; ++d) CHECK(sorted[static_cast<std::size_t>(d)] == d);  // a permutation
    const auto expected = brute_force<D>(x, radius);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::vector<std::uint32_t> got(grid.neighbours(i).begin(), grid.neighbours(i).end());
      std::sort(got.begin(), got.end());
      mismatches += got != expected[i];
    }
    CHECK(mismatches == 0);
  }
}

}  // namespace

TEST_CASE("neighbours: the cells are numbered along the box's shortest side first", "[neighbours]") {
  check_axes_follow_the_box<2>(41u);
  check_axes_follow_the_box<3>(42u);
}

TEST_CASE("neighbours: cell_order returns a permutation sorted by cell", "[neighbours]") {
  check_cell_order<2>(99u);
  check_cell_order<3>(98u);
}

TEST_CASE("neighbours: the list is identical with 1, 2 and 3 OpenMP threads", "[neighbours]") {
  const int before = omp_get_max_threads();
  check_thread_independence<2>(31u);
  check_thread_independence<3>(32u);
  CHECK(omp_get_max_threads() == before);  // restored
}

namespace {

template <int D>
std::vector<std::uint32_t> flat_list(const NeighbourGrid<D>& grid) {
  std::vector<std::uint32_t> flat;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    flat.push_back(std::numeric_limits<std::uint32_t>::max());  // row separator: counts compared too
    for (auto j : grid.neighbours(i)) flat.push_back(j);
  }
  return flat;
}

template <int D>
void check_follow_binned_order(std::uint32_t seed) {
  const auto x = point_set<D>(seed, 1500, 300);
  const Real radius = Real(0.05);
  // One bin, the particles permuted by it, the bin following them: the list is the one a bin of
  // the permuted positions from scratch gives, entry for entry.
  NeighbourGrid<D> followed;
  followed.bin(x, radius);
  CHECK(followed.out_of_cell_order() > 0);  // random points are far from cell order
  const std::vector<std::uint32_t> order = followed.binned_order();
  std::vector<Vec<D>> xp(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xp[i] = x[order[i]];
  followed.follow_binned_order();
  CHECK(followed.out_of_cell_order() == 0);
  followed.build_list(xp);
  NeighbourGrid<D> fresh;
  fresh.bin(xp, radius);
  CHECK(fresh.out_of_cell_order() == 0);  // positions in cell order
  std::vector<std::uint32_t> identity(x.size());
  std::iota(identity.begin(), identity.end(), 0u);
  CHECK(bool(fresh.binned_order() == identity));
  CHECK(bool(followed.binned_order() == identity));
  fresh.build_list(xp);
  CHECK(followed.pair_count() == fresh.pair_count());
  CHECK(bool(flat_list(followed) == flat_list(fresh)));
  // One particle from the middle put where the first is (so the bounding box, and with it every
  // other particle's cell, stays): out of cell order by one.
  auto moved = xp;
  const std::size_t mid = xp.size() / 2;
  moved[mid] = xp[0];
  auto box = [](const std::vector<Vec<D>>& p) {
    Vec<D> lo = p[0], hi = p[0];
    for (const auto& q : p) {
      lo = lo.cwiseMin(q);
      hi = hi.cwiseMax(q);
    }
    return std::pair{lo, hi};
  };
  REQUIRE(box(moved) == box(xp));
  NeighbourGrid<D> one;
  one.bin(moved, radius);
  CHECK(one.out_of_cell_order() == 1);
  // build_list wants the bin's particles.
  CHECK_THROWS_AS(one.build_list(std::vector<Vec<D>>(moved.begin(), moved.end() - 1)), std::logic_error);
}

}  // namespace

TEST_CASE("neighbours: a bin that follows the particles' reorder gives the list of a fresh bin", "[neighbours]") {
  check_follow_binned_order<2>(31u);
  check_follow_binned_order<3>(32u);
}
