// Kernel gradient correction (the formula of Simulation::compute_kgc in libsph/src/simulation.cpp):
//   M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij = -sum_j V_j F(r_ij) x_ij x_ij^T,  L_i = M_i^-1,
//   grad f_i = sum_j V_j (f_j - f_i) L_i grad_i W_ij,
// which differentiates a linear field exactly wherever M_i is invertible: inside the fluid and at a
// free edge, where the plain SPH gradient is visibly wrong.
#include <catch2/catch.hpp>

#include <sph/kernel.hpp>
#include <sph/neighbour_grid.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <type_traits>
#include <vector>

namespace {

using sph::Kernel;
using sph::KernelType;
using sph::Mat;
using sph::NeighbourGrid;
using sph::Real;
using sph::Vec;

constexpr bool real_is_float = std::is_same_v<Real, float>;

template <int D>
struct Cloud {
  std::vector<Vec<D>> x;
  std::vector<Real> V;          // volumes m/rho, deliberately not uniform
  std::vector<int> wall_depth;  // lattice layers to the nearest face of the block (0 = on the edge)
};

// A block of n^D lattice points of spacing dx, jittered by up to 0.2 dx per axis, with volumes
// dx^D (1 +- 10 %).
template <int D>
Cloud<D> jittered_block(int n, Real dx, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), vol(0.9, 1.1);
  Cloud<D> c;
  std::array<int, 3> k{0, 0, 0};
  const int total = D == 2 ? n * n : n * n * n;
  for (int s = 0; s < total; ++s) {
    k[0] = s % n;
    k[1] = (s / n) % n;
    k[2] = s / (n * n);
    Vec<D> p;
    int depth = n;
    for (int d = 0; d < D; ++d) {
      p[d] = Real((k[static_cast<std::size_t>(d)] + 0.5 + jitter(rng)) * double(dx));
      depth = std::min({depth, k[static_cast<std::size_t>(d)], n - 1 - k[static_cast<std::size_t>(d)]});
    }
    c.x.push_back(p);
    c.V.push_back(Real(vol(rng) * std::pow(double(dx), D)));
    c.wall_depth.push_back(depth);
  }
  return c;
}

template <int D>
void check_kgc(KernelType type, int n, std::uint32_t seed) {
  const Real dx = Real(0.01);
  const Kernel<D> kernel(type, Real(1.33) * dx);
  const auto cloud = jittered_block<D>(n, dx, seed);
  const std::size_t np = cloud.x.size();
  NeighbourGrid<D> grid;
  grid.build(cloud.x, kernel.support_radius());

  Vec<D> a;
  if constexpr (D == 2)
    a << Real(1.7), Real(-0.6);
  else
    a << Real(1.7), Real(-0.6), Real(2.3);
  const Real b = Real(4.2);
  std::vector<Real> f(np);
  for (std::size_t i = 0; i < np; ++i) f[i] = a.dot(cloud.x[i]) + b;

  // Corrected gradient: exact up to rounding. The differences f_j - f_i ~ |a| dx carry a rounding
  // error eps |f| ~ 1e-15, amplified by 1/dx and by the condition of M (< 10 at an edge):
  // ~1e-12 relative in double; in float ~1e-4.
  const double exact_tol = real_is_float ? 1e-3 : 1e-10;
  // Layers counted as "interior": farther than the support 2h = 2.66 dx from every face.
  const int interior_depth = 3;
  int interior = 0, edge = 0;
  double worst_interior = 0, worst_edge = 0, best_plain_edge = 1e30;
  for (std::size_t i = 0; i < np; ++i) {
    Mat<D> M = Mat<D>::Zero();
    for (std::uint32_t j : grid.neighbours(i)) {
      const Vec<D> xij = cloud.x[i] - cloud.x[j];
      M.noalias() -= (cloud.V[j] * kernel.F(xij.norm())) * xij * xij.transpose();  // as compute_kgc
    }
    // Same matrix from its definition sum V_j (x_j - x_i) (x) grad_i W_ij.
    Mat<D> M_def = Mat<D>::Zero();
    for (std::uint32_t j : grid.neighbours(i)) {
      const Vec<D> xij = cloud.x[i] - cloud.x[j];
      M_def += cloud.V[j] * (cloud.x[j] - cloud.x[i]) * (kernel.F(xij.norm()) * xij).transpose();
    }
    REQUIRE((M - M_def).norm() <= 1e-12 * M.norm() + (real_is_float ? 1e-6 : 0.0));  // same sums, rounding only
    REQUIRE(std::abs(M.determinant()) > 1e-3);  // invertible everywhere in a 2D/3D block
    const Mat<D> L = M.inverse();

    Vec<D> g_plain = Vec<D>::Zero(), g_kgc = Vec<D>::Zero();
    for (std::uint32_t j : grid.neighbours(i)) {
      const Vec<D> xij = cloud.x[i] - cloud.x[j];
      const Vec<D> grad = kernel.F(xij.norm()) * xij;  // grad_i W_ij
      g_plain += cloud.V[j] * (f[j] - f[i]) * grad;
      g_kgc += cloud.V[j] * (f[j] - f[i]) * (L * grad);
    }
    const double err_kgc = double((g_kgc - a).norm() / a.norm());
    const double err_plain = double((g_plain - a).norm() / a.norm());
    if (cloud.wall_depth[i] >= interior_depth) {
      ++interior;
      worst_interior = std::max(worst_interior, err_kgc);
    } else if (cloud.wall_depth[i] == 0) {
      ++edge;
      worst_edge = std::max(worst_edge, err_kgc);
      best_plain_edge = std::min(best_plain_edge, err_plain);
    }
  }
  INFO(D << "D " << sph::kernel_name(type) << ": " << interior << " interior, " << edge
         << " edge particles; worst KGC error interior " << worst_interior << ", edge " << worst_edge
         << "; smallest plain error at the edge " << best_plain_edge);
  REQUIRE(interior > 0);
  REQUIRE(edge > 0);
  CHECK(worst_interior < exact_tol);
  CHECK(worst_edge < exact_tol);
  // Half the kernel support is missing at a free edge: the plain gradient misses by O(30 %) there;
  // 1e-2 is far below that and far above rounding, so this shows what the correction adds.
  CHECK(best_plain_edge > 1e-2);
}

}  // namespace

TEST_CASE("kgc: corrected gradient of a linear field is exact inside and at a free edge, 2D", "[kgc]") {
  check_kgc<2>(KernelType::cubic_spline, 30, 11u);
  check_kgc<2>(KernelType::wendland_c2, 30, 12u);
}

TEST_CASE("kgc: corrected gradient of a linear field is exact inside and at a free edge, 3D", "[kgc]") {
  check_kgc<3>(KernelType::cubic_spline, 12, 13u);
  check_kgc<3>(KernelType::wendland_c2, 12, 14u);
}

TEST_CASE("kgc: without jitter the plain gradient is already close inside, not at the edge", "[kgc]") {
  // Control for the test above: on a regular lattice the uncorrected gradient is accurate to the
  // lattice moment error (|M - I| < 3e-2 at h = 1.33 dx, see the kernel tests) in the interior, and
  // wrong by far more at the free edge.
  const Real dx = Real(0.01);
  const Kernel<2> kernel(KernelType::cubic_spline, Real(1.33) * dx);
  std::vector<Vec<2>> x;
  const int n = 20;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) x.push_back(Vec<2>(Real((i + 0.5) * dx), Real((j + 0.5) * dx)));
  NeighbourGrid<2> grid;
  grid.build(x, kernel.support_radius());
  const Vec<2> a(Real(1), Real(2));
  const Real V = dx * dx;
  auto plain = [&](std::size_t i) {
    Vec<2> g = Vec<2>::Zero();
    for (std::uint32_t j : grid.neighbours(i)) {
      const Vec<2> xij = x[i] - x[j];
      g += V * (a.dot(x[j]) - a.dot(x[i])) * kernel.F(xij.norm()) * xij;
    }
    return g;
  };
  const std::size_t centre = n / 2 * n + n / 2, edge = n / 2;  // (10, 10) and (10, 0)
  CHECK((plain(centre) - a).norm() / a.norm() < 3e-2);  // lattice moment error only
  CHECK((plain(edge) - a).norm() / a.norm() > 0.2);     // half the support missing
}
