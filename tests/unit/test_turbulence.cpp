// The eddy-viscosity models (sph/turbulence.hpp) on exact fields: on a regular lattice a linear
// shear gives |S| = gamma and nu_t = (C dx)^2 gamma, a solid-body rotation |S| = 0 and nu_t = 0,
// in 2D and 3D; the stress term conserves a free patch's linear momentum; a wall in a linear shear
// per treatment; a laminar start-up Poiseuille flow with the model on against its series
// solution; and the same bits on 1 and 2 threads.
#include <catch2/catch.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>
#include <sph/turbulence.hpp>

#include <omp.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using sph::Mat;
using sph::Real;
using sph::Simulation;
using sph::Vec;

constexpr Real eps = std::numeric_limits<Real>::epsilon();

struct ThreadCountGuard {
  int saved = omp_get_max_threads();
  ~ThreadCountGuard() { omp_set_num_threads(saved); }
};

// Settings for the exact fields: no gravity, velocity Verlet (whose initialize evaluates the
// rates, so the strain rate of the state as laid is there to read), the given model.
template <int D>
sph::Settings<D> field_settings(sph::Turbulence model, bool kgc) {
  sph::Settings<D> s;
  s.dx = Real(0.01);
  s.eos.c0 = 10;
  s.gravity.setZero();
  s.time_scheme = "velocity_verlet";
  s.turbulence = model;
  s.kernel_gradient_correction = kgc;
  return s;
}

// A free block of fluid n dx on a side, lattice at (k + 1/2) dx, velocities v(x); rates evaluated.
template <int D>
std::unique_ptr<Simulation<D>> free_patch(const sph::Settings<D>& s, int n,
                                          const std::function<Vec<D>(const Vec<D>&)>& v) {
  auto sim = std::make_unique<Simulation<D>>(s);
  sph::fill_box<D>(sim->particles(), s, Vec<D>::Zero(), Vec<D>::Constant(Real(n) * s.dx));
  auto& P = sim->particles();
  for (std::size_t i = 0; i < P.size(); ++i) P.v[i] = v(P.x[i]);
  sim->initialize();
  REQUIRE(sim->strain_rate().size() == P.size());
  return sim;
}

// Whether x is farther than the kernel's support from every face of the block [0, n dx]^D.
template <int D>
bool interior(const Simulation<D>& sim, const Vec<D>& x, int n) {
  const Real r = sim.kernel().support_radius();
  for (int d = 0; d < D; ++d)
    if (x[d] < r || x[d] > Real(n) * sim.settings().dx - r) return false;
  return true;
}

Real model_constant(const sph::Settings<2>& s) {
  return s.turbulence == sph::Turbulence::sps ? s.sps_cs : s.turbulence_constant;
}
Real model_constant(const sph::Settings<3>& s) {
  return s.turbulence == sph::Turbulence::sps ? s.sps_cs : s.turbulence_constant;
}

// v = (gamma y, 0, ...): S_xy = S_yx = gamma / 2, the rest 0, |S| = gamma; tau / rho = 2 nu_t S
// - 2/3 C_I dx^2 gamma^2 I (S_kk = 0), nu_t = (C dx)^2 gamma.
template <int D>
void check_shear(sph::Turbulence model, bool kgc, int n) {
  const auto s = field_settings<D>(model, kgc);
  const Real gamma = 3;
  auto sim = free_patch<D>(s, n, [&](const Vec<D>& x) {
    Vec<D> v = Vec<D>::Zero();
    v[0] = gamma * x[1];
    return v;
  });
  const auto& P = sim->particles();
  const Real c = model_constant(s);
  const Real nu_t = (c * s.dx) * (c * s.dx) * gamma;
  const Real ci = model == sph::Turbulence::sps ? s.sps_ci : Real(0);
  const Real isotropic = Real(2) / 3 * ci * s.dx * s.dx * gamma * gamma;
  // With KGC the corrected gradient differentiates a linear field exactly: what is left is the
  // round-off of about 20 (2D) or 80 (3D) terms of size gamma and of inverting M (condition
  // about 1), well under 1000 eps relative. Without it the interior's lattice sum M = m I has m
  // not exactly 1 (the kernel's moment on the lattice): |S| = m gamma, the same m everywhere
  // inside: 1.0145 in 3D for the cubic spline at h = 1.33 dx, closer in 2D; the bound is 2 %.
  const Real tolerance = kgc ? 1000 * eps : Real(0.02);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!interior<D>(*sim, P.x[i], n)) continue;
    ++checked;
    const Mat<D>& S = sim->strain_rate()[i];
    const Real magnitude = sph::strain_magnitude<D>(S);
    CHECK(std::abs(magnitude - gamma) <= tolerance * gamma);
    CHECK(std::abs(sph::eddy_viscosity<D>(s, magnitude) - nu_t) <= 2 * tolerance * nu_t);
    const Mat<D> tau_rho = sim->turbulent_stress()[i] * P.rho[i];  // tau / rho
    Mat<D> expected = Mat<D>::Zero();
    expected(0, 1) = expected(1, 0) = nu_t * gamma;
    expected -= isotropic * Mat<D>::Identity();
    CHECK((tau_rho - expected).norm() <= 3 * tolerance * (nu_t * gamma + isotropic));
  }
  CHECK(checked > 0);
}

// A solid-body rotation v = w x x (2D: w along z): grad v antisymmetric, S = 0, nu_t = 0 and
// tau = 0. Exact with or without KGC (the lattice's M is isotropic inside): only round-off of the
// sums is left, bounded as in the shear by 1000 eps |w|.
template <int D>
void check_rotation(sph::Turbulence model, bool kgc, int n) {
  const auto s = field_settings<D>(model, kgc);
  const Vec<3> w(Real(0.7), Real(-0.4), Real(2.0));
  const Real centre = Real(n) * s.dx / 2;
  auto sim = free_patch<D>(s, n, [&](const Vec<D>& x) {
    Vec<3> r = Vec<3>::Zero();
    for (int d = 0; d < D; ++d) r[d] = x[d] - centre;
    const Vec<3> v3 = D == 2 ? Vec<3>(Vec<3>(0, 0, w.z()).cross(r)) : Vec<3>(w.cross(r));
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = v3[d];
    return v;
  });
  const auto& P = sim->particles();
  const Real c = model_constant(s);
  const Real bound = 1000 * eps * w.norm();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!interior<D>(*sim, P.x[i], n)) continue;
    ++checked;
    const Real magnitude = sph::strain_magnitude<D>(sim->strain_rate()[i]);
    CHECK(magnitude <= bound);
    CHECK(sph::eddy_viscosity<D>(s, magnitude) <= (c * s.dx) * (c * s.dx) * bound);
    CHECK((sim->turbulent_stress()[i] * P.rho[i]).norm() <= 2 * (c * s.dx) * (c * s.dx) * bound * bound);
  }
  CHECK(checked > 0);
}

}  // namespace

TEST_CASE("turbulence: a linear shear gives |S| = gamma and nu_t = (C dx)^2 gamma inside, 2D", "[turbulence]") {
  for (const auto model : {sph::Turbulence::sps, sph::Turbulence::mixing_length}) {
    check_shear<2>(model, true, 16);
    check_shear<2>(model, false, 16);
  }
}

TEST_CASE("turbulence: a linear shear gives |S| = gamma and nu_t = (C dx)^2 gamma inside, 3D", "[turbulence]") {
  for (const auto model : {sph::Turbulence::sps, sph::Turbulence::mixing_length}) {
    check_shear<3>(model, true, 9);
    check_shear<3>(model, false, 9);
  }
}

TEST_CASE("turbulence: a solid-body rotation gives |S| = 0 and nu_t = 0 inside, 2D and 3D", "[turbulence]") {
  for (const bool kgc : {true, false}) {
    check_rotation<2>(sph::Turbulence::sps, kgc, 16);
    check_rotation<2>(sph::Turbulence::mixing_length, kgc, 16);
    check_rotation<3>(sph::Turbulence::sps, kgc, 9);
  }
}

TEST_CASE("turbulence: the stress term conserves a free patch's linear momentum to round-off", "[turbulence]") {
  // No pressure (rho = rho0), no laminar or artificial viscosity, no gravity: the stress term is
  // the only acceleration. Its pair term m_i m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij
  // is antisymmetric in i and j (plain gradient), so the sum of m_i a_i is only the round-off of
  // the pairs' products, about eps times the sum of |m_i a_i|.
  auto check = [](auto dim, bool kgc, int n) {
    constexpr int D = decltype(dim)::value;
    auto s = field_settings<D>(sph::Turbulence::sps, kgc);
    s.viscosity = 0;
    s.alpha = 0;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    auto sim = free_patch<D>(s, n, [&](const Vec<D>&) {
      Vec<D> v;
      for (int d = 0; d < D; ++d) v[d] = Real(u(rng));
      return v;
    });
    const auto& P = sim->particles();
    Vec<D> total = Vec<D>::Zero();
    Real scale = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      total += P.m[i] * sim->acceleration()[i];
      scale += P.m[i] * sim->acceleration()[i].norm();
    }
    CHECK(scale > 0);
    CHECK(total.norm() <= 100 * eps * scale);
  };
  check(std::integral_constant<int, 2>{}, true, 16);
  check(std::integral_constant<int, 2>{}, false, 16);
  check(std::integral_constant<int, 3>{}, true, 8);
}

namespace {

// A channel between walls at y = 0 and y = H (a closed box tank [0, L] x [0, H]), fluid laid over
// [x0, x1] x [0, H] with velocity v(x).
std::unique_ptr<Simulation<2>> channel(const sph::Settings<2>& s, Real L, Real H, Real x0, Real x1,
                                       const std::string& treatment, const sph::TreatmentOptions& options,
                                       const std::function<Vec<2>(const Vec<2>&)>& v) {
  auto sim = std::make_unique<Simulation<2>>(s);
  const Real layers = std::ceil(2 * s.h() / s.dx);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(L, H), layers * s.dx);
  sim->add_boundary("channel", sph::make_boundary_treatment<2>(treatment, options), tank);
  sph::fill_box<2>(sim->particles(), s, Vec<2>(x0, 0), Vec<2>(x1, H), {&tank});
  auto& P = sim->particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == sph::Kind::fluid) P.v[i] = v(P.x[i]);
  sim->initialize();
  return sim;
}

}  // namespace

TEST_CASE("turbulence: the strain rate of a linear shear over a wall, per treatment", "[turbulence]") {
  const Real gamma = 2, H = Real(0.2), L = Real(0.4);
  auto s = field_settings<2>(sph::Turbulence::sps, true);
  // The mean |S| / gamma of the first four fluid rows (y = dx/2 ... 7 dx/2) in the channel's middle
  // third, v = (gamma y, 0) zero on the wall y = 0, with KGC. Rows 2 and up see no wall particle
  // (support 2h = 2.66 dx): exact there, as in the free interior. In rows 0 and 1 what the wall
  // particles carry decides:
  // - ghost_mirror's images carry the mirrored velocity -gamma y, the field's own continuation:
  //   exact in every row;
  // - the no-slip extrapolations (generalized_wall: 2 v_wall - the fluid's Shepard average;
  //   coupled_dynamic's ghosts, interpolated) continue it nearly: row 0 reads 0.96, row 1 1.003;
  // - the wall's own velocity, 0 (dynamic; generalized_wall with free slip): the field is cut flat
  //   inside the wall and row 0 reads 0.72, row 1 0.97;
  // - repulsive_lj's single line of particles on the wall, at 0: row 0 reads 0.51.
  // The bounds are those readings +- 0.02 (row 0) and 0.01 (row 1), so that a change in what a
  // treatment's particles contribute shows; exact means 1000 eps as in the free shear.
  const Real x = 1000 * eps;
  struct Row {
    std::string treatment;
    sph::TreatmentOptions options;
    std::array<Real, 4> low, high;
  };
  const std::array<Real, 4> exact_low{1 - x, 1 - x, 1 - x, 1 - x}, exact_high{1 + x, 1 + x, 1 + x, 1 + x};
  const std::array<Real, 4> extrapolated_low{Real(0.94), Real(0.993), 1 - x, 1 - x},
      extrapolated_high{Real(0.98), Real(1.013), 1 + x, 1 + x};
  const std::array<Real, 4> cut_low{Real(0.70), Real(0.96), 1 - x, 1 - x}, cut_high{Real(0.74), Real(0.98), 1 + x, 1 + x};
  const std::vector<Row> rows = {
      {"ghost_mirror", {}, exact_low, exact_high},
      {"generalized_wall", {}, extrapolated_low, extrapolated_high},
      {"coupled_dynamic", {}, extrapolated_low, extrapolated_high},
      {"dynamic", {}, cut_low, cut_high},
      {"generalized_wall", {{}, {{"slip", "free_slip"}}}, cut_low, cut_high},
      {"repulsive_lj", {}, {Real(0.49), 1 - x, 1 - x, 1 - x}, {Real(0.53), 1 + x, 1 + x, 1 + x}}};
  for (const auto& row : rows) {
    auto sim = channel(s, L, H, 0, L, row.treatment, row.options, [&](const Vec<2>& x) { return Vec<2>(gamma * x.y(), 0); });
    const auto& P = sim->particles();
    for (int k = 0; k < 4; ++k) {
      Real sum = 0;
      int count = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != sph::Kind::fluid || P.x[i].x() < L / 3 || P.x[i].x() > 2 * L / 3) continue;
        if (std::abs(P.x[i].y() - (k + Real(0.5)) * s.dx) > s.dx / 4) continue;
        sum += sph::strain_magnitude<2>(sim->strain_rate()[i]);
        ++count;
      }
      const Real ratio = sum / Real(count) / gamma;
      INFO(row.treatment << (row.options.words.empty() ? "" : " free_slip") << ", row " << k << ": |S| / gamma = " << ratio);
      REQUIRE(count > 10);
      CHECK(ratio >= row.low[static_cast<std::size_t>(k)]);
      CHECK(ratio <= row.high[static_cast<std::size_t>(k)]);
    }
  }
}

namespace {

// Start-up of the plane Poiseuille flow between walls at y = 0 and H from rest under a body force
// g along x: u(y, t) = g y (H - y) / (2 nu) - sum_{n odd} 4 g H^2 / (nu pi^3 n^3) sin(n pi y / H)
// exp(-n^2 pi^2 nu t / H^2).
Real poiseuille(Real y, Real t, Real g, Real nu, Real H) {
  const double pi = 3.14159265358979323846;
  double u = double(g) * y * (H - y) / (2 * double(nu));
  for (int n = 1; n < 200; n += 2)
    u -= 4 * double(g) * H * H / (double(nu) * pi * pi * pi * n * n * n) * std::sin(n * pi * y / H) *
         std::exp(-n * n * pi * pi * double(nu) * t / (double(H) * H));
  return Real(u);
}

struct PoiseuilleCase {
  Real H = Real(0.1), L = Real(0.8), x0 = Real(0.1), x1 = Real(0.7);  // the slab's ends free
  Real g = Real(0.01), nu = Real(1e-3);
  std::string treatment = "generalized_wall";  // no slip
  sph::Settings<2> settings(sph::Turbulence model) const {
    sph::Settings<2> s;
    s.dx = H / 20;
    s.eos.c0 = 1;  // 100 times the flow's largest speed: density changes of 1e-4
    s.gravity = Vec<2>(g, 0);
    s.viscosity = nu * s.eos.rho0;
    s.alpha = 0;  // the laminar term alone, as the series solution has it
    s.turbulence = model;
    return s;
  }
  std::unique_ptr<Simulation<2>> make(const sph::Settings<2>& s) const {
    return channel(s, L, H, x0, x1, treatment, {}, [](const Vec<2>&) { return Vec<2>::Zero(); });
  }
};

// Largest |u_x - u(y, t)| of the fluid in the slab's middle third, relative to u's peak at t.
Real poiseuille_error(const Simulation<2>& sim, const PoiseuilleCase& c) {
  const auto& P = sim.particles();
  const Real t = Real(sim.time());
  const Real peak = poiseuille(c.H / 2, t, c.g, c.nu, c.H);
  const Real third = (c.x1 - c.x0) / 3;
  Real worst = 0;
  std::size_t seen = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != sph::Kind::fluid || P.x[i].x() < c.x0 + third || P.x[i].x() > c.x1 - third) continue;
    worst = std::max(worst, std::abs(P.v[i].x() - poiseuille(P.x[i].y(), t, c.g, c.nu, c.H)) / peak);
    ++seen;
  }
  REQUIRE(seen > 100);
  return worst;
}

}  // namespace

TEST_CASE("turbulence: a laminar start-up Poiseuille flow with the model on follows the series solution",
          "[turbulence]") {
  // H = 0.1 m, 20 particles across, nu = 1e-3 m^2/s, g = 0.01 m/s^2, to t = 1 s = 0.1 H^2 / nu: the
  // profile is half developed, its peak about 0.01 m/s, Re = u H / nu about 1. Adami's no-slip
  // walls (generalized_wall); with the model off the fluid's largest error in the slab's middle
  // third is 0.8 % of the peak (the laminar term's discretisation at H / dx = 20; dynamic walls
  // give 12 %, their no-slip plane sits off the surface). The bound, 2 % of the peak, is that
  // with room for the rows' scatter. The eddy viscosity (Cs dx)^2 |S| is about 1e-7 m^2/s at the
  // walls, 1e-4 of nu: the model must leave the laminar flow as it is, so the velocities with it
  // on may differ from those with it off by 1e-3 of the peak at most (ten times nu_t / nu).
  const PoiseuilleCase c;
  std::vector<std::vector<Vec<2>>> v;
  Real peak = 0;
  for (const auto model : {sph::Turbulence::off, sph::Turbulence::sps, sph::Turbulence::mixing_length}) {
    auto sim = c.make(c.settings(model));
    while (sim->time() < 1.0) {
      sim->step();
      REQUIRE_FALSE(sim->failure().has_value());
    }
    CHECK(poiseuille_error(*sim, c) <= Real(0.02));
    peak = poiseuille(c.H / 2, Real(sim->time()), c.g, c.nu, c.H);
    const auto& P = sim->particles();
    v.emplace_back(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) v.back()[P.id[i]] = P.v[i];
  }
  for (std::size_t m = 1; m < v.size(); ++m) {
    Real largest = 0;
    for (std::size_t k = 0; k < v[0].size(); ++k) largest = std::max(largest, (v[m][k] - v[0][k]).norm());
    CHECK(largest <= Real(1e-3) * peak);
  }
}

TEST_CASE("turbulence: 1 and 2 threads give bit-identical results with the model on", "[turbulence][simulation]") {
  ThreadCountGuard guard;
  const PoiseuilleCase c;
  for (const auto model : {sph::Turbulence::sps, sph::Turbulence::mixing_length}) {
    auto s = c.settings(model);
    s.gravity = Vec<2>(1, -9.81);  // a stronger shear, and pressure
    s.alpha = Real(0.08);
    std::vector<std::vector<Vec<2>>> x(2), v(2);
    for (int threads = 1; threads <= 2; ++threads) {
      omp_set_num_threads(threads);
      auto sim = c.make(s);
      for (int k = 0; k < 40; ++k) {
        sim->step();
        REQUIRE_FALSE(sim->failure().has_value());
      }
      const auto& P = sim->particles();
      auto& xs = x[static_cast<std::size_t>(threads - 1)];
      auto& vs = v[static_cast<std::size_t>(threads - 1)];
      xs.resize(P.size());
      vs.resize(P.size());
      for (std::size_t i = 0; i < P.size(); ++i) {  // by particle id
        xs[P.id[i]] = P.x[i];
        vs[P.id[i]] = P.v[i];
      }
    }
    std::size_t differ = 0;
    for (std::size_t k = 0; k < x[0].size(); ++k) differ += (x[0][k] != x[1][k]) + (v[0][k] != v[1][k]);
    CHECK(differ == 0);
  }
}
