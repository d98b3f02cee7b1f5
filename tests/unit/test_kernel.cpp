// Smoothing kernels: normalisation, support, the gradient factor F = (dW/dr)/r against finite
// differences, lattice moments, and the kernel names.
#include <catch2/catch.hpp>

#include <sph/kernel.hpp>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace {

using sph::Kernel;
using sph::KernelType;
using sph::Real;

constexpr bool real_is_float = std::is_same_v<Real, float>;
constexpr std::array<KernelType, 2> all_kernels{KernelType::cubic_spline, KernelType::wendland_c2};

std::string label(KernelType t, int dim) {
  return std::string(sph::kernel_name(t)) + " " + std::to_string(dim) + "D";
}

// 5-point Gauss-Legendre on [a, b]: exact for polynomials of degree <= 9.
template <class Fn>
double gauss5(Fn f, double a, double b) {
  static constexpr std::array<double, 5> x{0.0, 0.5384693101056831, -0.5384693101056831,
                                           0.9061798459386640, -0.9061798459386640};
  static constexpr std::array<double, 5> w{0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                           0.2369268850561891, 0.2369268850561891};
  const double c = 0.5 * (a + b), s = 0.5 * (b - a);
  double sum = 0;
  for (int k = 0; k < 5; ++k) sum += w[k] * f(c + s * x[k]);
  return s * sum;
}

// Integral of W over the plane/space by radial quadrature. Both kernels are polynomials in r of
// degree <= 5 on [0, h] and [h, 2h]; times r^(D-1) the degree is <= 7, so Gauss-5 is exact.
template <int D>
double radial_integral(const Kernel<D>& k) {
  const double h = k.h();
  auto f = [&](double r) {
    const double shell = D == 2 ? 2 * std::numbers::pi * r : 4 * std::numbers::pi * r * r;
    return double(k.W(Real(r))) * shell;
  };
  return gauss5(f, 0, h) + gauss5(f, h, 2 * h);
}

// Integral of W as a Riemann sum over a lattice of spacing h/20 centred on the kernel.
template <int D>
double lattice_integral(const Kernel<D>& k) {
  const double h = k.h(), dx = h / 20;
  const int n = 41;  // |index| <= 41 covers |x| <= 2.05 h > 2h
  double sum = 0;
  if constexpr (D == 2) {
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b) sum += double(k.W(Real(dx * std::hypot(double(a), double(b)))));
    return sum * dx * dx;
  } else {
    for (int a = -n; a <= n; ++a)
      for (int b = -n; b <= n; ++b)
        for (int c = -n; c <= n; ++c)
          sum += double(k.W(Real(dx * std::sqrt(double(a * a + b * b + c * c)))));
    return sum * dx * dx * dx;
  }
}

template <int D>
void check_normalisation(KernelType t) {
  INFO(label(t, D));
  for (const double h : {0.013, 1.0, 2.5}) {
    INFO("h = " << h);
    const Kernel<D> k(t, Real(h));
    // Gauss quadrature is exact for these piecewise polynomials: only rounding remains.
    CHECK(std::abs(radial_integral(k) - 1) < (real_is_float ? 1e-5 : 1e-12));
    // The lattice sum of a C^2 compactly supported function at spacing h/20 is accurate to
    // about 1e-8 (measured); 1e-6 leaves room and is still far below a wrong constant.
    CHECK(std::abs(lattice_integral(k) - 1) < (real_is_float ? 1e-5 : 1e-6));
  }
}

template <int D>
void check_support(KernelType t) {
  INFO(label(t, D));
  const Real h = Real(0.7);
  const Kernel<D> k(t, h);
  CHECK(k.support_radius() == 2 * h);
  CHECK(k.h() == h);
  CHECK(k.type() == t);
  CHECK(k.W(0) > 0);
  for (int s = 0; s <= 4000; ++s) {
    const Real r = Real(s) * Real(3) * h / 4000;  // [0, 3h]
    const Real W = k.W(r);
    INFO("r/h = " << r / h);
    REQUIRE(W >= 0);
    if (r >= 2 * h) {
      REQUIRE(W == 0);
      REQUIRE(k.F(r) == 0);
    } else {
      REQUIRE(W > 0);
      REQUIRE(k.F(r) < 0);  // W strictly decreasing on (0, 2h)
    }
  }
  CHECK(k.W(2 * h) == 0);
  CHECK(k.W(Real(1e6) * h) == 0);
  // F is finite at r = 0 (both kernels), dW(0) = 0.
  CHECK(std::isfinite(k.F(0)));
  CHECK(k.dW(0) == 0);
}

template <int D>
void check_gradient_factor(KernelType t) {
  INFO(label(t, D));
  const double h = 0.37;
  const Kernel<D> k(t, Real(h));
  // Central difference step: truncation ~ e^2 W'''/6, rounding ~ eps W / e; e = 1e-5 h makes both
  // < 1e-8 relative in double for r in [0.01 h, 1.99 h]. In float (eps 6e-8) e = 2e-3 h keeps both
  // near 1e-3 relative at the ends of the range, where W' -> 0.
  const double e = real_is_float ? 2e-3 * h : 1e-5 * h;
  const double tol = real_is_float ? 2e-2 : 1e-5;
  // In float stop at 1.9 h: W' ~ (2h - r)^3 for Wendland, so the relative truncation error of the
  // coarser float step grows as (e / (2h - r))^2 near 2h.
  const double r_end = real_is_float ? 1.9 * h : 1.99 * h;
  for (int s = 1; s < 2000; ++s) {
    const double r = 0.01 * h + (r_end - 0.01 * h) * double(s) / 2000.0;
    if (std::abs(r - h) < 2 * e) continue;  // piecewise join of the cubic spline: skip the kink in W'''
    const double fd = (double(k.W(Real(r + e))) - double(k.W(Real(r - e)))) / (2 * e);
    const double analytic = double(k.F(Real(r))) * r;
    INFO("r/h = " << r / h << " F r = " << analytic << " fd = " << fd);
    REQUIRE(std::abs(analytic - fd) <= tol * std::abs(fd));
    REQUIRE(double(k.dW(Real(r))) == Approx(analytic).epsilon(1e-6));  // same expression, rounding only
  }
}

// Lattice sums over a full regular lattice of spacing dx around a point xi:
//   g = sum_j V_j grad_i W_ij,  M = sum_j V_j (x_j - x_i) (x) grad_i W_ij = -sum_j V_j F x_ij x_ij^T.
template <int D>
void lattice_moments(const Kernel<D>& k, double dx, const Eigen::Matrix<double, D, 1>& xi,
                     Eigen::Matrix<double, D, 1>& g, Eigen::Matrix<double, D, D>& M, double& w) {
  g.setZero();
  M.setZero();
  w = 0;
  const int n = int(std::ceil(2 * k.h() / dx)) + 2;
  const double V = std::pow(dx, D);
  auto visit = [&](const Eigen::Matrix<double, D, 1>& xj) {
    const Eigen::Matrix<double, D, 1> xij = xi - xj;
    const double F = double(k.F(Real(xij.norm())));
    g += V * F * xij;                                  // grad_i W_ij = F x_ij
    M += V * (xj - xi) * (F * xij).transpose();        // (x_j - x_i) (x) grad_i W_ij
    w += V * double(k.W(Real(xij.norm())));
  };
  Eigen::Matrix<double, D, 1> xj;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b) {
      if constexpr (D == 2) {
        xj << a * dx, b * dx;
        visit(xj);
      } else {
        for (int c = -n; c <= n; ++c) {
          xj << a * dx, b * dx, c * dx;
          visit(xj);
        }
      }
    }
}

template <int D>
void check_lattice_moments(KernelType t) {
  INFO(label(t, D));
  using V = Eigen::Matrix<double, D, 1>;
  using M = Eigen::Matrix<double, D, D>;
  const double dx = 0.02;
  const M I = M::Identity();
  V off;
  if constexpr (D == 2)
    off << 0.31, 0.17;
  else
    off << 0.31, 0.17, 0.43;
  for (const double hdx : {1.33, 2.0}) {
    const Kernel<D> k(t, Real(hdx * dx));
    INFO("h/dx = " << hdx);
    V g;
    M m;
    double w;
    // At a lattice point the lattice is symmetric about xi: g cancels pairwise to rounding.
    lattice_moments<D>(k, dx, V::Zero(), g, m, w);
    CHECK(g.norm() * k.h() < (real_is_float ? 1e-5 : 1e-12));
    // M is symmetric (F x_ij x_ij^T), and approximates +I (note the sign: F < 0).
    CHECK((m - m.transpose()).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(m.trace() > 0);
    // The lattice moment differs from the continuous +I by a discretisation error that depends on
    // h/dx only: measured max |M - I| = 2.1e-2 (Wendland 2D) at h = 1.33 dx and < 1e-3 at h = 2 dx,
    // at the lattice point and off it. A kernel with the wrong constant or sign misses by O(1).
    const double tol = hdx < 1.5 ? 3e-2 : 2e-3;
    CHECK((m - I).cwiseAbs().maxCoeff() < tol);
    // Partition of unity sum V_j W_ij ~ 1, the same kind of discretisation error: measured
    // |w - 1| <= 9.0e-3 (Wendland, at a lattice point) at h = 1.33 dx and <= 1.3e-3 at h = 2 dx.
    const double tol_w = hdx < 1.5 ? 1.5e-2 : 2.5e-3;
    CHECK(std::abs(w - 1) < tol_w);
    lattice_moments<D>(k, dx, off * dx, g, m, w);
    CHECK((m - I).cwiseAbs().maxCoeff() < tol);
    CHECK(std::abs(w - 1) < tol_w);
  }
}

}  // namespace

TEST_CASE("kernel: W integrates to one over the plane and space", "[kernel]") {
  for (const auto t : all_kernels) {
    check_normalisation<2>(t);
    check_normalisation<3>(t);
  }
}

TEST_CASE("kernel: W is non-negative, positive inside 2h and zero from 2h on", "[kernel]") {
  for (const auto t : all_kernels) {
    check_support<2>(t);
    check_support<3>(t);
  }
}

TEST_CASE("kernel: F(r) r equals the central difference of W", "[kernel]") {
  for (const auto t : all_kernels) {
    check_gradient_factor<2>(t);
    check_gradient_factor<3>(t);
  }
}

TEST_CASE("kernel: lattice sums of grad W vanish and the second moment approximates +I", "[kernel]") {
  for (const auto t : all_kernels) {
    check_lattice_moments<2>(t);
    check_lattice_moments<3>(t);
  }
}

TEST_CASE("kernel: kernel_name and parse_kernel round trip, unknown names throw", "[kernel]") {
  for (const auto t : all_kernels) CHECK(sph::parse_kernel(sph::kernel_name(t)) == t);
  CHECK(sph::kernel_name(KernelType::cubic_spline) == "cubic_spline");
  CHECK(sph::kernel_name(KernelType::wendland_c2) == "wendland_c2");
  CHECK_THROWS_AS(sph::parse_kernel("bogus"), std::invalid_argument);
  CHECK_THROWS_AS(sph::parse_kernel(""), std::invalid_argument);
  CHECK_THROWS_AS(sph::parse_kernel("Cubic_Spline"), std::invalid_argument);
}
