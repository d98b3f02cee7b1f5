// The corrected interpolation of virtual particles (eqs 19-24): Shepard reproduces constants and
// MLS linear fields on an irregular neighbour set, also for a ghost point inside a wall whose
// support the wall cuts, and MLS falls back to Shepard on a degenerate (collinear) set.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"

namespace {

// ------------------------------------------------------------------------------------------------
// Interpolation (eqs 19-24)
// ------------------------------------------------------------------------------------------------

/// Uniform numbers in [0, 1) from mt19937 directly (std::uniform_real_distribution is not the same
/// on every standard library; the generator is).
struct Uniform {
  std::mt19937 gen;
  explicit Uniform(unsigned seed) : gen(seed) {}
  double operator()() { return double(gen()) / 4294967296.0; }
};

/// An irregular cloud for interpolation: lattice points (k + 1/2) dx, k in [-n, n), each jittered
/// by up to 0.3 dx per coordinate, with a volume V_j varying in [0.6, 1.4] dx^D per particle (so
/// masses differ). P.rho is filled with nonsense: interpolate must read densities through rho_of.
template <int D>
struct Cloud {
  sph::ParticleSet<D> P;
  std::vector<Real> volume;
  std::vector<std::uint32_t> all;  ///< every index: the "neighbour list" handed to interpolate
};

template <int D>
Cloud<D> jittered_cloud(Real dx, int n, unsigned seed) {
  Cloud<D> c;
  Uniform u(seed);
  Eigen::Matrix<int, D, 1> k = Eigen::Matrix<int, D, 1>::Constant(-n);
  while (true) {
    Vec<D> x;
    for (int d = 0; d < D; ++d) x[d] = Real((k[d] + 0.5 + 0.6 * (u() - 0.5)) * double(dx));
    Real V = Real((0.6 + 0.8 * u()) * std::pow(double(dx), D));
    c.P.add(x, Vec<D>::Zero(), Real(-12345), V, Kind::fluid);  // m set per field below
    c.volume.push_back(V);
    c.all.push_back(static_cast<std::uint32_t>(c.all.size()));
    int d = 0;
    while (d < D && ++k[d] >= n) {
      k[d] = -n;
      ++d;
    }
    if (d == D) break;
  }
  return c;
}

/// Field values f_j and masses m_j = f_j V_j, so that sum_j m_j W^new_ij interpolates f.
template <int D, class Field>
std::vector<Real> set_field(Cloud<D>& c, Field f) {
  std::vector<Real> values(c.P.size());
  for (std::size_t j = 0; j < c.P.size(); ++j) {
    values[j] = f(c.P.x[j]);
    c.P.m[j] = values[j] * c.volume[j];
  }
  return values;
}

template <int D>
Vec<D> point(double a, double b, double c = 0) {
  Vec<D> x;
  x[0] = Real(a);
  x[1] = Real(b);
  if constexpr (D == 3) x[2] = Real(c);
  return x;
}

template <int D>
void check_shepard_constant() {
  const Real dx = Real(0.01);
  const sph::Kernel<D> kernel(sph::KernelType::cubic_spline, Real(1.33) * dx);
  auto c = jittered_cloud<D>(dx, D == 2 ? 5 : 4, 20120 + D);
  const Real rho_c = Real(998.2);
  const auto f = set_field(c, [&](const Vec<D>&) { return rho_c; });
  const Vec<D> v_c = point<D>(0.7, -1.3, 2.1);
  auto rho_of = [&](std::uint32_t j) { return f[j]; };
  auto v_of = [&](std::uint32_t) { return v_c; };
  auto accept = [](std::uint32_t) { return true; };
  // Shepard is exact for a constant whatever the neighbours: only rounding of a sum of ~50-150
  // terms remains (1e-12 double, 1e-5 float, both far above that and far below any real error).
  const double tol = real_is_float ? 1e-5 : 1e-12;
  // An interior point, a point in the outer row of the cloud (support partly empty), and a point
  // outside it, 1.1 dx beyond the outer row (one-sided support): the constant comes out at each.
  const double edge = (D == 2 ? 5 : 4) * double(dx);
  for (const Vec<D>& xi : {point<D>(0.0013, -0.0021, 0.0007), point<D>(0.0031, edge - 0.004, -0.0012),
                          point<D>(-0.0027, edge + 0.006, 0.0019)}) {
    INFO("D = " << D << ", xi = " << xi.transpose());
    for (const Interpolation method : {Interpolation::shepard, Interpolation::mls}) {
      INFO("method " << sph::interpolation_name(method));
      const auto r = sph::interpolate<D>(c.P, kernel, xi, c.all, method, accept, rho_of, v_of);
      REQUIRE(r.count > 0);
      CHECK(std::abs(double(r.rho) / double(rho_c) - 1) < tol);  // see tol above
      CHECK((r.v - v_c).norm() < tol * v_c.norm());               // see tol above
    }
  }
}

template <int D>
void check_mls_linear() {
  const Real dx = Real(0.01);
  const sph::Kernel<D> kernel(sph::KernelType::cubic_spline, Real(1.33) * dx);
  auto c = jittered_cloud<D>(dx, D == 2 ? 5 : 4, 1994 + D);
  // rho = a + b . x: a gradient of 2-10 kg/m^3 per dx (rho stays within 1000 +- 10%), strong
  // enough for Shepard's first-moment error at a one-sided support to stand out clearly.
  const Real a = 1000;
  const Vec<D> b = point<D>(200, -1000, 300);
  auto exact = [&](const Vec<D>& x) { return a + b.dot(x); };
  const auto f = set_field(c, exact);
  // A linear velocity field too: velocity is always the Shepard average, for both methods.
  auto vel = [](const Vec<D>& x) { return Vec<D>(point<D>(1, 2, 3) + Real(40) * x); };
  auto rho_of = [&](std::uint32_t j) { return f[j]; };
  auto v_of = [&](std::uint32_t j) { return vel(c.P.x[j]); };
  // MLS solves a (D+1)^2 system scaled by h: only rounding amplified by its condition number
  // remains (measured <= 5e-15 relative in double); 1e-10 leaves room for other compilers and
  // is 1e7 below Shepard's error at the ghost points. In float, eps 6e-8 times the same: 2e-4.
  const double tol_mls = real_is_float ? 2e-4 : 1e-10;

  SECTION("interior point") {
    auto accept = [](std::uint32_t) { return true; };
    const Vec<D> xi = point<D>(0.0013, -0.0021, 0.0007);
    INFO("D = " << D << ", xi = " << xi.transpose());
    const auto m = sph::interpolate<D>(c.P, kernel, xi, c.all, Interpolation::mls, accept, rho_of, v_of);
    const auto s = sph::interpolate<D>(c.P, kernel, xi, c.all, Interpolation::shepard, accept, rho_of, v_of);
    REQUIRE(m.count > 10);
    const double err_mls = std::abs(double(m.rho) - double(exact(xi))) / double(a);
    const double err_shep = std::abs(double(s.rho) - double(exact(xi))) / double(a);
    INFO("relative error MLS " << err_mls << ", Shepard " << err_shep);
    CHECK(err_mls < tol_mls);  // see tol_mls above
    // Velocity is Shepard's in both methods: same sums, same order (rounding only).
    CHECK((m.v - s.v).norm() < (real_is_float ? 1e-5 : 1e-13) * s.v.norm());
  }

  SECTION("ghost point inside a wall that cuts the support") {
    // The wall fills y <= 0; fluid neighbours are the points with y > 0 (the rows at
    // (k + 1/2) dx +- 0.3 dx keep their sign). The ghost points lie dx/4 and dx/2 deep in the
    // wall, i.e. up to one spacing below the nearest row: the place of the coupled dynamic
    // treatment's first ghost layer (depth 1.5 dx) below its repulsive line (depth dx/2).
    // (Deeper, the support holds too few rows: at depth dx the moment matrix's determinant
    // relative to (sum V W)^(D+1) is 1e-4..1e-3 in 2D and 1e-5..3e-4 in 3D, regular or jittered
    // lattice, under interpolate's 1e-3 threshold, and it falls back to Shepard.)
    const Real y_wall = 0;
    auto accept = [&](std::uint32_t j) { return c.P.x[j][1] > y_wall; };
    for (const double depth : {0.25, 0.5}) {
      const Vec<D> xi = point<D>(0.0013, y_wall - depth * double(dx), -0.0008);
      INFO("D = " << D << ", ghost at depth " << depth << " dx, xi = " << xi.transpose());
      const auto m = sph::interpolate<D>(c.P, kernel, xi, c.all, Interpolation::mls, accept, rho_of, v_of);
      const auto s = sph::interpolate<D>(c.P, kernel, xi, c.all, Interpolation::shepard, accept, rho_of, v_of);
      REQUIRE(m.count > 3);
      const double err_mls = std::abs(double(m.rho) - double(exact(xi))) / double(a);
      const double err_shep = std::abs(double(s.rho) - double(exact(xi))) / double(a);
      INFO("relative error MLS " << err_mls << ", Shepard " << err_shep);
      CHECK(err_mls < tol_mls);  // see tol_mls above
      // Shepard returns the value at the neighbours' weighted centroid, which lies at least
      // depth + 0.2 dx >= 0.45 dx above the ghost (kept rows start at 0.5 dx - 0.3 dx): |b_y|
      // 0.45 dx = 4.5e-3 relative, less at most (|b_x| + |b_z|) 0.5 dx = 2.5e-3 from the
      // centroid's sideways offset. 1.5e-3 is a clear margin, and 1e7 times MLS's tolerance.
      CHECK(err_shep > 1.5e-3);
      CHECK((m.v - s.v).norm() < (real_is_float ? 1e-5 : 1e-13) * s.v.norm());  // as above
    }
  }
}

template <int D>
void check_mls_collinear_fallback() {
  const Real dx = Real(0.01);
  const sph::Kernel<D> kernel(sph::KernelType::cubic_spline, Real(1.33) * dx);
  // Neighbours on one line through (0, 0.004[, -0.003]) along x, jittered along the line only,
  // with varying volumes; the point itself lies off the line.
  sph::ParticleSet<D> P;
  std::vector<Real> volume, f;
  std::vector<std::uint32_t> all;
  Uniform u(7 + D);
  const Vec<D> base = point<D>(0, 0.004, -0.003);
  const Vec<D> b = point<D>(300, -500, 200);
  for (int k = -4; k < 4; ++k) {
    Vec<D> x = base;
    x[0] = Real((k + 0.5 + 0.6 * (u() - 0.5)) * double(dx));
    const Real V = Real((0.6 + 0.8 * u()) * std::pow(double(dx), D));
    const Real value = 1000 + b.dot(x);
    P.add(x, Vec<D>::Zero(), Real(-1), value * V, Kind::fluid);
    volume.push_back(V);
    f.push_back(value);
    all.push_back(static_cast<std::uint32_t>(all.size()));
  }
  auto accept = [](std::uint32_t) { return true; };
  auto rho_of = [&](std::uint32_t j) { return f[j]; };
  auto v_of = [&](std::uint32_t j) { return Vec<D>(Real(3) * P.x[j]); };
  for (const Vec<D>& xi : {point<D>(0.0017, -0.003, 0.002), point<D>(-0.0041, 0.004, -0.003)}) {
    INFO("D = " << D << ", xi = " << xi.transpose());
    const auto m = sph::interpolate<D>(P, kernel, xi, all, Interpolation::mls, accept, rho_of, v_of);
    const auto s = sph::interpolate<D>(P, kernel, xi, all, Interpolation::shepard, accept, rho_of, v_of);
    REQUIRE(s.count >= 3);
    REQUIRE(std::isfinite(double(m.rho)));
    INFO("MLS " << m.rho << ", Shepard " << s.rho);
    // The fallback runs Shepard's own arithmetic: equal up to rounding (1e-12 double, 1e-6 float);
    // a solve of the singular moment matrix would give inf, nan or values far off.
    CHECK(std::abs(double(m.rho) - double(s.rho)) < (real_is_float ? 1e-6 : 1e-12) * double(s.rho));
    CHECK((m.v - s.v).norm() < (real_is_float ? 1e-5 : 1e-13) * (s.v.norm() + 1));  // as above
    // And the result is a weighted mean of the neighbours' values, inside their range.
    const auto [lo, hi] = std::minmax_element(f.begin(), f.end());
    CHECK(m.rho >= *lo);
    CHECK(m.rho <= *hi);
  }
}

TEST_CASE("boundary: Shepard interpolation reproduces constant density and velocity on an irregular set",
          "[boundary][interpolation]") {
  check_shepard_constant<2>();
  check_shepard_constant<3>();
}

TEST_CASE("boundary: MLS interpolation reproduces a linear density field, also at a ghost point in a wall (2D)",
          "[boundary][interpolation]") {
  check_mls_linear<2>();
}

TEST_CASE("boundary: MLS interpolation reproduces a linear density field, also at a ghost point in a wall (3D)",
          "[boundary][interpolation]") {
  check_mls_linear<3>();
}

TEST_CASE("boundary: MLS falls back to Shepard on collinear neighbours", "[boundary][interpolation]") {
  check_mls_collinear_fallback<2>();
  check_mls_collinear_fallback<3>();
}


}  // namespace
