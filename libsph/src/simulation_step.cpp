// Simulation: the time step. The stable dt, the step (the time scheme's, sph/time_scheme.hpp)
// with the rates it carries refreshed where the particles changed between steps, the Shepard
// density filter and the check that every particle is finite and inside (with the wall-crossing
// flags in its pass).
#include <sph/simulation.hpp>

#include "wall_crossings.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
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
  const bool halo = !halo_.empty();
  for (std::size_t i = first; i < end; ++i) {
    if (P.kind[i] != Kind::fluid || (halo && halo_[i])) continue;  // a copy's rates may be wrong at the halo's edge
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
  global_maxima(vmax2, amax2);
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
  if (ranks_) {
    // Where every rank's list and halo hold through this step, the copies afresh from their
    // owners. Else each particle to the rank whose region holds it now, the halo afresh, and
    // the list of the new set. The rates the step starts from come with the records.
    std::optional<PhaseTimer> timer(std::in_place, phase_times_, Phase::exchange);
    if (halo_holds()) {
      refresh_halo();
    } else {
      exchange(false);
      timer.emplace(phase_times_, Phase::neighbours);
      build_neighbour_list(settings_.reorder_interval > 0);
      timer.emplace(phase_times_, Phase::exchange);
      route_halo();
    }
    timer.reset();
    fingerprint_ = state_fingerprint();
  }
  refresh_carried_rates();
  scheme_->step(*this);
  PhaseTimer timer(phase_times_, Phase::crossings);
  check_state();  // also the fingerprint of the state the step left, where the scheme carries rates
}

template <int D>
void Simulation<D>::refresh_carried_rates() {
  if (!carries_rates()) return;
  // The rates the last step left are those of the particles it left. Particles added or removed
  // since, or a state changed between steps (settle's damping, a body placed by hand, a user's
  // edit), make them another state's: they are evaluated again at the state as it is, and the
  // scheme's history is dropped. The test is exact (a hash of every position, velocity and
  // density), so an untouched run takes no extra evaluation and stays bit for bit.
  const std::size_t n = particles_.size();
  const bool resized = accel_.size() != n || drho_.size() != n || evolves_rho_.size() != n;
  if (!resized && state_fingerprint() == fingerprint_) return;
  std::optional<PhaseTimer> timer(std::in_place, phase_times_, Phase::neighbours);
  if (resized) build_neighbour_list(false);
  else rebuild_neighbours();
  timer.reset();
  accel_.resize(n);
  drho_.resize(n);
  p_rho2_.resize(n);
  volume_.resize(n);
  wall_force_.resize(n);
  evaluate_rates(time_);
  scheme_->forget();
}

namespace {

/// Particle i's share of Simulation::state_fingerprint: its position, velocity and density mixed
/// by multiplication with its index.
template <int D>
std::uint64_t particle_hash(const ParticleSet<D>& P, std::size_t i) {
  auto bits = [](auto v) {
    if constexpr (sizeof(v) == 8) return std::bit_cast<std::uint64_t>(v);
    else return std::uint64_t(std::bit_cast<std::uint32_t>(v));
  };
  std::uint64_t w = 0x9E3779B97F4A7C15ull * (2 * std::uint64_t(i) + 1);
  for (int d = 0; d < D; ++d) {
    w = (w ^ bits(P.x[i][d])) * 0x100000001B3ull;
    w = (w ^ bits(P.v[i][d])) * 0x100000001B3ull;
  }
  w = (w ^ bits(P.rho[i])) * 0x100000001B3ull;
  return w ^ (w >> 29);
}

}  // namespace

template <int D>
std::uint64_t Simulation<D>::state_fingerprint() const {
  // The particles' hashes summed modulo 2^64: a sum of integers is exact in any order, so the
  // same for any thread count and split.
  const std::size_t n = particles_.size();
  std::uint64_t sum = 0;
#pragma omp parallel reduction(+ : sum)
  for (auto [i, end] = split_.range(n); i < end; ++i) sum += particle_hash(particles_, i);
  return sum;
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
  // The fingerprint of the state the step left (state_fingerprint's sum, in this pass), for a
  // scheme that carries the step's rates into the next (refresh_carried_rates).
  const bool fingerprint = carries_rates();
  const bool halo = !halo_.empty();
  std::uint64_t print = 0;
#pragma omp parallel reduction(+ : nonfinite, print) reduction(|| : outside)
  {
    Real z = 0;
    Vec<D> below = Vec<D>::Zero(), above = Vec<D>::Zero();  // how far fluid lies past lo and hi
    for (auto [i, end] = split_.range(n); i < end; ++i) {
      if (fingerprint) print += particle_hash(P, i);
      if (halo && halo_[i]) continue;  // another rank's particle: that rank checks it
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
      if (P.kind[i] != Kind::fluid || (halo && halo_[i])) continue;
      const std::int32_t b = detail::solid_holding<D>(boundaries_, P.x[i]);
      if (b < 0) continue;
      inside_body_[P.id[i]] = b + 1;
      inside_recent_[P.id[i]] = 1;
    }
  }
  if (fingerprint) fingerprint_ = print;
  // Over several ranks every rank learns of a failure on any, and all take the message of the
  // lowest rank that has one.
  int root = -1;
  if (ranks_) {
    std::vector<double> failed = {nonfinite == 0 && !outside ? 0.0 : double(ranks_->size() - ranks_->rank())};
    ranks_->max(failed);
    if (failed[0] == 0) return;
    root = ranks_->size() - static_cast<int>(failed[0]);
  } else if (nonfinite == 0 && !outside) {
    return;
  }
  std::size_t bad = n;
  for (std::size_t i = 0; i < n && bad == n; ++i) {
    if (halo && halo_[i]) continue;
    const bool finite = P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) &&
                        std::isfinite(P.p[i]);
    const bool out = P.kind[i] == Kind::fluid &&
                     ((P.x[i].array() < lo.array()).any() || (P.x[i].array() > hi.array()).any());
    if (!finite || out) bad = i;
  }
  if (bad == n && !ranks_) return;
  auto vec = [](const Vec<D>& v) {
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < D; ++d) s << (d ? ", " : "") << v[d];
    s << ")";
    return s.str();
  };
  const std::size_t i = bad;
  std::ostringstream msg;
  if (bad < n) {
    if (!(P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) && std::isfinite(P.p[i])))
      msg << "non-finite state of " << kind_name(P.kind[i]) << " particle id " << P.id[i] << " at "
          << vec(P.x[i]) << ", velocity " << vec(P.v[i]) << ", density " << P.rho[i] << ", at t = " << time_
          << " s (step " << step_ << ")";
    else
      msg << "fluid particle id " << P.id[i] << " left the domain " << vec(settings_.domain_lo) << " - "
          << vec(settings_.domain_hi) << ": at " << vec(P.x[i]) << " with velocity " << vec(P.v[i])
          << ", at t = " << time_ << " s (step " << step_ << ")";
    if (ranks_) msg << " on rank " << ranks_->rank();
  }
  failure_ = ranks_ ? ranks_->broadcast(msg.str(), root) : msg.str();
}

#define SPH_STEP(D)                                 \
  template double Simulation<D>::sound_dt(double) const; \
  template double Simulation<D>::stable_dt() const; \
  template double Simulation<D>::dt_from_maxima(Real, Real) const; \
  template std::pair<Real, Real> Simulation<D>::fluid_maxima(std::size_t, std::size_t) const; \
  template void Simulation<D>::step();              \
  template void Simulation<D>::refresh_carried_rates(); \
  template std::uint64_t Simulation<D>::state_fingerprint() const; \
  template void Simulation<D>::finish_step();       \
  template void Simulation<D>::after_density_update(double); \
  template void Simulation<D>::shepard_filter();    \
  template void Simulation<D>::check_state();
SPH_STEP(2)
SPH_STEP(3)
#undef SPH_STEP

}  // namespace sph
