// The two-stage predictor-corrector (the paper's scheme): the rates at t^n, a half step to the
// midpoint, the rates there, and the full step from t^n with them. Second order; two evaluations
// of the rates per step.
#include "predictor_corrector.hpp"

#include "step_access.hpp"

#include <optional>

namespace sph {

template <int D>
void PredictorCorrector<D>::step(Simulation<D>& sim) {
  detail::StepAccess<D> s{sim};
  auto& P = s.particles();
  {
    PhaseTimer timer(s.phase_times(), Phase::neighbours);
    s.rebuild_neighbours();
  }
  const std::size_t n = P.size();
  s.size_rates();
  const auto& evolves = s.evolves_density();
  const auto& split = s.split();
  const auto& accel = s.acceleration();
  const auto& drho = s.density_rate();
  const auto& eos = s.settings().eos;
  const double t0 = s.time();

  // Stage 1: rates at t^n, then the half step to t^n + dt/2.
  s.evaluate_rates(t0, false);
  std::optional<PhaseTimer> timer(std::in_place, s.phase_times(), Phase::integration);
  const double dt = s.stable_dt();
  s.set_dt(dt);
  const Real half = Real(0.5 * dt);
  x0_.resize(n);
  v0_.resize(n);
  rho0_.resize(n);
#pragma omp parallel
  for (auto [i, end] = split.range(n); i < end; ++i) {
    x0_[i] = P.x[i];
    v0_[i] = P.v[i];
    rho0_[i] = P.rho[i];
    if (evolves[i]) P.rho[i] = rho0_[i] + half * drho[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.x[i] = x0_[i] + half * v0_[i];
    P.v[i] = v0_[i] + half * accel[i];
    P.p[i] = eos.pressure(P.rho[i]);  // evaluate_rates' first pass, in this one
  }
  timer.reset();
  timer.emplace(s.phase_times(), Phase::bodies);
  s.advance_drivers(t0, dt, false);
  timer.reset();
  timer.emplace(s.phase_times(), Phase::integration);
  s.after_density_update(t0 + 0.5 * dt);
  timer.reset();

  // Stage 2: rates at the midpoint, then the full step from t^n (the fluid's pressures made in the
  // half step's pass; a treatment's hooks since changed only its own particles, but a driver may
  // have changed anything).
  s.evaluate_rates(t0 + 0.5 * dt, !s.has_drivers());
  timer.emplace(s.phase_times(), Phase::integration);
  const Real full = Real(dt);
#pragma omp parallel
  for (auto [i, end] = split.range(n); i < end; ++i) {
    if (evolves[i]) P.rho[i] = rho0_[i] + full * drho[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.v[i] = v0_[i] + full * accel[i];
    P.x[i] = x0_[i] + half * (v0_[i] + P.v[i]);
    P.p[i] = eos.pressure(P.rho[i]);  // finish_step's, in the same pass
  }
  timer.reset();
  timer.emplace(s.phase_times(), Phase::bodies);
  s.advance_drivers(t0, dt, true);
  timer.reset();
  s.finish_step(dt);
}

template class PredictorCorrector<2>;
template class PredictorCorrector<3>;

}  // namespace sph
