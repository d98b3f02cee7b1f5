#pragma once
/// What a time scheme (sph/time_scheme.hpp) reaches of a Simulation while it steps it: the
/// particles and the rates, the stable time step's limits, the neighbour test, the treatments'
/// hooks, the evaluation of the rates, the bodies' drivers and the clock. Internal to the library:
/// the one friend of Simulation that every scheme goes through.
#include <sph/simulation.hpp>

#include <optional>
#include <utility>

namespace sph::detail {

template <int D>
struct StepAccess {
  Simulation<D>& sim;

  ParticleSet<D>& particles() { return sim.particles_; }
  const Settings<D>& settings() const { return sim.settings_; }
  std::vector<Vec<D>>& acceleration() { return sim.accel_; }
  std::vector<Real>& density_rate() { return sim.drho_; }
  /// Whether particle i's density is integrated in time (fluid; a treatment's own particles
  /// where it says so), as of the last list build.
  const std::vector<std::uint8_t>& evolves_density() const { return sim.evolves_rho_; }
  const WorkSplit& split() const { return sim.split_; }
  PhaseTimes& phase_times() { return sim.phase_times_; }
  double time() const { return sim.time_; }

  /// The work arrays of an evaluation sized for the particles as they are now.
  void size_rates() {
    const std::size_t n = sim.particles_.size();
    sim.accel_.resize(n);
    sim.drho_.resize(n);
    sim.p_rho2_.resize(n);
    sim.volume_.resize(n);
    sim.wall_force_.resize(n);
  }
  double stable_dt() const { return sim.stable_dt(); }
  double dt_from_maxima(Real vmax2, Real amax2) const { return sim.dt_from_maxima(vmax2, amax2); }
  std::pair<Real, Real> fluid_maxima(std::size_t first, std::size_t end) const { return sim.fluid_maxima(first, end); }
  /// A run over several ranks (Simulation::distribute): the maxima above are this rank's own,
  /// and global_maxima() makes them every rank's (collective: the master thread alone calls it).
  bool distributed() const { return sim.ranks_ != nullptr; }
  void global_maxima(Real& v2, Real& a2) const { sim.global_maxima(v2, a2); }

  bool keeps_neighbour_list() const { return sim.keeps_neighbour_list(); }
  const std::vector<Vec<D>>& neighbour_reference() const { return sim.x_ref_; }
  /// d2max: the largest squared distance of a particle from neighbour_reference(), when the
  /// scheme has it from a pass of its own.
  void rebuild_neighbours(std::optional<Real> d2max = std::nullopt) { sim.rebuild_neighbours(d2max); }
  void after_density_update(double t) { sim.after_density_update(t); }
  /// fluid_pressures_set: the scheme has just made p = EOS(rho) for every fluid particle.
  void evaluate_rates(double t, bool fluid_pressures_set) { sim.evaluate_rates(t, fluid_pressures_set); }

  bool has_drivers() const { return !sim.drivers_.empty(); }
  void advance_drivers(double t0, double dt, bool final) { sim.advance_drivers(t0, dt, final); }
  void correct_drivers(double t0, double dt) {
    for (auto& d : sim.drivers_) d->corrected(sim, t0, dt);
  }

  /// The step is done: the clock moves to t + dt, and the end of the step's work follows
  /// (treatments' hooks, the Shepard filter).
  void finish_step(double dt) {
    sim.dt_ = dt;
    sim.time_ += dt;
    ++sim.step_;
    sim.finish_step();
  }
  /// The dt the step is taking, known before the step ends (probes of a driver read last_dt()).
  void set_dt(double dt) { sim.dt_ = dt; }
};

}  // namespace sph::detail
