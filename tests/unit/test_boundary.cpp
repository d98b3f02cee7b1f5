// Solid boundary treatments (Liu, Shao & Chang 2012 and the alternatives it compares with):
// - the corrected interpolation of virtual particles (eqs 19-24): Shepard reproduces constants
//   and MLS linear fields on an irregular neighbour set, also for a ghost point inside a wall
//   whose support the wall cuts, and MLS falls back to Shepard on a degenerate (collinear) set;
// - the soft repulsive force of eqs (15)-(18): breakpoints, continuity, monotonicity;
// - a fluid particle shot at a wall does not cross it, for every treatment;
// - the 3D particle layout of the coupled dynamic and generalized wall treatments.
#include <catch2/catch.hpp>

#include <sph/boundary/detail/interpolation.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/geometry.hpp>
#include <sph/kernel.hpp>
#include <sph/particles.hpp>
#include <sph/settings.hpp>
#include <sph/simulation.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using sph::Interpolation;
using sph::Kind;
using sph::Real;
using sph::Vec;

constexpr bool real_is_float = std::is_same_v<Real, float>;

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

// ------------------------------------------------------------------------------------------------
// Repulsive force of the coupled dynamic treatment (eqs 15-18)
// ------------------------------------------------------------------------------------------------

TEST_CASE("boundary: repulsive force functions chi, f and the factor of eqs 15-18", "[boundary][repulsive]") {
  using sph::liu2012::chi;
  using sph::liu2012::f;
  using sph::liu2012::repulsion_factor;
  const Real dd = Real(0.01), h = Real(1.33) * dd, c = 20;
  // One-sided probes delta from a breakpoint: with slopes <= 1/(1.5 dd) (chi) and <= 1 (f) the two
  // sides differ by about 2 delta, far below the 1e-6 asked; a jump would be >= 1e-2. In float,
  // delta is a few ulps and the bound is 1e-5.
  const double delta = real_is_float ? 1e-6 : 1e-9;
  const double cont_tol = real_is_float ? 1e-5 : 1e-6;
  const double exact_tol = real_is_float ? 1e-6 : 1e-14;  // values at breakpoints: rounding only

  SECTION("chi (eq 16)") {
    const Real range = Real(1.5) * dd;
    CHECK(std::abs(double(chi(Real(delta) * dd, dd)) - 1) < cont_tol);  // chi(0+) -> 1
    CHECK(chi(range, dd) == 0);
    CHECK(chi(Real(1.5 + delta) * dd, dd) == 0);
    CHECK(chi(2 * dd, dd) == 0);
    CHECK(chi(10 * dd, dd) == 0);
    CHECK(std::abs(double(chi(Real(0.75) * dd, dd)) - 0.5) < exact_tol);  // linear: half way
    CHECK(std::abs(double(chi(Real(1.5 - delta) * dd, dd))) < cont_tol);  // left limit at 1.5 dd
    Real prev = chi(Real(delta) * dd, dd);
    bool monotone = true;
    for (int k = 1; k <= 1500; ++k) {
      const Real cur = chi(Real(k) * range / 1500, dd);
      if (cur > prev) monotone = false;
      prev = cur;
    }
    CHECK(monotone);
  }

  SECTION("f (eq 18)") {
    const double two3 = 2.0 / 3.0;
    CHECK(std::abs(double(f(Real(two3))) - two3) < exact_tol);
    CHECK(std::abs(double(f(Real(0.5))) - two3) < exact_tol);  // constant branch
    CHECK(std::abs(double(f(Real(0.8))) - 0.64) < exact_tol);  // 2 eta - 1.5 eta^2
    CHECK(std::abs(double(f(1)) - 0.5) < exact_tol);
    CHECK(std::abs(double(f(Real(1.5))) - 0.125) < exact_tol);  // 0.5 (2 - eta)^2
    CHECK(f(2) == 0);
    CHECK(f(Real(2.5)) == 0);
    for (const double bp : {two3, 1.0, 2.0}) {
      INFO("breakpoint eta = " << bp);
      const double left = f(Real(bp - delta)), right = f(Real(bp + delta)), at = f(Real(bp));
      CHECK(std::abs(left - at) < cont_tol);  // see cont_tol above
      CHECK(std::abs(right - at) < cont_tol);
    }
    // Non-increasing on [2/3, 2]; rounding where the slope vanishes (eta -> 2/3+, eta -> 2-) is
    // a few ulps, far below the ~1e-4 that a genuine rise of slope O(1) gives between samples
    // 6.7e-4 apart.
    const double ulps = 4 * std::numeric_limits<Real>::epsilon();
    Real prev = f(Real(two3));
    double worst_rise = 0;
    for (int k = 1; k <= 2000; ++k) {
      const Real cur = f(Real(two3 + (2 - two3) * k / 2000.0));
      worst_rise = std::max(worst_rise, double(cur) - double(prev));
      prev = cur;
    }
    CHECK(worst_rise <= ulps);
  }

  SECTION("factor of eq 15") {
    CHECK(repulsion_factor(0, c, dd, h) == 0);
    CHECK(repulsion_factor(Real(1.5) * dd, c, dd, h) == 0);
    CHECK(repulsion_factor(Real(1.6) * dd, c, dd, h) == 0);
    CHECK(repulsion_factor(3 * dd, c, dd, h) == 0);
    // Samples cover the three branches of f: eta = r / (0.75 h) <= 2/3 for r <= 0.5 h = 0.665 dd,
    // <= 1 up to 0.9975 dd, then the quadratic tail up to the chi cut-off at 1.5 dd.
    for (const double r_dd : {0.05, 0.3, 0.6, 0.7, 0.9, 1.0, 1.2, 1.45, 1.499}) {
      const Real r = Real(r_dd) * dd;
      INFO("r = " << r_dd << " dd");
      const double factor = repulsion_factor(r, c, dd, h);
      const double expected = double(chi(r, dd)) * double(f(r / (Real(0.75) * h)));
      CHECK(factor > 0);  // repulsive: the acceleration factor * x_ij points away from the wall
      // Few operations: relative rounding 1e-13 (double), 1e-5 (float).
      CHECK(std::abs(factor * double(r) * double(r) / (0.01 * double(c) * double(c)) - expected) <
            (real_is_float ? 1e-5 : 1e-13) * expected);
    }
  }

  SECTION("contact variant: eq 15 less its value at the spacing dd") {
    using sph::liu2012::contact_factor;
    CHECK(contact_factor(0, c, dd, h) == 0);
    CHECK(contact_factor(dd, c, dd, h) == 0);
    CHECK(contact_factor(Real(1.2) * dd, c, dd, h) == 0);  // eq 15 alone is > 0 there
    // Continuous at dd: |a| = factor r just below dd is within the slope times delta of 0.
    CHECK(std::abs(double(contact_factor(Real(1 - delta) * dd, c, dd, h)) * (1 - delta) * dd) <
          1e3 * delta * dd * c * c);
    // Positive and |a| = factor r strictly rising towards contact, like 1/r near it.
    double prev = 0;
    bool rising = true;
    for (int k = 999; k >= 1; --k) {
      const Real r = Real(k) * dd / 1000;
      const double a = double(contact_factor(r, c, dd, h)) * double(r);
      if (!(a > prev)) rising = false;
      prev = a;
    }
    CHECK(rising);
    const Real r = Real(0.3) * dd;
    const double expected = 0.01 * c * c *
                            (double(chi(r, dd) * f(r / (Real(0.75) * h))) / double(r) -
                             double(chi(dd, dd) * f(dd / (Real(0.75) * h))) / double(dd));
    CHECK(std::abs(double(contact_factor(r, c, dd, h)) * double(r) - expected) <
          (real_is_float ? 1e-5 : 1e-12) * expected);
  }
}

// ------------------------------------------------------------------------------------------------
// A particle shot at a wall
// ------------------------------------------------------------------------------------------------

/// The simulations below hold one to a few hundred particles: one OpenMP thread (as under ctest).
/// With more threads than free cores every parallel loop waits for a time slice and the shot
/// test took 10-35 s instead of 0.3 s on a shared two-core machine.
struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

struct ShotResult {
  double min_y = std::numeric_limits<double>::max();  // lowest fluid y over every step
  double min_x = std::numeric_limits<double>::max(), max_x = -std::numeric_limits<double>::max();
  double max_y = -std::numeric_limits<double>::max();
  long long steps = 0;
  std::string failure;
};

/// A 2D tank [0, 0.3]^2 with the named treatment, and one fluid particle (or a 3 x 3 clump, spacing
/// dx) centred at (0.15, 5 dx) fired with velocity v, run for 0.05 s; the extreme fluid positions
/// are taken after every step.
ShotResult shoot(const std::string& treatment, const sph::TreatmentOptions& options, const Vec<2>& v,
                 bool clump) {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  sph::Simulation<2> sim(s);
  const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(0.3), Real(0.3)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment, options), tank);
  const Real rho0 = s.eos.rho0;
  const int n = clump ? 1 : 0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      sim.particles().add(Vec<2>(Real(0.15) + a * s.dx, 5 * s.dx + b * s.dx), v, rho0, rho0 * s.dx * s.dx,
                          Kind::fluid);
  sim.initialize();
  ShotResult out;
  auto track = [&] {
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::fluid) continue;
      out.min_y = std::min(out.min_y, double(P.x[i].y()));
      out.max_y = std::max(out.max_y, double(P.x[i].y()));
      out.min_x = std::min(out.min_x, double(P.x[i].x()));
      out.max_x = std::max(out.max_x, double(P.x[i].x()));
    }
  };
  track();
  while (sim.time() < 0.05) {
    sim.step();
    ++out.steps;
    if (sim.failure()) {
      out.failure = *sim.failure();
      break;
    }
    track();
  }
  return out;
}

enum class Shots { single, clump, all };

void check_shot(const std::string& treatment, const sph::TreatmentOptions& options, Shots which = Shots::all) {
  struct Shot {
    const char* name;
    Vec<2> v;
    bool clump;
  };
  for (const Shot& shot : {Shot{"vertical", Vec<2>(0, -3), false}, Shot{"oblique", Vec<2>(2, Real(-2.2)), false},
                           Shot{"vertical 3x3 clump", Vec<2>(0, -3), true}}) {
    if ((which == Shots::single && shot.clump) || (which == Shots::clump && !shot.clump)) continue;
    const ShotResult r = shoot(treatment, options, shot.v, shot.clump);
    INFO(treatment << ", " << shot.name << " shot: min y = " << r.min_y << " m (" << r.min_y / 0.01
                   << " dx), x in [" << r.min_x << ", " << r.max_x << "], max y = " << r.max_y << ", "
                   << r.steps << " steps");
    CHECK(r.failure.empty());  // finite all the way
    CAPTURE(r.failure);
    // The wall surface is y = 0 (the lattice puts fluid at y >= dx/2): a particle at y <= 0 is
    // inside the solid. No tolerance: any crossing is a failure of the treatment.
    if (!(r.min_y > 0))
      FAIL_CHECK("FAIL: treatment " << treatment << " let the fluid through the floor (" << shot.name
                                    << " shot, min y = " << r.min_y << " m)");
    CHECK(r.min_y > 0);
    // Nor through the side walls or the lid (surfaces x = 0, x = 0.3, y = 0.3).
    CHECK(r.min_x > 0);
    CHECK(r.max_x < 0.3);
    CHECK(r.max_y < 0.3);
    // It did reach the wall's range: the particle came below its start (5 dx, clump 4 dx) by more
    // than a spacing, so the treatment was exercised.
    CHECK(r.min_y < (shot.clump ? 3 : 4) * 0.01);
  }
}

TEST_CASE("boundary: a fluid particle shot at 3 m/s does not cross the wall", "[boundary][shot]") {
  const OneThread one_thread;
  SECTION("dynamic") { check_shot("dynamic", {}); }
  SECTION("coupled_dynamic, mls") { check_shot("coupled_dynamic", {{}, {{"interpolation", "mls"}}}); }
  SECTION("coupled_dynamic, shepard") { check_shot("coupled_dynamic", {{}, {{"interpolation", "shepard"}}}); }
  SECTION("coupled_dynamic, contact repulsion, hydrostatic virtual pressure") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "contact"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("coupled_dynamic, approaching repulsion, hydrostatic virtual pressure") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "approaching"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("coupled_dynamic, approaching_contact repulsion, hydrostatic virtual pressure (the water entry's)") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "approaching_contact"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("repulsive_lj, D = 30 m^2/s^2") { check_shot("repulsive_lj", {{{"lj_strength", 30.0}}, {}}); }
  SECTION("generalized_wall") { check_shot("generalized_wall", {}); }
  SECTION("ghost_mirror, no slip") { check_shot("ghost_mirror", {}, Shots::single); }
  SECTION("ghost_mirror, free slip") { check_shot("ghost_mirror", {{}, {{"slip", "free_slip"}}}, Shots::single); }
}

// NOT MET (so [!mayfail]: it runs and reports without failing CI). Mirrored ghosts alone (eq 12)
// hold a single particle at 3 m/s, but a 3 x 3 clump at 3 m/s goes through the floor (min y about
// -3 dx, both slip conditions): the pair force between a particle and its own image vanishes as
// the two meet at the wall (grad W -> 0 as r -> 0), so nothing stops a particle the clump pushes
// past the force's peak. The paper's section 3.3 notes that such ghosts are usually paired with a
// line of repulsive particles; coupled_dynamic is that pairing.
TEST_CASE("boundary: ghost_mirror holds a 3x3 clump shot at 3 m/s", "[boundary][shot][!mayfail]") {
  const OneThread one_thread;
  check_shot("ghost_mirror", {}, Shots::clump);
}

// ------------------------------------------------------------------------------------------------
// 3D layout
// ------------------------------------------------------------------------------------------------

/// Kinds of the particles laid at a given position (exact lattice coordinates within 1e-3 dx).
std::vector<Kind> kinds_at(const sph::ParticleSet<3>& P, const Vec<3>& x, Real dx) {
  std::vector<Kind> out;
  for (std::size_t i = 0; i < P.size(); ++i)
    if ((P.x[i] - x).norm() < Real(1e-3) * dx) out.push_back(P.kind[i]);
  return out;
}

void check_layout_3d(const std::string& treatment) {
  sph::Settings<3> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  const Real dx = s.dx, L = Real(0.05);
  const int layers = static_cast<int>(std::ceil(2 * s.h() / dx - Real(1e-6)));  // ceil(2.66) = 3
  REQUIRE(layers == 3);
  sph::Simulation<3> sim(s);
  const auto tank = sph::box_tank<3>(Vec<3>::Zero(), Vec<3>::Constant(L), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<3>(treatment), tank);
  const auto& P = sim.particles();
  INFO(treatment << ": " << P.size() << " particles");
  REQUIRE(P.size() > 0);
  const bool coupled = treatment == "coupled_dynamic";
  std::size_t inside = 0, too_deep = 0, fluid = 0, wrong_kind = 0, bad_normal = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec<3>& x = P.x[i];
    if (P.kind[i] == Kind::fluid) ++fluid;
    if ((x.array() > 0).all() && (x.array() < L).all()) ++inside;
    // Depth into the shell, computed here independently of the library's signed distance.
    const Vec<3> out = (-x).cwiseMax(x - Vec<3>::Constant(L)).cwiseMax(Real(0));
    const Real depth = out.norm();
    if (depth > layers * dx + Real(1e-6)) ++too_deep;
    // Coupled dynamic: repulsive particles in the first layer (0, dx], ghosts below; generalized
    // wall: ghosts only.
    const Kind expected = coupled && depth <= dx ? Kind::repulsive : Kind::ghost;
    if (P.kind[i] != expected) ++wrong_kind;
    // Normals point out of the solid into the tank: towards the tank's centre.
    if (!(P.normal[i].dot(Vec<3>::Constant(L / 2) - x) > 0) || std::abs(P.normal[i].norm() - 1) > Real(1e-3))
      ++bad_normal;
  }
  CHECK(fluid == 0);
  CHECK(inside == 0);
  CHECK(too_deep == 0);
  CHECK(wrong_kind == 0);
  CHECK(bad_normal == 0);
  // Outside the centre of each of the six faces, one particle at each depth dx/2, 3dx/2, 5dx/2
  // (the support, ceil(2h/dx) = 3 layers) and none at 7dx/2; the first of kind repulsive for the
  // coupled treatment.
  const Real mid = Real(0.025);
  for (int axis = 0; axis < 3; ++axis)
    for (const bool far_side : {false, true}) {
      INFO("face " << (far_side ? "+" : "-") << "xyz"[axis]);
      for (int layer = 0; layer <= layers; ++layer) {
        Vec<3> x = Vec<3>::Constant(mid);
        const Real d = (layer + Real(0.5)) * dx;
        x[axis] = far_side ? L + d : -d;
        INFO("layer " << layer << " at " << x.transpose());
        const auto k = kinds_at(P, x, dx);
        if (layer == layers) {
          CHECK(k.empty());
        } else {
          REQUIRE(k.size() == 1);
          CHECK(k[0] == (coupled && layer == 0 ? Kind::repulsive : Kind::ghost));
        }
      }
    }
  if (coupled) {
    // The repulsive layer is the whole shell of lattice points dx/2 outside the tank: 7^3 - 5^3.
    CHECK(P.count(Kind::repulsive) == 7 * 7 * 7 - 5 * 5 * 5);
  }

  // A smoke run: a 3 x 3 x 3 block of still fluid resting on the floor stays finite and inside.
  sph::fill_box<3>(sim.particles(), s, Vec<3>(Real(0.01), Real(0.01), 0), Vec<3>(Real(0.04), Real(0.04), Real(0.03)),
                   {&tank});
  REQUIRE(sim.particles().count(Kind::fluid) == 27);
  sph::set_hydrostatic<3>(sim.particles(), s, Real(0.03));
  sim.initialize();
  for (int k = 0; k < 20 && !sim.failure(); ++k) sim.step();
  CHECK_FALSE(sim.failure());
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().kind[i] == Kind::fluid) {
      const Vec<3>& x = sim.particles().x[i];
      CHECK(((x.array() > 0).all() && (x.array() < L).all()));
    }
}

TEST_CASE("boundary: 3D layout of coupled_dynamic and generalized_wall in a box tank", "[boundary][layout]") {
  const OneThread one_thread;
  SECTION("coupled_dynamic") { check_layout_3d("coupled_dynamic"); }
  SECTION("generalized_wall") { check_layout_3d("generalized_wall"); }
}

}  // namespace

TEST_CASE("coupled_dynamic with hydrostatic virtual pressure carries still water's pressure into the wall",
          "[boundary]") {
  // Still water at hydrostatic rest: every fluid neighbour's pressure carried hydrostatically to
  // a virtual particle, p_f + rho_f g (y_f - y_v), is rho0 g (H - y_v) up to
  // (rho_f - rho0) g |y_f - y_v| <= (rho0 g H / c0^2) g 2h: 3.9 Pa here.
  sph::Settings<2> s;
  s.dx = sph::Real(0.02);
  s.eos.c0 = 20;
  s.adaptive_dt = false;
  s.dt = 1e-6;
  sph::Simulation<2> sim(s);
  const sph::Real H = 0.3;
  const auto tank = sph::box_tank<2>(sph::Vec<2>::Zero(), sph::Vec<2>(0.4, 0.4), 3 * s.h());
  sph::TreatmentOptions o;
  o.words["virtual_pressure"] = "hydrostatic";
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("coupled_dynamic", o), tank);
  sph::fill_box<2>(sim.particles(), s, sph::Vec<2>::Zero(), sph::Vec<2>(0.4, H), {&tank});
  sph::set_hydrostatic<2>(sim.particles(), s, H);
  sim.initialize();
  sim.step();
  const auto& P = sim.particles();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == sph::Kind::fluid) continue;
    // Below the water, beside the side walls or under the floor, away from the surface's kernel.
    if (P.x[i].y() > H - 3 * s.h() || P.x[i].y() < -2 * s.h()) continue;
    if (P.x[i].y() > 0 && P.x[i].x() > 0 && P.x[i].x() < 0.4) continue;
    bool has_fluid = false;
    for (std::uint32_t j : sim.neighbours().neighbours(i))
      if (P.kind[j] == sph::Kind::fluid && (P.x[i] - P.x[j]).norm() < 2 * s.h()) has_fluid = true;
    if (!has_fluid) continue;
    const double expected = 1000 * 9.81 * (H - P.x[i].y());
    const double bound = (1000 * 9.81 * H / (20.0 * 20.0)) * 9.81 * 2 * s.h();
    CHECK(std::abs(P.p[i] - expected) < bound);
    ++checked;
  }
  CHECK(checked > 20);
}

// ------------------------------------------------------------------------------------------------
// ghost_mirror (eq 12)
// ------------------------------------------------------------------------------------------------

TEST_CASE("ghost_mirror: every fluid particle near a wall has its mirror image with eq (12)'s fields",
          "[boundary][ghost_mirror]") {
  for (const bool no_slip : {true, false}) {
    CAPTURE(no_slip);
    sph::Settings<2> s;
    s.dx = Real(0.01);
    sph::Simulation<2> sim(s);
    const Real L = Real(0.2);
    const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(L, L), 3 * s.h());
    sph::TreatmentOptions o;
    o.words["slip"] = no_slip ? "no_slip" : "free_slip";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("ghost_mirror", o), tank);
    // Three particles: near the floor only, near the floor-left corner, and far from every wall.
    const Real rho0 = s.eos.rho0, m = rho0 * s.dx * s.dx;
    const Vec<2> floor_x(Real(0.1), Real(0.007)), corner_x(Real(0.004), Real(0.009)), far_x(Real(0.1), Real(0.1));
    const Vec<2> v(Real(0.3), Real(-0.4));
    sim.particles().add(floor_x, v, rho0 * Real(1.002), m, Kind::fluid);
    sim.particles().add(corner_x, v, rho0 * Real(1.001), m, Kind::fluid);
    sim.particles().add(far_x, v, rho0, m, Kind::fluid);
    sim.initialize();
    const auto& P = sim.particles();
    struct Expect {
      Vec<2> x, v;
      Real rho;   // of the fluid particle mirrored
      Vec<2> xi;  // its position
    };
    auto mirror_y = [](Vec<2> a) { return Vec<2>(a.x(), -a.y()); };
    auto mirror_x = [](Vec<2> a) { return Vec<2>(-a.x(), a.y()); };
    const Vec<2> v_floor = no_slip ? Vec<2>(-v) : mirror_y(v);
    const Vec<2> v_side = no_slip ? Vec<2>(-v) : mirror_x(v);
    const std::vector<Expect> expected = {
        {mirror_y(floor_x), v_floor, rho0 * Real(1.002), floor_x},
        {mirror_y(corner_x), v_floor, rho0 * Real(1.001), corner_x},
        {mirror_x(corner_x), v_side, rho0 * Real(1.001), corner_x},
        {-corner_x, -v, rho0 * Real(1.001), corner_x},  // through the corner, both components reversed
    };
    std::size_t active = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::ghost && P.m[i] > 0) ++active;
    CHECK(active == expected.size());  // the far particle has none
    for (const auto& e : expected) {
      bool found = false;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::ghost || P.m[i] == 0 || (P.x[i] - e.x).norm() > 1e-12) continue;
        found = true;
        CHECK((P.v[i] - e.v).norm() < 1e-12);
        // p_g = p_i + rho_i g . (x_g - x_i): the hydrostatic step across the mirror (2 rho g d
        // under the floor, none across the side wall), and rho_g from the equation of state.
        const Real pg = s.eos.pressure(e.rho) + e.rho * s.gravity.dot(e.x - e.xi);
        CHECK(P.p[i] == Approx(pg).epsilon(1e-12));
        CHECK(P.rho[i] == Approx(s.eos.density(pg)).epsilon(1e-12));
        CHECK(P.m[i] == m);
      }
      CAPTURE(e.x.transpose());
      CHECK(found);
    }
  }
}

TEST_CASE("ghost_mirror: a clear error in 3D and for a solid without outlines", "[boundary][ghost_mirror]") {
  sph::Settings<3> s3;
  sph::ParticleSet<3> P3;
  const auto tank3 = sph::box_tank<3>(Vec<3>::Zero(), Vec<3>::Constant(Real(0.1)), Real(0.03));
  CHECK_THROWS_WITH(sph::make_boundary_treatment<3>("ghost_mirror")->lay_particles(tank3, s3, 0, P3),
                    Catch::Contains("ghost_mirror") && Catch::Contains("3D"));
  sph::Settings<2> s2;
  sph::ParticleSet<2> P2;
  sph::SolidGeometry<2> bare;
  bare.signed_distance = [](const Vec<2>& x) { return -x.y(); };
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("ghost_mirror")->lay_particles(bare, s2, 0, P2),
                    Catch::Contains("outlines"));
}

TEST_CASE("wall pressure from the fluid's momentum balance uses g minus the wall's acceleration",
          "[boundary]") {
  // The tank is a rigid body: at rest its virtual particles carry the fluid's pressure with g
  // (hydrostatic), in free fall with g - a = 0 (the bare Shepard mean of the fluid's pressure).
  // generalized_wall (Adami et al. 2012, eq 27) and coupled_dynamic with virtual_pressure =
  // hydrostatic.
  for (const std::string treatment : {"generalized_wall", "coupled_dynamic"}) {
    for (const bool falling : {false, true}) {
      CAPTURE(treatment, falling);
      sph::Settings<2> s;
      s.dx = Real(0.02);
      s.eos.c0 = 20;
      sph::Simulation<2> sim(s);
      const Real H = Real(0.3);
      const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.4)), 3 * s.h());
      sph::TreatmentOptions o;
      o.words["virtual_pressure"] = "hydrostatic";
      sph::RigidPose<2> pose;
      pose.centre = Vec<2>(Real(0.2), Real(0.2));
      if (falling) pose.acceleration = s.gravity;
      const auto body = sim.add_body("tank", sph::make_boundary_treatment<2>(treatment, o), tank, pose);
      sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.4), H), {&tank});
      sph::set_hydrostatic<2>(sim.particles(), s, H);
      sim.initialize();
      REQUIRE(sim.boundaries()[std::size_t(body)].pose.acceleration == pose.acceleration);
      const auto& P = sim.particles();
      const sph::Kernel<2> W(s.kernel, s.h());
      std::size_t checked = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::ghost) continue;
        double sw = 0, sp = 0;
        for (std::uint32_t j : sim.neighbours().neighbours(i)) {
          if (P.kind[j] != Kind::fluid) continue;
          const Vec<2> xvf = P.x[i] - P.x[j];
          const double w = W.W(xvf.norm());
          sw += w;
          sp += w * (P.p[j] + (falling ? 0.0 : double(P.rho[j] * s.gravity.dot(xvf))));
        }
        if (sw <= 0) continue;
        const double expected = std::max(sp / sw, 0.0);
        CHECK(P.p[i] == Approx(expected).margin(1e-6 * 1000 * 9.81 * H));
        ++checked;
      }
      CHECK(checked > 20);
    }
  }
}

TEST_CASE("boundary: an unknown treatment option value is an error naming the value and the choices", "[boundary]") {
  using Catch::Matchers::Contains;
  const sph::TreatmentOptions bad_repulsion{{}, {{"repulsion", "sometimes"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_repulsion),
                    Contains("sometimes") && Contains("always, approaching, contact, approaching_contact"));
  const sph::TreatmentOptions bad_slip{{}, {{"slip", "partial"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_slip), Contains("partial"));
  // Before, any word but "hydrostatic" was silently read as the interpolated virtual pressure.
  const sph::TreatmentOptions bad_pressure{{}, {{"virtual_pressure", "hydrostatc"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_pressure),
                    Contains("hydrostatc") && Contains("interpolated, hydrostatic"));
  for (const std::string ok : {"interpolated", "hydrostatic"})
    CHECK_NOTHROW(sph::make_boundary_treatment<2>("coupled_dynamic", {{}, {{"virtual_pressure", ok}}}));
  for (const std::string ok : {"always", "approaching", "contact", "approaching_contact"})
    CHECK_NOTHROW(sph::make_boundary_treatment<2>("coupled_dynamic", {{}, {{"repulsion", ok}}}));
}

TEST_CASE("boundary: every treatment checks each option it declares and takes its default", "[boundary]") {
  // Generated from the declarations (sph::boundary_treatment_options()), so a treatment added
  // with its options is covered without a line here.
  using Catch::Matchers::Contains;
  REQUIRE_FALSE(sph::boundary_treatment_options().empty());
  for (const auto& o : sph::boundary_treatment_options()) {
    REQUIRE_FALSE(o.treatments.empty());
    for (const auto& t : o.treatments) {
      CAPTURE(t, o.key);
      sph::TreatmentOptions bad, good, nan;
      if (o.is_word()) {
        bad.words[o.key] = "no_such_choice";
        good.words[o.key] = o.default_word;
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, bad),
                          Contains(t) && Contains(o.key) && Contains("no_such_choice") && Contains(o.choices.front()));
      } else {
        bad.numbers[o.key] = o.max + 1 + std::abs(o.max);
        nan.numbers[o.key] = std::numeric_limits<double>::quiet_NaN();
        good.numbers[o.key] = o.default_number;
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, bad), Contains(t) && Contains(o.key) && Contains("outside"));
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, nan), Contains(o.key) && Contains("outside"));
      }
      CHECK_NOTHROW(sph::make_boundary_treatment<2>(t, good));
      CHECK_NOTHROW(sph::make_boundary_treatment<3>(t, good));
    }
  }
}

namespace {

/// Between the two stages of a step: scales the fluid's densities (as a fast compression would)
/// without touching their pressures, and keeps the midpoint state the second stage will read.
struct CompressAtMidpoint final : sph::BodyDriver<2> {
  Real factor = Real(1.02);
  std::vector<Vec<2>> x;
  std::vector<Real> rho;
  void advance(sph::Simulation<2>& sim, double, double, bool final) override {
    if (final) return;
    auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::fluid) P.rho[i] *= factor;
    x = P.x;
    rho = P.rho;
  }
};

}  // namespace

TEST_CASE("generalized_wall: the second stage's wall pressure is eq 27 of the midpoint fluid state",
          "[boundary][generalized_wall]") {
  // Adami et al. 2012, eq (27): p_w = (sum_f p_f W_wf + g . sum_f rho_f x_wf W_wf) / sum_f W_wf, all
  // at one time level. The second stage evaluates it at t^n + dt/2, so p_f must be EOS(rho_f) of
  // the midpoint densities, not the pressures left from t^n (the wall would then be first order
  // in time and lag an impact by half a step). The driver compresses the fluid by 2% between the
  // stages, which makes the two readings differ by about 0.02 rho0 c0^2 / gamma.
  sph::Settings<2> s;
  s.dx = Real(0.02);
  s.eos.c0 = 20;
  s.adaptive_dt = false;
  s.dt = 1e-5;
  sph::Simulation<2> sim(s);
  const Real H = Real(0.2);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.3), Real(0.3)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("generalized_wall"), tank);
  sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.3), H));
  sph::set_hydrostatic<2>(sim.particles(), s, H);
  auto driver = std::make_shared<CompressAtMidpoint>();
  sim.add_driver(driver);
  sim.initialize();
  sim.step();
  const auto& P = sim.particles();
  REQUIRE(driver->x.size() == P.size());  // no reordering inside a step
  const sph::Kernel<2> W(s.kernel, s.h());
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t w = 0; w < P.size(); ++w) {
    if (P.kind[w] != Kind::ghost) continue;
    double sw = 0, sp = 0;
    for (std::size_t f = 0; f < P.size(); ++f) {
      if (P.kind[f] != Kind::fluid) continue;
      const Vec<2> xwf = driver->x[w] - driver->x[f];
      const double wk = W.W(xwf.norm());
      if (wk <= 0) continue;
      sw += wk;
      sp += wk * (double(s.eos.pressure(driver->rho[f])) + double(driver->rho[f] * s.gravity.dot(xwf)));
    }
    if (sw <= 0) continue;
    const double expected = std::max(sp / sw, 0.0);
    worst = std::max(worst, std::abs(double(P.p[w]) - expected));
    ++checked;
  }
  CHECK(checked > 20);
  // Round-off of sums of ~20 terms of a few kPa; the stale reading is off by ~8 kPa.
  CHECK(worst < (real_is_float ? 1.0 : 1e-6));
}

TEST_CASE("dynamic with wall_diffusion: a compressed floor relaxes toward the water above it",
          "[boundary][dynamic]") {
  // The floor's top layer of dynamic particles starts 2% compressed (as a passed surge leaves it)
  // under still water. With the fluid's density diffusion also on them (Fourtakas, hydrostatic part
  // removed) their density falls back toward the value carried hydrostatically from the fluid
  // faster than by continuity alone.
  auto floor_excess = [](bool diffused) {
    sph::Settings<2> s;
    s.dx = Real(0.02);
    s.eos.c0 = 20;
    s.diffusion = sph::DensityDiffusion::fourtakas;
    sph::Simulation<2> sim(s);
    const Real H = Real(0.2);
    const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.3)), 3 * s.h());
    sph::TreatmentOptions o;
    o.words["wall_diffusion"] = diffused ? "on" : "off";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("dynamic", o), tank);
    sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.4), H));
    sph::set_hydrostatic<2>(sim.particles(), s, H);
    sim.initialize();
    auto& P = sim.particles();
    std::vector<Real> start(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::dynamic && P.x[i].y() < 0 && P.x[i].y() > -s.dx && P.x[i].x() > 0 &&
          P.x[i].x() < Real(0.4)) {  // the floor's top layer, the one the fluid touches
        start[P.id[i]] = P.rho[i];
        P.rho[i] *= Real(1.02);
      }
    for (int k = 0; k < 400; ++k) sim.step();
    REQUIRE_FALSE(sim.failure().has_value());
    double excess = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (start[P.id[i]] > 0) {
        excess += (P.rho[i] - start[P.id[i]]) / start[P.id[i]];
        ++n;
      }
    return excess / n;
  };
  const double off = floor_excess(false), on = floor_excess(true);
  INFO("floor density excess after 400 steps (0.1 s): continuity alone " << off << ", with wall_diffusion " << on);
  // Measured: 0.35% of the 2% left by continuity alone (the over-pressure pushes the water up, and
  // the divergence brings part of it back), 0.12% with wall_diffusion. Where the surge has pushed
  // the water off the floor there is no such divergence: the dam break's floor kept 10-20 times
  // the column above without the option and 1-5 times with it (docs/boundary_treatments.md).
  CHECK(off > 0.002);     // part of the compression stays
  CHECK(on < 0.5 * off);  // the diffusion takes away more than half of what stays
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("dynamic", {{}, {{"wall_diffusion", "maybe"}}}),
                    Catch::Contains("maybe") && Catch::Contains("off, on"));
}

TEST_CASE("generalized_wall with contact: a fluid particle closer than dx to a dummy particle is pushed out, one at rest is not",
          "[boundary][generalized_wall]") {
  // A lone particle at rho0 (p = 0) and no gravity feels no pressure from Adami's walls wherever
  // it is: that is how fluid crept into the floor at dx = 0.005 m. With contact = on the dummy
  // particle below it pushes it back (liu2012::contact_factor) once it is closer than dx; at the
  // rest position (one spacing above the dummy particle, i.e. dx/2 above the floor) nothing changes.
  auto vertical_acceleration = [](bool contact, Real height_dx) {
    sph::Settings<2> s;
    s.dx = Real(0.01);
    s.gravity = Vec<2>::Zero();
    s.kernel_gradient_correction = false;
    sph::Simulation<2> sim(s);
    const Real layers = std::ceil(2 * s.h() / s.dx);
    const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.3), Real(0.2)), layers * s.dx);
    sph::TreatmentOptions o;
    o.words["wall_contact"] = contact ? "on" : "off";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("generalized_wall", o), tank);
    // Directly above the dummy particle nearest to (0.15, -dx/2), the first layer under the floor.
    auto& P = sim.particles();
    Vec<2> below(Real(0.15), -s.dx / 2);
    Real best = std::numeric_limits<Real>::max();
    Vec<2> site = below;
    for (std::size_t i = 0; i < P.size(); ++i)
      if ((P.x[i] - below).norm() < best) best = (P.x[i] - below).norm(), site = P.x[i];
    REQUIRE(best < s.dx);
    P.add(Vec<2>(site.x(), site.y() + s.dx / 2 + height_dx * s.dx), Vec<2>::Zero(), s.eos.rho0,
          s.eos.rho0 * s.particle_volume(), Kind::fluid);
    sim.initialize();
    sim.step();
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().kind[i] == Kind::fluid) return sim.acceleration()[i];
    return Vec<2>(Vec<2>::Zero());
  };
  // 0.2 dx above the floor: 0.7 dx from the dummy particle below.
  const Vec<2> off = vertical_acceleration(false, Real(0.2)), on = vertical_acceleration(true, Real(0.2));
  INFO("contact off: " << off.transpose() << ", on: " << on.transpose() << " m/s^2");
  CHECK(off.norm() < 1e-9);
  // contact_factor at r = 0.7 dx times r: of order 0.01 c0^2 / dx = 160 m/s^2.
  CHECK(on.y() > 10);
  CHECK(std::abs(on.x()) < 1e-6 * on.y());
  // Just above the rest position: 0.52 dx above the floor, 1.02 dx from the dummy particle, the same as off.
  CHECK(vertical_acceleration(true, Real(0.52)) == vertical_acceleration(false, Real(0.52)));
}
