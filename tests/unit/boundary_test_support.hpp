#pragma once
// What the boundary-treatment test files share: names, the precision switch, one OpenMP thread.
#include <sph/boundary/detail/interpolation.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/boundary/registry.hpp>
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
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

namespace boundary_tests {

using sph::Real;
using sph::Vec;

constexpr bool real_is_float = std::is_same_v<Real, float>;

/// The simulations of these tests hold one to a few hundred particles: one OpenMP thread (as under
/// ctest). With more threads than free cores every parallel loop waits for a time slice and the
/// shot test took 10-35 s instead of 0.3 s on a shared two-core machine.
struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

/// dx = 0.02 m, c0 = 20 m/s and a fixed time step: the small pools of these tests. The
/// predictor-corrector, whose midpoint stage CompressAtMidpoint reaches into.
inline sph::Settings<2> pool_settings(double dt) {
  sph::Settings<2> s;
  s.dx = Real(0.02);
  s.eos.c0 = 20;
  s.adaptive_dt = false;
  s.dt = dt;
  s.time_scheme = "predictor_corrector";
  return s;
}

/// Between the two stages of a step of the predictor-corrector: scales the fluid's densities (as
/// a fast compression would) without touching their pressures, and keeps the midpoint state the
/// second stage will read (with factor 1, only keeps it).
struct CompressAtMidpoint final : sph::BodyDriver<2> {
  Real factor = Real(1.02);
  std::vector<Vec<2>> x;
  std::vector<Real> rho;
  void advance(sph::Simulation<2>& sim, double, double, bool final) override {
    if (final) return;
    auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == sph::Kind::fluid) P.rho[i] *= factor;
    x = P.x;
    rho = P.rho;
  }
  void corrected(sph::Simulation<2>&, double, double) override {}  // the predictor-corrector's only
};

/// The fluid's midpoint densities rho^n + dt/2 drho^n (the first stage's continuity sum alone) of
/// one step of a sheared layer (v_x = 1 + 2 y m/s, 0.2 m deep) filling a 0.4 m wide tank whose
/// walls take the given treatment, slip and continuity_velocity.
inline std::vector<Real> sheared_layer_midpoint(const std::string& treatment, const std::string& slip,
                                                const std::string& continuity) {
  const sph::Settings<2> s = pool_settings(1e-4);
  sph::Simulation<2> sim(s);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.3)), 3 * s.h());
  sph::TreatmentOptions o;
  o.words["slip"] = slip;
  o.words["continuity_velocity"] = continuity;
  sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment, o), tank);
  sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.2)));
  sph::set_hydrostatic<2>(sim.particles(), s, Real(0.2));
  auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == sph::Kind::fluid) P.v[i] = Vec<2>(1 + 2 * P.x[i].y(), 0);
  auto driver = std::make_shared<CompressAtMidpoint>();
  driver->factor = 1;
  sim.add_driver(driver);
  sim.initialize();
  sim.step();
  std::vector<Real> fluid;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == sph::Kind::fluid) fluid.push_back(driver->rho[i]);
  return fluid;
}

/// How many entries of two series of the same length are bit-identical.
inline std::size_t bit_identical(const std::vector<Real>& a, const std::vector<Real>& b) {
  std::size_t same = 0;
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) same += a[k] == b[k];
  return same;
}

}  // namespace boundary_tests

using boundary_tests::OneThread;
using boundary_tests::real_is_float;
using sph::Interpolation;
using sph::Kind;
using sph::Real;
using sph::Vec;
