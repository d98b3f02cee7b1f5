// Simulation: the time step. The stable dt, the two-stage predictor-corrector and the
// one-evaluation velocity Verlet with the bodies' drivers, the Shepard density filter and the
// check that every particle is finite and inside (with the wall-crossing flags in its pass).
#include <sph/simulation.hpp>

#include "wall_crossings.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace sph {

template <int D>
double Simulation<D>::sound_dt(double vmax) const {
  return settings_.cfl_sound * double(kernel_.h()) / (settings_.eos.c0 + vmax);
}

template <int D>
std::pair<Real, Real> Simulation<D>::fluid_maxima(std::size_t first, std::size_t end) const {
  const auto& P = particles_;
  Real vmax2 = 0, amax2 = 0;
  for (std::size_t i = first; i < end; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    vmax2 = std::max(vmax2, P.v[i].squaredNorm());
    amax2 = std::max(amax2, accel_[i].squaredNorm());
  }
  return {vmax2, amax2};
}

template <int D>
double Simulation<D>::stable_dt() const {
  if (!settings_.adaptive_dt) return settings_.dt;
  Real vmax2 = 0, amax2 = 0;
  const std::size_t n = particles_.size();
  // A max is exact in any order: the same dt for any number of threads.
#pragma omp parallel reduction(max : vmax2, amax2)
  {
    const auto [first, end] = split_.range(n);
    std::tie(vmax2, amax2) = fluid_maxima(first, end);
  }
  return dt_from_maxima(vmax2, amax2);
}

template <int D>
double Simulation<D>::dt_from_maxima(Real vmax2, Real amax2) const {
  if (!settings_.adaptive_dt) return settings_.dt;
  const double h = kernel_.h();
  double dt = sound_dt(std::sqrt(double(vmax2)));
  if (amax2 > 0) dt = std::min(dt, settings_.cfl_force * std::sqrt(h / std::sqrt(double(amax2))));
  const double nu = settings_.viscosity / settings_.eos.rho0;
  if (nu > 0) dt = std::min(dt, settings_.cfl_viscous * h * h / nu);
  return dt;
}

template <int D>
void Simulation<D>::step() {
  if (!initialized_) throw std::logic_error("Simulation::step before initialize");
  if (settings_.time_scheme == TimeScheme::velocity_verlet) step_velocity_verlet();
  else step_predictor_corrector();
  PhaseTimer timer(phase_times_, Phase::crossings);
  check_state();
}

template <int D>
void Simulation<D>::step_predictor_corrector() {
  auto& P = particles_;
  {
    PhaseTimer timer(phase_times_, Phase::neighbours);
    rebuild_neighbours();
  }
  const std::size_t n = P.size();
  accel_.resize(n);
  drho_.resize(n);
  p_rho2_.resize(n);
  volume_.resize(n);
  wall_force_.resize(n);

  // Stage 1: rates at t^n, then the half step to t^n + dt/2.
  evaluate_rates(time_);
  std::optional<PhaseTimer> timer(std::in_place, phase_times_, Phase::integration);
  const double dt = stable_dt();
  dt_ = dt;
  const Real half = Real(0.5 * dt);
  x0_.resize(n);
  v0_.resize(n);
  rho0_.resize(n);
#pragma omp parallel
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    x0_[i] = P.x[i];
    v0_[i] = P.v[i];
    rho0_[i] = P.rho[i];
    if (evolves_rho_[i]) P.rho[i] = rho0_[i] + half * drho_[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.x[i] = x0_[i] + half * v0_[i];
    P.v[i] = v0_[i] + half * accel_[i];
    P.p[i] = settings_.eos.pressure(P.rho[i]);  // evaluate_rates' first pass, in this one
  }
  timer.reset();
  timer.emplace(phase_times_, Phase::bodies);
  advance_drivers(time_, dt, false);
  timer.reset();
  timer.emplace(phase_times_, Phase::integration);
  after_density_update(time_ + 0.5 * dt);
  timer.reset();

  // Stage 2: rates at the midpoint, then the full step from t^n (the fluid's pressures made in the
  // half step's pass; a treatment's hooks since changed only its own particles, but a driver may
  // have changed anything).
  evaluate_rates(time_ + 0.5 * dt, drivers_.empty());
  timer.emplace(phase_times_, Phase::integration);
  const Real full = Real(dt);
  const auto& eos = settings_.eos;
#pragma omp parallel
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    if (evolves_rho_[i]) P.rho[i] = rho0_[i] + full * drho_[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.v[i] = v0_[i] + full * accel_[i];
    P.x[i] = x0_[i] + half * (v0_[i] + P.v[i]);
    P.p[i] = eos.pressure(P.rho[i]);  // finish_step's, in the same pass
  }
  timer.reset();
  timer.emplace(phase_times_, Phase::bodies);
  advance_drivers(time_, dt, true);
  timer.reset();
  time_ += dt;
  ++step_;
  finish_step();
}

template <int D>
void Simulation<D>::step_velocity_verlet() {
  // The rates at t^n are those of the last step's evaluation (or initialize's): a^n, drho^n and
  // the bodies' loads, taken at x^n with the velocity and density Euler predicted them to be.
  auto& P = particles_;
  const std::size_t n = P.size();
  std::optional<PhaseTimer> timer(std::in_place, phase_times_, Phase::integration);
  v_half_.resize(n);
  rho_half_.resize(n);
  thread_maxima_.resize(static_cast<std::size_t>(omp_get_max_threads()));
  const auto& eos = settings_.eos;
  const bool adaptive = settings_.adaptive_dt;
  // With no driver to move a body after the kick, the particles are where the list is tested
  // once the kick is done: the kick also takes their largest distance from the list's positions.
  const bool track = drivers_.empty() && keeps_neighbour_list() && x_ref_.size() == n;
  double dt = 0;
  std::size_t team = 1;
  // stable_dt and the half kick in one region, joined by a barrier rather than a region's end and
  // a new one's start (a fork and a join cost 3 us on this project's two-core machines, a barrier
  // half that, every step): each thread's maxima of the fluid's |v|^2 and |a|^2 over its range,
  // then every thread takes the same dt from all of them (a max is exact in any order, so the dt
  // is stable_dt's for any number of threads).
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
    if (t == 0) team = nt;
    const auto [first, end] = split_.range(n);
    auto [vmax2, amax2] = adaptive ? fluid_maxima(first, end) : std::pair<Real, Real>{0, 0};
    thread_maxima_[t] = {vmax2, amax2, 0};
#pragma omp barrier
    for (std::size_t s = 0; s < nt; ++s) {
      vmax2 = std::max(vmax2, thread_maxima_[s].v2);
      amax2 = std::max(amax2, thread_maxima_[s].a2);
    }
    const double step_dt = dt_from_maxima(vmax2, amax2);
    if (t == 0) dt = step_dt;
    const Real half = Real(0.5 * step_dt), full = Real(step_dt);
    // Half kick, drift, and the Euler prediction of v and rho at t^n+1 for the evaluation there:
    // x^{n+1} = x^n + dt v^{n+1/2} = x^n + dt v^n + dt^2/2 a^n, v* = v^{n+1/2} + dt/2 a^n. The
    // fluid's pressures of the predicted densities in the same pass (evaluate_rates' first).
    Real d2max = 0;
    for (std::size_t i = first; i < end; ++i) {
      if (evolves_rho_[i]) {
        rho_half_[i] = P.rho[i] + half * drho_[i];
        P.rho[i] = rho_half_[i] + half * drho_[i];
      }
      if (P.kind[i] == Kind::fluid) {
        v_half_[i] = P.v[i] + half * accel_[i];
        P.x[i] += full * v_half_[i];
        P.v[i] = v_half_[i] + half * accel_[i];
        P.p[i] = eos.pressure(P.rho[i]);
      }
      if (track) d2max = std::max(d2max, (P.x[i] - x_ref_[i]).squaredNorm());
    }
    thread_maxima_[t].d2 = d2max;
  }
  dt_ = dt;
  std::optional<Real> d2max;  // neighbour_list_holds' max, exact in any order
  if (track) {
    d2max = 0;
    for (std::size_t s = 0; s < team; ++s) d2max = std::max(*d2max, thread_maxima_[s].d2);
  }
  const Real half = Real(0.5 * dt);
  timer.reset();
  // The bodies to t^n+1 under the loads at t^n (the same kick and drift for a second-order driver).
  timer.emplace(phase_times_, Phase::bodies);
  advance_drivers(time_, dt, true);
  timer.reset();
  // The list must hold where the rates are evaluated: at x^{n+1}, tested there.
  timer.emplace(phase_times_, Phase::neighbours);
  rebuild_neighbours(d2max);
  timer.reset();
  timer.emplace(phase_times_, Phase::integration);
  after_density_update(time_ + dt);
  timer.reset();

  // The half kick made the fluid's pressures; a treatment's hooks since changed only its own
  // particles, but a driver may have changed anything.
  evaluate_rates(time_ + dt, drivers_.empty());

  // Second half kick with the new rates: the trapezoidal rule over the step.
  timer.emplace(phase_times_, Phase::integration);
  // The fluid's pressures at the step's end in the same pass (finish_step's, unless a Shepard
  // filter changes the densities after it).
#pragma omp parallel
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    if (evolves_rho_[i]) P.rho[i] = rho_half_[i] + half * drho_[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.v[i] = v_half_[i] + half * accel_[i];
    P.p[i] = eos.pressure(P.rho[i]);
  }
  timer.reset();
  timer.emplace(phase_times_, Phase::bodies);
  for (auto& d : drivers_) d->corrected(*this, time_, dt);
  timer.reset();
  time_ += dt;
  ++step_;
  finish_step();
}

template <int D>
void Simulation<D>::after_density_update(double t) {
  for (auto& b : boundaries_) {
    auto ctx = context(b, t);
    b.treatment->after_density_update(ctx);
  }
}

template <int D>
void Simulation<D>::finish_step() {
  PhaseTimer timer(phase_times_, Phase::integration);
  auto& P = particles_;
  const std::size_t n = P.size();
  after_density_update(time_);
  // Pressures consistent with the final densities, for probes and snapshots: the last kick set
  // the fluid's from its densities (a treatment's hook changes only its own particles'), so
  // they are made again only where the Shepard filter changed the densities.
  if (settings_.shepard_interval > 0 && step_ % settings_.shepard_interval == 0) {
    shepard_filter();
#pragma omp parallel
    for (auto [i, end] = split_.range(n); i < end; ++i)
      if (P.kind[i] == Kind::fluid) P.p[i] = settings_.eos.pressure(P.rho[i]);
  }
}

template <int D>
void Simulation<D>::shepard_filter() {
  // rho_i = sum_j m_j W_ij / sum_j V_j W_ij over the particle itself and its neighbours in the
  // sums. Positions moved during the step; the list is still valid to O(|v| dt / h) at the edge
  // of the support, where W is negligible.
  auto& P = particles_;
  const std::size_t n = P.size();
  std::vector<Real> filtered(n);
  const Real W0 = kernel_.W(0);
#pragma omp parallel
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    Real num = P.m[i] * W0, den = P.m[i] / P.rho[i] * W0;
    for (std::uint32_t j : grid_.neighbours(i)) {
      if (!in_sums_[j]) continue;
      const Real W = kernel_.W((P.x[i] - P.x[j]).norm());
      num += P.m[j] * W;
      den += P.m[j] / P.rho[j] * W;
    }
    filtered[i] = num / den;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (P.kind[i] == Kind::fluid) P.rho[i] = filtered[i];
}

template <int D>
void Simulation<D>::check_state() {
  const auto& P = particles_;
  const std::size_t n = P.size();
  // Ids are 0 .. n-1 (ParticleSet::add numbers particles in order; reordering keeps the set).
  if (inside_body_.size() < n) {
    inside_body_.resize(n, 0);
    inside_recent_.resize(n, 0);
  }
  // A reduction first, without a branch per particle: x * 0 is 0 for a finite x and NaN for
  // a NaN or an infinity, so the sum of the fields times 0 is 0 exactly when all are finite;
  // the fluid's bounding box tells whether any fluid left the domain. Only then is the first
  // bad particle looked for, to name it.
  const Vec<D> lo = settings_.domain_lo, hi = settings_.domain_hi;
  Real nonfinite = 0;
  bool outside = false;
#pragma omp parallel reduction(+ : nonfinite) reduction(|| : outside)
  {
    Real z = 0;
    Vec<D> below = Vec<D>::Zero(), above = Vec<D>::Zero();  // how far fluid lies past lo and hi
    for (auto [i, end] = split_.range(n); i < end; ++i) {
      z += (P.x[i].sum() + P.v[i].sum() + P.rho[i] + P.p[i]) * Real(0);
      const Real fluid = P.kind[i] == Kind::fluid ? Real(1) : Real(0);
      below = below.cwiseMax(fluid * (lo - P.x[i]));
      above = above.cwiseMax(fluid * (P.x[i] - hi));
    }
    nonfinite += z;
    outside = outside || (below.array() > 0).any() || (above.array() > 0).any();
    // The wall-crossing flags (wall_crossings.cpp) over the same range in the same region, while
    // it is in this core's cache: every fluid particle inside a solid now. Each particle writes
    // only its own id's entries: no race, any thread count gives the same.
    for (auto [i, end] = split_.range(n); i < end; ++i) {
      if (P.kind[i] != Kind::fluid) continue;
      const std::int32_t b = detail::solid_holding<D>(boundaries_, P.x[i]);
      if (b < 0) continue;
      inside_body_[P.id[i]] = b + 1;
      inside_recent_[P.id[i]] = 1;
    }
  }
  if (nonfinite == 0 && !outside) return;
  std::size_t bad = n;
  for (std::size_t i = 0; i < n && bad == n; ++i) {
    const bool finite = P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) &&
                        std::isfinite(P.p[i]);
    const bool out = P.kind[i] == Kind::fluid &&
                     ((P.x[i].array() < lo.array()).any() || (P.x[i].array() > hi.array()).any());
    if (!finite || out) bad = i;
  }
  if (bad == n) return;
  auto vec = [](const Vec<D>& v) {
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < D; ++d) s << (d ? ", " : "") << v[d];
    s << ")";
    return s.str();
  };
  const std::size_t i = bad;
  std::ostringstream msg;
  if (!(P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) && std::isfinite(P.p[i])))
    msg << "non-finite state of " << kind_name(P.kind[i]) << " particle id " << P.id[i] << " at "
        << vec(P.x[i]) << ", velocity " << vec(P.v[i]) << ", density " << P.rho[i] << ", at t = " << time_
        << " s (step " << step_ << ")";
  else
    msg << "fluid particle id " << P.id[i] << " left the domain " << vec(settings_.domain_lo) << " - "
        << vec(settings_.domain_hi) << ": at " << vec(P.x[i]) << " with velocity " << vec(P.v[i])
        << ", at t = " << time_ << " s (step " << step_ << ")";
  failure_ = msg.str();
}

#define SPH_STEP(D)                                 \
  template double Simulation<D>::sound_dt(double) const; \
  template double Simulation<D>::stable_dt() const; \
  template double Simulation<D>::dt_from_maxima(Real, Real) const; \
  template std::pair<Real, Real> Simulation<D>::fluid_maxima(std::size_t, std::size_t) const; \
  template void Simulation<D>::step();              \
  template void Simulation<D>::step_predictor_corrector(); \
  template void Simulation<D>::step_velocity_verlet(); \
  template void Simulation<D>::finish_step();       \
  template void Simulation<D>::after_density_update(double); \
  template void Simulation<D>::shepard_filter();    \
  template void Simulation<D>::check_state();
SPH_STEP(2)
SPH_STEP(3)
#undef SPH_STEP

}  // namespace sph
