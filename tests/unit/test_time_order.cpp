// The order of accuracy in time of every time scheme, measured on a smooth problem: a free
// patch of inviscid fluid set in solid-body rotation (no walls, no gravity), whose pressure field
// and shape then evolve smoothly. Each scheme is run to the same time with a fixed dt halved three
// times; the error is taken against a run of the same scheme at dt / 32 (the spatial
// discretisation is the same in every run, so only the time error differs). A second-order
// scheme's error falls by 4 at each halving.
#include <catch2/catch.hpp>

#include <sph/geometry.hpp>
#include <sph/simulation.hpp>
#include <sph/time_scheme.hpp>

#include <omp.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using sph::Real;
using sph::Vec;

struct State {
  std::vector<Vec<2>> x, v;
  std::vector<Real> rho;
};

State rotating_patch(const std::string& scheme, double dt, double end_time) {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  s.gravity.setZero();
  s.viscosity = 0;
  s.alpha = 0;  // the artificial viscosity switches on approaching pairs: a kink in the rates
  s.kernel = sph::KernelType::wendland_c2;
  s.kernel_gradient_correction = false;  // its fall-back at small determinants is a switch too
  s.time_scheme = scheme;
  s.adaptive_dt = false;
  s.dt = dt;
  sph::Simulation<2> sim(s);
  sph::fill_box<2>(sim.particles(), s, Vec<2>(Real(-0.1), Real(-0.1)), Vec<2>(Real(0.1), Real(0.1)), {});
  const Real omega = 4;  // rad/s: |v| up to 0.57 m/s at the corners
  auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i) P.v[i] = omega * Vec<2>(-P.x[i].y(), P.x[i].x());
  sim.initialize();
  const auto steps = static_cast<long long>(std::llround(end_time / dt));
  for (long long k = 0; k < steps; ++k) sim.step();
  REQUIRE_FALSE(sim.failure());
  // The particles' order changes at reorders: compare by id.
  State out;
  out.x.resize(P.size());
  out.v.resize(P.size());
  out.rho.resize(P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    out.x[P.id[i]] = P.x[i];
    out.v[P.id[i]] = P.v[i];
    out.rho[P.id[i]] = P.rho[i];
  }
  return out;
}

/// The root-mean-square velocity difference [m/s] plus the density difference in velocity units
/// (c0 / rho0 times it, the acoustic scaling), over the particles.
double error(const State& a, const State& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    sum += (a.v[i] - b.v[i]).squaredNorm();
    const double drho = double(a.rho[i] - b.rho[i]) * 20.0 / 1000.0;
    sum += drho * drho;
  }
  return std::sqrt(sum / double(a.x.size()));
}

}  // namespace

TEST_CASE("time schemes: every registered one is second order in dt on a smooth flow (a rotating free patch)", "[time_scheme][order]") {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto scheme = GENERATE(from_range(sph::time_scheme_names()));
  INFO("time scheme " << scheme);
  // dt0 is 0.3 of the sound limit h / c0 (the shipped cfl_sound is 0.2): the coarsest run is in
  // the range the schemes are used in.
  const double end_time = 0.02, dt0 = 2e-4;
  const State reference = rotating_patch(scheme, dt0 / 32, end_time);
  std::vector<double> errors;
  for (int k = 0; k < 4; ++k) errors.push_back(error(rotating_patch(scheme, dt0 / std::pow(2.0, k), end_time), reference));
  for (int k = 0; k + 1 < 4; ++k) {
    const double order = std::log2(errors[k] / errors[k + 1]);
    INFO("dt = " << dt0 / std::pow(2.0, k) << " s: error " << errors[k] << ", dt / 2: " << errors[k + 1]
                 << ", observed order " << order);
    WARN("time scheme " << scheme << ", dt " << dt0 / std::pow(2.0, k) << " -> "
                        << dt0 / std::pow(2.0, k + 1) << ": observed order " << order);
    // 1.8: a second-order scheme reads 2 once the error is in its asymptotic range. The
    // reference's own error is 1/16 of the finest run's, which moves the observed order by less
    // than 0.1; a first-order scheme reads 1.
    CHECK(order >= 1.8);
  }
  omp_set_num_threads(saved);
}
