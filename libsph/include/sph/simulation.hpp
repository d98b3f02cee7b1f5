#pragma once
/// A weakly compressible SPH simulation: fluid particles plus any number of solid boundaries
/// (walls or bodies), each with its own boundary treatment, advanced by a time scheme
/// (sph/time_scheme.hpp, Settings::time_scheme) with fixed or adaptive time step.
#include <sph/boundary/boundary_treatment.hpp>
#include <sph/collective.hpp>
#include <sph/decomposition.hpp>
#include <sph/geometry.hpp>
#include <sph/kernel.hpp>
#include <sph/neighbour_grid.hpp>
#include <sph/particles.hpp>
#include <sph/phase_times.hpp>
#include <sph/rigid_motion.hpp>
#include <sph/settings.hpp>
#include <sph/time_scheme.hpp>
#include <sph/work_split.hpp>

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

template <int D>
class Simulation;

namespace detail {
template <int D>
struct StepAccess;
struct RecordLayout;
template <int D>
struct Record;
}

/// Moves rigid bodies between the stages of a step: a rigid-body solver (coupling::CoupledBodies)
/// or a prescribed motion. The time scheme calls advance() after the fluid's positions of a stage
/// were updated (final = true once they are at t0 + dt, final = false at an intermediate stage),
/// with the loads of the last evaluation, and corrected() where it evaluates the rates at t0 + dt
/// after that (each scheme's header says which: time_schemes/*.hpp, docs/time_schemes.md). The
/// driver places its bodies (Simulation::place_body) at that time.
template <int D>
class BodyDriver {
 public:
  virtual ~BodyDriver() = default;
  virtual void advance(Simulation<D>& sim, double t0, double dt, bool final) = 0;
  /// Velocity Verlet only: the loads are now those at t0 + dt (Simulation::load); a second-order
  /// driver corrects its bodies' velocities by dt/2 times the change of the load's acceleration
  /// since advance() (the trapezoidal rule) and places them again. Required: a driver that did
  /// nothing here would leave its bodies' velocities first order in dt without a word. A driver
  /// whose motion does not depend on the loads (a prescribed motion) says so with an empty body.
  virtual void corrected(Simulation<D>& sim, double t0, double dt) = 0;
  /// Called by initialize(true) after a restart restored the bodies' poses (restore_body).
  virtual void restored(Simulation<D>& /*sim*/) {}
  /// What a restart needs beyond the bodies' poses to continue bit for bit (a rigid-body solver's
  /// contact cache), as numbers for the checkpoint; empty when there is nothing.
  virtual std::vector<double> state() const { return {}; }
  /// After a restart, what state() returned when the checkpoint was written; called before
  /// initialize(true) calls restored().
  virtual void restore_state(const std::vector<double>& /*state*/) {}
};

/// A virtual particle you lay yourself (Simulation::add_body from a particle set).
template <int D>
struct VirtualParticle {
  Vec<D> x;
  Kind kind;
  Vec<D> normal;  ///< unit, out of the solid into the fluid
};

/// One wall or body: its name, treatment, the solid as laid and (each step) its members.
/// A rigid boundary (added by add_body) also has a pose, moved by a driver, and the fluid's load on
/// it, evaluated at every stage.
template <int D>
struct Boundary {
  std::string name;
  std::unique_ptr<BoundaryTreatment<D>> treatment;
  std::vector<std::uint32_t> members;
  FluidNeighbours<D> fluid_neighbours;  ///< of the members, made at each list build
  SolidGeometry<D> solid;  ///< as laid (lab frame, at the initial pose for a body); no
                           ///< signed_distance for a body laid from your own particles
  bool rigid = false;
  RigidPose<D> initial_pose, pose;
  RigidLoad<D> load;  ///< the fluid's force and torque about pose.centre at the last stage

  /// How deep x lies inside the solid where it is now (> 0 inside): a body's solid is the one
  /// laid at its initial pose, so x is carried there from the current pose. Needs
  /// solid.signed_distance.
  Real depth_of(const Vec<D>& x) const {
    return solid.signed_distance(rigid ? initial_pose.to_lab(pose.to_body(x)) : x);
  }
};

template <int D>
class Simulation {
 public:
  explicit Simulation(const Settings<D>& settings);

  const Settings<D>& settings() const { return settings_; }
  const Kernel<D>& kernel() const { return kernel_; }
  ParticleSet<D>& particles() { return particles_; }
  const ParticleSet<D>& particles() const { return particles_; }
  const NeighbourGrid<D>& neighbours() const { return grid_; }
  std::vector<Boundary<D>>& boundaries() { return boundaries_; }
  const std::vector<Boundary<D>>& boundaries() const { return boundaries_; }
  const std::vector<Vec<D>>& acceleration() const { return accel_; }
  /// With an eddy-viscosity model on (Settings::turbulence): each fluid particle's strain rate S
  /// and turbulent stress tau / rho^2 at the last evaluation of the rates (sph/turbulence.hpp);
  /// empty with the model off.
  const std::vector<Mat<D>>& strain_rate() const { return strain_; }
  const std::vector<Mat<D>>& turbulent_stress() const { return tau_rho2_; }
  /// The particles' ranges for the threads that every loop of a step takes (WorkSplit): a loop
  /// of the caller's over the particles between steps (a probe, a sampled series) that takes it
  /// too reads the lines each core writes in the steps, and leaves them in that core.
  const WorkSplit& split() const { return split_; }

  /// Adds a wall or body whose particles the treatment lays now; returns its body index.
  std::int32_t add_boundary(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                            const SolidGeometry<D>& solid);
  /// Adds a rigid body whose particles the treatment lays now from `solid` (lab frame, the body at
  /// `pose`); its particles keep their body coordinates, and the fluid's load on it is evaluated
  /// at every stage. Returns its body index. Throws std::invalid_argument, naming both, if the
  /// body overlaps a wall or body added before it (a particle of one more than dx/4 inside the
  /// other's solid).
  std::int32_t add_body(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                        const SolidGeometry<D>& solid, const RigidPose<D>& pose);
  /// The same from your own virtual particles (e.g. sampled from a CAD surface) instead of a
  /// solid: each with its kind (as the treatment expects: `dynamic` for dynamic, `repulsive` and
  /// `ghost` for coupled_dynamic, ...) and its surface normal pointing into the fluid, in the lab
  /// frame with the body at `pose`; mass rho0 dx^D each. Without a solid, fluid_inside_walls()
  /// cannot check this body, and only its particles are checked against the solids added before
  /// it (std::invalid_argument if one is more than dx/4 inside one).
  std::int32_t add_body(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                        const std::vector<VirtualParticle<D>>& own, const RigidPose<D>& pose);
  /// Moves a body's virtual particles rigidly to `pose` (position R x_body, normal R normal_body,
  /// wall velocity).
  void place_body(std::int32_t body, const RigidPose<D>& pose);
  /// After reading a checkpoint: a body's pose as laid and its pose now (particles not moved).
  void restore_body(std::int32_t body, const RigidPose<D>& initial, const RigidPose<D>& pose);
  /// The fluid's load on a body at the last evaluated stage.
  const RigidLoad<D>& load(std::int32_t body) const;
  /// Adds something that moves bodies between stages (called in the order added).
  void add_driver(std::shared_ptr<BodyDriver<D>> driver);
  const std::vector<std::shared_ptr<BodyDriver<D>>>& drivers() const { return drivers_; }
  /// Force on every virtual particle of a rigid body from the fluid at the last stage (zero
  /// elsewhere), indexed like the particles.
  const std::vector<Vec<D>>& wall_force() const { return wall_force_; }

  /// Spreads the run over the ranks of `ranks` (docs/parallel.md): call on every rank, with the
  /// same case laid on each, before initialize(). initialize() then cuts space among the ranks
  /// (Decomposition) and each keeps the particles in its region plus, as halo copies, those of
  /// the others within halo_width(). Where the neighbour list is kept (a skin), the ranks keep
  /// their particles and the halo's routes as long as the list holds on every rank, and a step
  /// starts by refreshing the copies from their owners; where it does not hold, by sending every
  /// particle that left its rank's region to its new owner and making the halo afresh. The halo is deep enough that
  /// everything a step computes for a rank's own particles depends only on particles it holds,
  /// so the run gives what one process gives, to the round-off of the sums' order. Reductions
  /// (the time step, the bodies' loads, the crossing counts, a failure) are made over the ranks.
  /// Throws std::invalid_argument for a treatment that does not run over several ranks.
  void distribute(std::shared_ptr<Collective> ranks);
  /// The ranks of a distributed run, or null on one process.
  Collective* ranks() const { return ranks_.get(); }
  /// Whether particle i is a copy of another rank's particle (its halo): read, never reported
  /// (probes, counts, output take this rank's own particles only).
  bool is_halo(std::size_t i) const { return !halo_.empty() && halo_[i] != 0; }
  /// Whether this rank reports particle i (counts, gathers, output): its own particles, and of
  /// the slots every rank keeps whole (BoundaryTreatment::slots_per_rank) rank 0's. Every
  /// particle on one process.
  bool is_own(std::size_t i) const {
    return !is_halo(i) && (!is_slot(i) || !ranks_ || ranks_->rank() == 0);
  }
  /// Whether particle i is a slot of a treatment whose slots every rank keeps whole.
  bool is_slot(std::size_t i) const {
    return !slot_boundary_.empty() && particles_.kind[i] != Kind::fluid &&
           slot_boundary_[static_cast<std::size_t>(particles_.body[i])] != 0;
  }
  /// This rank's own particles, as is_own counts them (all of them on one process).
  std::size_t owned_count() const;
  const Decomposition<D>& decomposition() const { return decomposition_; }
  /// How far from its region a rank holds copies of the others' particles: the support radius
  /// times the chain of neighbour sums one step makes (per evaluation of the rates, of which the
  /// scheme makes evaluations_per_step(): the fluid's sums, the treatments' reach behind their
  /// virtual particles (BoundaryTreatment::virtual_depth) and the eddy stress's sum; one more for
  /// the Shepard filter), plus dx; where the list is kept, plus twice its skin (a copy is held
  /// while the list holds: every particle within half a skin of where the halo was made).
  Real halo_width() const;
  /// How far from its region a rank computes the fluid's rates of its copies: as far as the
  /// step's chain reads rates of particles other than its own (an earlier evaluation's, the
  /// Shepard filter's densities), plus a support for the loads' corrected gradients. Beyond it a
  /// copy is read, never summed (its rates come with its record at the next step).
  Real rates_width() const;
  /// Collective: every rank's own particles into `whole` on rank 0 (null elsewhere), a
  /// simulation of the same case as laid (its particles in id order, never initialized): their
  /// fields, the rates and the scheme's state a checkpoint keeps, the crossing flags, the clock,
  /// the bodies' poses and loads and what their drivers keep. What is written of a distributed
  /// run (probes, series, snapshots, checkpoints) is written from it, as on one process.
  void gather(Simulation<D>* whole) const;
  /// Collective, as gather() but of what a sample reads and a step changes: every particle's
  /// position, velocity, density and pressure, the clock and the bodies (the rest of `whole`'s
  /// fields stay as they were, so snapshots and checkpoints take gather()).
  void gather_state(Simulation<D>* whole) const;
  /// What gather and gather_state copy besides the particles: the clock, the bodies' poses and
  /// loads, and what their drivers keep.
  void gather_clock_and_bodies(Simulation<D>* whole) const;

  /// Prepares the first step (neighbours, pressures, treatments' initial state). Call once after
  /// the particles are laid, or with restarted = true after the particles were read from a
  /// checkpoint and restore() was called (then the treatments keep the stored state).
  void initialize(bool restarted = false);
  /// Sets the clock after the particles were read from a checkpoint.
  void restore(double time, long long step);

  /// With a Verlet skin (Settings::neighbour_skin > 0) and no treatment that searches every
  /// step: the positions, in the current particle order, from which the neighbour list in use was
  /// built; empty when the list is rebuilt every step. A checkpoint keeps them so that a restart rebuilds the very same list
  /// (restore_neighbour_reference, before initialize(true)) and continues bit for bit.
  const std::vector<Vec<D>>& neighbour_reference() const { return x_ref_; }
  void restore_neighbour_reference(std::vector<Vec<D>> x_ref) { x_ref_ = std::move(x_ref); }
  /// Neighbour lists built since the start (the skin's effect: fewer than steps).
  long long neighbour_builds() const { return builds_; }

  /// Advances one time step (Settings::time_scheme). Particles may be changed between steps (a
  /// velocity damped, a body placed, particles added or removed): a scheme that carries the last
  /// step's rates then has them evaluated afresh at the state as it is, so the change is seen by
  /// the whole step.
  void step();

  /// The density rates of the last evaluation, indexed like the particles.
  const std::vector<Real>& density_rate() const { return drho_; }
  /// The time scheme (Settings::time_scheme) that step() takes.
  const TimeIntegrator<D>& time_scheme() const { return *scheme_; }
  TimeIntegrator<D>& time_scheme() { return *scheme_; }
  /// Whether a step starts from the rates of the previous one (the scheme's carries_rates()): a
  /// checkpoint then keeps them (acceleration(), density_rate(), every boundary's load) and a
  /// restart gives them back with restore_rates() before initialize(true), to continue bit for bit.
  bool carries_rates() const { return scheme_->carries_rates(); }
  void restore_rates(std::vector<Vec<D>> accel, std::vector<Real> drho, const std::vector<RigidLoad<D>>& loads);

  double time() const { return time_; }
  long long step_count() const { return step_; }
  double last_dt() const { return dt_; }
  /// Wall time spent in each phase of step() since the start (or the last reset_phase_times()).
  const PhaseTimes& phase_times() const { return phase_times_; }
  void reset_phase_times() { phase_times_ = PhaseTimes{}; }

  /// Empty while every fluid particle is finite and inside the domain; otherwise a message that
  /// names the particle, where and when. Checked after each step; the step sets it, the caller
  /// decides to stop.
  const std::optional<std::string>& failure() const { return failure_; }

  /// Fluid particles now inside a wall's or body's solid (signed distance > 0, a body's solid
  /// carried along with its pose): particles that went through a solid surface.
  std::size_t fluid_inside_walls() const;

  /// Wall crossings seen at every step, not only at sample instants (wall_crossings.cpp): after
  /// each step every fluid particle inside a solid is flagged, so a particle that goes through a
  /// thin part, or in and out between two samples, is still counted.
  /// Distinct fluid particles found inside boundary `body`'s solid at some step since the last
  /// reset_entered() (or since the start).
  std::size_t entered(std::int32_t body) const;
  /// The same over every boundary (a particle counted once).
  std::size_t entered() const;
  /// Starts a new counting interval for entered() (the case runner calls it after each sample).
  void reset_entered();
  /// Distinct fluid particles found inside any solid at any step of the run (restarts included).
  std::size_t ever_entered() const;
  /// The per-particle flags (indexed by particle id) behind the counts, for checkpoints: for each
  /// id, 0 if never inside; else 1 + 2 * (boundary + 1) when seen inside since the last reset, or
  /// 2 * (boundary + 1) when only before it. set_crossing_flags() takes them back.
  std::vector<std::int32_t> crossing_flags() const;
  void set_crossing_flags(const std::vector<std::int32_t>& flags);

 private:
  /// d2max: the largest squared distance of a particle from where the list was built, when the
  /// caller has it (velocity Verlet's kick), for the test of a kept list without a pass of its own.
  void rebuild_neighbours(std::optional<Real> d2max = std::nullopt);
  void check_body_overlap(std::int32_t body) const;  // add_body's check against the earlier boundaries
  bool keeps_neighbour_list() const;  // a skin, and no treatment that searches every step
  bool neighbour_list_holds(std::optional<Real> d2max) const;
  /// Since the list's build: the largest squared distance a particle has moved from x_ref_, the
  /// largest squared speed (a wall or body particle's its wall's, v_wall) and the fluid's.
  struct Motion {
    Real d2max = 0, v2max = 0, v2fluid = 0;
  };
  Motion motion_since_build() const;
  void finish_step();  // after time_ += dt: treatments, Shepard, pressures, checks
  void after_density_update(double t);  // every treatment's hook once the densities moved
  void build_neighbour_list(bool permute);
  void assign_roles();  // in_sums_, evolves_rho_, list_role_, the boundaries' members, in the current order
  /// The rates at time t. fluid_pressures_set: the caller has just made p = EOS(rho) for every
  /// fluid particle (a kick, in its own pass), so the pass that would make them is skipped.
  void evaluate_rates(double t, bool fluid_pressures_set = false);
  void fluid_rates();
  double stable_dt() const;
  double dt_from_maxima(Real vmax2, Real amax2) const;  // stable_dt's limits from the fluid's max |v|^2, |a|^2
  std::pair<Real, Real> fluid_maxima(std::size_t first, std::size_t end) const;  // those maxima over [first, end)
  double sound_dt(double vmax) const;  // dt <= cfl_sound h / (c0 + vmax)
  void shepard_filter();
  void check_state();  // after each step: every particle finite, the fluid in the domain, the crossing flags
  /// A hash of every particle's position, velocity and density (exact, in any order and for any
  /// number of threads): the state a step left, to tell whether it was changed before the next.
  std::uint64_t state_fingerprint() const;
  /// Rates carried from the last step that no longer describe the particles are evaluated again.
  void refresh_carried_rates();
  friend struct detail::StepAccess<D>;
  StageContext<D> context(Boundary<D>& b, double t);
  void body_reactions(Boundary<D>& b);
  void advance_drivers(double t0, double dt, bool final);
  /// Distributed run: every particle to the rank whose region holds it, the halo made afresh
  /// (simulation_distribution.cpp); `first`: at initialize, where every rank holds every particle.
  void exchange(bool first);
  /// Collective: whether every rank's list and halo hold through the coming step (each
  /// particle within half a skin of where the halo was made, |v| dt ahead).
  bool halo_holds() const;
  /// After exchange and the list's build: each rank asks the owner of each of its copies for it
  /// (by id), so that refresh_halo() sends each owner's particles into the copies' places.
  void route_halo();
  /// The copies' records afresh from their owners, into their places (no migration, no build).
  void refresh_halo();
  void rebalance(bool first);  // the decomposition cut anew where the work has drifted apart
  /// The largest of the fluid's |v|^2 and |a|^2 over the ranks (in place).
  void global_maxima(Real& v2, Real& a2) const;
  // A particle's record for another rank (simulation_distribution.cpp).
  detail::RecordLayout record_layout() const;
  void pack(std::size_t i, bool owned, const detail::RecordLayout& layout, std::vector<std::byte>& out) const;
  void unpack(const std::vector<std::byte>& bytes, const detail::RecordLayout& layout,
              const std::function<void(const detail::Record<D>&)>& take) const;

  Settings<D> settings_;
  Kernel<D> kernel_;
  ParticleSet<D> particles_;
  std::vector<Boundary<D>> boundaries_;
  NeighbourGrid<D> grid_;
  WorkSplit split_;  // every per-step particle loop's ranges, balanced at each list build
  WorkSplit::Stealing fluid_chunks_;  // the fluid sums' chunks over split_'s ranges

  // Work arrays, indexed like the particles.
  std::vector<Vec<D>> accel_;
  std::vector<Real> drho_;
  std::vector<std::uint8_t> in_sums_;       // neighbour takes part in the fluid's sums
  std::vector<std::uint8_t> evolves_rho_;   // density integrated in time
  std::vector<std::uint8_t> list_role_;     // NeighbourGrid::build_list's role of each particle
  std::vector<Real> p_rho2_;                // p / rho^2
  std::vector<Real> volume_;                // m / rho
  std::vector<Mat<D>> kgc_;                 // kernel gradient correction matrices L_i
  std::vector<Mat<D>> strain_;              // strain rate S_i (turbulence on)
  std::vector<Mat<D>> tau_rho2_;            // turbulent stress tau_i / rho_i^2 (turbulence on)
  std::vector<Vec<D>> wall_force_;          // fluid's force on each virtual particle of a body
  std::vector<std::shared_ptr<BodyDriver<D>>> drivers_;
  std::unique_ptr<TimeIntegrator<D>> scheme_;
  bool rates_ready_ = false;  // accel_, drho_ and the loads hold the last evaluation's rates
  std::uint64_t fingerprint_ = 0;  // state_fingerprint() of the state the last step (or initialize) left
  std::vector<Vec<D>> x_ref_;               // positions the list was built from (with a skin)
  PermuteScratch<D> permute_scratch_;       // the reorders' gather buffers, kept between builds
  long long builds_ = 0;
  // By particle id: the boundary a fluid particle was last found inside (+1; 0 = never), and
  // whether that happened since the last reset_entered().
  std::vector<std::int32_t> inside_body_;
  std::vector<std::uint8_t> inside_recent_;

  // Distributed run (distribute()): the ranks, their regions, which particles are halo copies
  // (indexed like the particles), and the step of the last cut.
  std::shared_ptr<Collective> ranks_;
  Decomposition<D> decomposition_;
  std::vector<std::uint8_t> halo_;
  std::vector<std::int32_t> halo_owner_;
  std::vector<std::uint8_t> slot_boundary_;  // by boundary: its slots kept whole on every rank (distribute)
  std::vector<std::uint8_t> rates_skipped_;  // a copy beyond rates_width(), at the last build  // each particle's owner at the exchange (this rank for its own)
  // The halo's routes (route_halo): by rank, this rank's own particles whose records it sends
  // there, and the places of the copies it receives from there, both in the receiver's order.
  std::vector<std::vector<std::uint32_t>> halo_send_, halo_recv_;
  bool halo_routed_ = false;  // the routes and x_ref_ are those of the last exchange
  long long cut_step_ = 0;
  static constexpr long long cut_interval = 50;  // steps between looks at the balance (rebalance)

  double time_ = 0, dt_ = 0;
  long long step_ = 0;
  bool initialized_ = false;
  std::optional<std::string> failure_;
  PhaseTimes phase_times_;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace sph
