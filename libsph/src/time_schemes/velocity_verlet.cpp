// Velocity Verlet with one evaluation of the rates per step (velocity_verlet.hpp).
#include "velocity_verlet.hpp"

#include "step_access.hpp"

#include <omp.h>

#include <algorithm>
#include <optional>
#include <utility>

namespace sph {

template <int D>
void VelocityVerlet<D>::step(Simulation<D>& sim) {
  // The rates at t^n are those of the last step's evaluation (or initialize's): a^n, drho^n and
  // the bodies' loads, taken at x^n with the velocity and density predicted there.
  detail::StepAccess<D> s{sim};
  auto& P = s.particles();
  const std::size_t n = P.size();
  auto& accel = s.acceleration();
  auto& drho = s.density_rate();
  const auto& evolves = s.evolves_density();
  const auto& split = s.split();
  const auto& eos = s.settings().eos;
  const double t0 = s.time();
  std::optional<PhaseTimer> timer(std::in_place, s.phase_times(), Phase::integration);
  v_half_.resize(n);
  rho_half_.resize(n);
  thread_maxima_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  // The rates one step before these, for the Adams-Bashforth slope; with the Euler predictor, at
  // the first step, or once the history was dropped, the slope is 0 (Euler's).
  const bool history = predictor_ == Predictor::adams_bashforth && dt_prev_ > 0 && accel_prev_.size() == n &&
                       drho_prev_.size() == n;
  if (!history && predictor_ == Predictor::adams_bashforth) {
    accel_prev_ = accel;
    drho_prev_ = drho;
  }
  const bool adaptive = s.settings().adaptive_dt;
  const bool distributed = adaptive && s.distributed();
  // With no driver to move a body after the kick, the particles are where the list is tested
  // once the kick is done: the kick also takes their largest distance from the list's positions.
  const auto& x_ref = s.neighbour_reference();
  const bool track = !s.has_drivers() && s.keeps_neighbour_list() && x_ref.size() == n;
  double dt = 0;
  std::size_t team = 1;
  // The stable dt and the half kick in one region, joined by a barrier rather than a region's
  // end and a new one's start: each thread's maxima of the fluid's |v|^2 and |a|^2 over its
  // range, then every thread takes the same dt from all of them (a max is exact in any order, so
  // the dt is the stable dt for any number of threads).
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    if (t == 0) team = nt;
    const auto [first, end] = split.range(n);
    auto [vmax2, amax2] = adaptive ? s.fluid_maxima(first, end) : std::pair<Real, Real>{0, 0};
    thread_maxima_[t] = {vmax2, amax2, 0};
#pragma omp barrier
    for (std::size_t k = 0; k < nt; ++k) {
      vmax2 = std::max(vmax2, thread_maxima_[k].v2);
      amax2 = std::max(amax2, thread_maxima_[k].a2);
    }
    if (distributed) {
      // Over several ranks the maxima of all: the thread that talks to the other ranks asks,
      // the others wait for the answer.
#pragma omp master
      {
        s.global_maxima(vmax2, amax2);
        global_ = {vmax2, amax2, 0};
      }
#pragma omp barrier
      vmax2 = global_.v2;
      amax2 = global_.a2;
    }
    const double step_dt = s.dt_from_maxima(vmax2, amax2);
    if (t == 0) dt = step_dt;
    const Real half = Real(0.5 * step_dt), full = Real(step_dt);
    // The predictor's slope: f^n + (dt / 2 dt') (f^n - f^{n-1}) over the second half step.
    const Real slope = history ? Real(step_dt / dt_prev_) : Real(0);
    // Half kick, drift, and the prediction of v and rho at t^{n+1} for the evaluation there:
    // x^{n+1} = x^n + dt v^{n+1/2} = x^n + dt v^n + dt^2/2 a^n; v* = v^{n+1/2} + dt/2 (a^n +
    // (dt / dt') (a^n - a^{n-1})), rho* alike. The fluid's pressures of the predicted densities
    // in the same pass (evaluate_rates' first).
    Real d2max = 0;
    for (std::size_t i = first; i < end; ++i) {
      if (evolves[i]) {
        rho_half_[i] = P.rho[i] + half * drho[i];
        const Real rate = history ? drho[i] + slope * (drho[i] - drho_prev_[i]) : drho[i];
        P.rho[i] = rho_half_[i] + half * rate;
      }
      if (P.kind[i] == Kind::fluid) {
        v_half_[i] = P.v[i] + half * accel[i];
        P.x[i] += full * v_half_[i];
        const Vec<D> rate = history ? Vec<D>(accel[i] + slope * (accel[i] - accel_prev_[i])) : accel[i];
        P.v[i] = v_half_[i] + half * rate;
        P.p[i] = eos.pressure(P.rho[i]);
      }
      if (track) d2max = std::max(d2max, (P.x[i] - x_ref[i]).squaredNorm());
    }
    thread_maxima_[t].d2 = d2max;
  }
  s.set_dt(dt);
  // These rates become the previous ones; the evaluation overwrites every entry of the rates
  // (the other buffers, swapped in).
  if (predictor_ == Predictor::adams_bashforth) {
    accel_prev_.swap(accel);
    drho_prev_.swap(drho);
  }
  std::optional<Real> d2max;  // the list test's max, exact in any order
  if (track) {
    d2max = 0;
    for (std::size_t k = 0; k < team; ++k) d2max = std::max(*d2max, thread_maxima_[k].d2);
  }
  const Real half = Real(0.5 * dt);
  timer.reset();
  // The bodies to t^{n+1} under the loads at t^n (the same kick and drift for a second-order driver).
  timer.emplace(s.phase_times(), Phase::bodies);
  s.advance_drivers(t0, dt, true);
  timer.reset();
  // The list must hold where the rates are evaluated: at x^{n+1}, tested there.
  timer.emplace(s.phase_times(), Phase::neighbours);
  s.rebuild_neighbours(d2max);
  timer.reset();
  timer.emplace(s.phase_times(), Phase::integration);
  s.size_rates();
  s.after_density_update(t0 + dt);
  timer.reset();

  // The half kick made the fluid's pressures; a treatment's hooks since changed only its own
  // particles, but a driver may have changed anything.
  s.evaluate_rates(t0 + dt, !s.has_drivers());

  // Second half kick with the new rates: the trapezoidal rule over the step. The fluid's
  // pressures at the step's end in the same pass (finish_step's, unless a Shepard filter changes
  // the densities after it).
  timer.emplace(s.phase_times(), Phase::integration);
  const auto& evolves_now = s.evolves_density();
#pragma omp parallel
  for (auto [i, end] = split.range(n); i < end; ++i) {
    if (evolves_now[i]) P.rho[i] = rho_half_[i] + half * drho[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.v[i] = v_half_[i] + half * accel[i];
    P.p[i] = eos.pressure(P.rho[i]);
  }
  timer.reset();
  timer.emplace(s.phase_times(), Phase::bodies);
  s.correct_drivers(t0, dt);
  timer.reset();
  dt_prev_ = dt;
  s.finish_step(dt);
}

template <int D>
void VelocityVerlet<D>::reorder(const std::vector<std::uint32_t>& order, PermuteScratch<D>& scratch) {
  // The list is built between the half kick and the evaluation: the half-kicked state and the
  // predictor's history follow the particles.
  if (v_half_.size() == order.size()) sph::reorder(v_half_, order, scratch.vec);
  if (rho_half_.size() == order.size()) sph::reorder(rho_half_, order, scratch.real);
  if (accel_prev_.size() == order.size()) sph::reorder(accel_prev_, order, scratch.vec);
  if (drho_prev_.size() == order.size()) sph::reorder(drho_prev_, order, scratch.real);
}

template <int D>
void VelocityVerlet<D>::save(std::map<std::string, std::vector<double>>& arrays) const {
  if (!(dt_prev_ > 0)) return;
  std::vector<double> a;
  a.reserve(accel_prev_.size() * D);
  for (const auto& v : accel_prev_)
    for (int d = 0; d < D; ++d) a.push_back(double(v[d]));
  arrays["velocity_verlet_previous_acceleration"] = std::move(a);
  arrays["velocity_verlet_previous_density_rate"] = std::vector<double>(drho_prev_.begin(), drho_prev_.end());
  arrays["velocity_verlet_previous_dt"] = {dt_prev_};
}

template <int D>
void VelocityVerlet<D>::restore(const std::map<std::string, std::vector<double>>& arrays, std::size_t n) {
  dt_prev_ = 0;
  const auto a = arrays.find("velocity_verlet_previous_acceleration");
  const auto r = arrays.find("velocity_verlet_previous_density_rate");
  const auto t = arrays.find("velocity_verlet_previous_dt");
  if (a == arrays.end() || r == arrays.end() || t == arrays.end()) return;
  if (a->second.size() != n * D || r->second.size() != n || t->second.size() != 1) return;
  accel_prev_.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < D; ++d) accel_prev_[i][d] = Real(a->second[i * D + static_cast<std::size_t>(d)]);
  drho_prev_.assign(r->second.begin(), r->second.end());
  dt_prev_ = t->second[0];
}

template class VelocityVerlet<2>;
template class VelocityVerlet<3>;

}  // namespace sph
