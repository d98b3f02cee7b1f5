#pragma once
/// The solid boundary treatment (SBT) interface: a strategy the time step calls, one instance per
/// wall or body. The fluid-fluid equations never branch on the treatment; each treatment owns the
/// fields of its virtual particles and its own fluid-wall terms (docs/design.md, "Boundary treatments").
///
/// Once per step, before the neighbour search: before_neighbour_search(), for treatments whose
/// virtual particles follow the fluid (ghost_mirror regenerates its mirror images there).
///
/// Order of calls in every stage of a step (see Simulation::evaluate_rates):
///   1. update_virtual():   set density / pressure / velocity of its virtual particles from the
///                          fluid (ghost interpolation, mirroring, EOS of dynamic particles);
///   2. the fluid's continuity and momentum sums, where the treatment's virtual particles whose
///      kind takes part (in_fluid_sums) act as neighbours with their own rho, p, v, m;
///   3. add_fluid_forces(): extra forces on fluid particles (repulsive forces, eqs 10, 15);
///   4. density_rates():    d rho/dt of its own particles when their density evolves (dynamic).
#include <sph/fluid_neighbours.hpp>
#include <sph/kernel.hpp>
#include <sph/neighbour_grid.hpp>
#include <sph/particles.hpp>
#include <sph/rigid_motion.hpp>
#include <sph/settings.hpp>
#include <sph/work_split.hpp>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace sph {

/// The wall contact a treatment may add to its pressure's push (treatment option wall_contact):
/// none, the spring of each wall particle (boundary/detail/contact_spring.hpp), or the same law on
/// the distance to the solid's surface (boundary/detail/surface_contact.hpp).
enum class WallContact { off, particles, surface };

/// Geometry of a solid (wall or body) in D dimensions: the signed distance to its surface,
/// positive inside the solid, and the box that contains the part of the solid to be filled.
template <int D>
struct SolidGeometry;

/// What a treatment may read and write during one stage.
template <int D>
struct StageContext {
  ParticleSet<D>& particles;
  const NeighbourGrid<D>& neighbours;
  const Kernel<D>& kernel;
  const Settings<D>& settings;
  std::vector<Vec<D>>& acceleration;  ///< dv/dt of every particle
  std::vector<Real>& density_rate;    ///< drho/dt of every particle
  /// Force the fluid puts on each virtual particle: a treatment that adds forces on the fluid
  /// (add_fluid_forces) subtracts m_i a from its own particle's entry, so a body's load is the
  /// exact reaction.
  std::vector<Vec<D>>& wall_force;
  std::span<const std::uint32_t> members;  ///< indices of this boundary's particles (current order)
  /// The fluid neighbours of each member (of(k) for members[k]) and the members' split for the
  /// threads; like `neighbours`, stale in before_neighbour_search.
  const FluidNeighbours<D>& fluid_neighbours;
  /// The step's split of all the particles for the threads (range(particles.size())), which
  /// every per-particle loop of a step takes: a loop that writes fluid particles' entries takes
  /// it too, so that each core writes the particles it owns in the other loops.
  const WorkSplit& particle_split;
  double time;
  /// The body's current pose and the pose it had when its particles were laid (both null for a
  /// fixed wall): a treatment that keeps geometry of its own maps it with
  /// pose->to_lab(initial_pose->to_body(x)).
  const RigidPose<D>* pose = nullptr;
  const RigidPose<D>* initial_pose = nullptr;
  /// Over several ranks, each particle's halo flag (1: a copy of another rank's particle), empty
  /// on one process: a load counts the fluid this rank owns (BoundaryTreatment::slots_per_rank).
  std::span<const std::uint8_t> halo = {};
  /// The solid as laid (SolidGeometry: lab frame, at the initial pose for a body), or null; a
  /// body laid from your own particles has no signed distance.
  const SolidGeometry<D>* solid = nullptr;
};


template <int D>
class BoundaryTreatment {
 public:
  virtual ~BoundaryTreatment() = default;
  virtual std::string_view name() const = 0;

  /// Lays this treatment's virtual particles for the solid into `particles`, owned by `body`.
  virtual void lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                             std::int32_t body, ParticleSet<D>& particles) = 0;

  /// Whether virtual particles of kind k are neighbours in the fluid's continuity and momentum
  /// sums (eqs 5, 6).
  virtual bool in_fluid_sums(Kind k) const = 0;
  /// Whether this treatment's particles of kind k read neighbours other than fluid particles
  /// from the neighbour list (coupled_dynamic's ghosts read their body's repulsive particles).
  /// The other virtual particles' lists hold their fluid neighbours alone: what every treatment
  /// reads of them (StageContext::fluid_neighbours), and in 3D a wall particle's wall neighbours
  /// would be most of its list.
  virtual bool lists_every_neighbour(Kind /*k*/) const { return false; }
  /// Whether the density of this treatment's particles is integrated in time (from density_rates).
  virtual bool evolves_density() const { return false; }
  /// Whether a fluid particle's tension (p < 0) may enter its pair terms with this treatment's
  /// particles (when Settings::wall_tension allows it at all). A treatment whose particles are
  /// images of the fluid says no: an image of a particle in tension would draw it across the wall.
  virtual bool fluid_tension_enters() const { return true; }
  /// Whether the fluid's continuity sum (eq 5) takes this treatment's particles at the wall's own
  /// velocity (ParticleSet::v_wall) instead of the velocity update_virtual() gave them; that one
  /// (a no-slip extrapolation) then enters the viscous terms only.
  virtual bool continuity_takes_wall_velocity() const { return false; }

  /// Once per step (and once in Simulation::initialize), after any reordering of the particles
  /// and before the neighbour search: the place to move virtual particles that follow the fluid.
  /// ctx.neighbours is stale here and must not be read.
  virtual void before_neighbour_search(StageContext<D>& /*ctx*/) {}
  /// Whether the neighbour list must be rebuilt every step for this treatment on a fixed wall
  /// (on_body false) or on a rigid body (true): true where its particles may move between two
  /// searches by more than the skin's test can bound (Simulation::neighbour_list_holds bounds
  /// the motion by the fluid's and the walls' speeds). Otherwise a list with a skin
  /// (Settings::neighbour_skin) is kept over steps.
  virtual bool searches_every_step(bool /*on_body*/) const { return false; }
  /// Whether the treatment runs over several ranks (Simulation::distribute): its virtual
  /// particles keep no state beyond their fields, so a rank may hold any of them as its own or
  /// as a halo copy.
  virtual bool runs_distributed() const { return true; }
  /// Whether its particles are slots that each rank fills anew for the fluid it holds (its own
  /// particles and its copies) rather than particles of a place: over several ranks every rank
  /// then keeps the whole set of them, none is sent or copied, a load counts only their pairs
  /// with the rank's own fluid (StageContext::halo), and rank 0's are the ones gathered.
  virtual bool slots_per_rank() const { return false; }
  /// How many neighbour sums deep update_virtual() reaches into the fluid: 0 where a virtual
  /// particle's fields come from its own state (an EOS of its own density, or not in the sums at
  /// all), 1 where they are taken from its fluid neighbours, 2 where from particles that were
  /// themselves filled from the fluid. A distributed run's halo is that deep plus one for the
  /// fluid's own sums, per evaluation (Simulation::halo_width); too low a figure would make
  /// the ranks' results part from one process's, which the MPI tests compare.
  virtual int virtual_depth() const = 0;
  /// Once, after every particle is laid and the fluid has its initial state.
  virtual void initialize(StageContext<D>& /*ctx*/) {}
  virtual void update_virtual(StageContext<D>& /*ctx*/) {}
  virtual void add_fluid_forces(StageContext<D>& /*ctx*/) {}
  virtual void density_rates(StageContext<D>& /*ctx*/) {}
  /// Called after the integrator updated densities, e.g. to clamp them. Only the treatment's own
  /// particles' densities may change here: the fluid's pressures are made from the fluid's
  /// densities as the integrator leaves them.
  virtual void after_density_update(StageContext<D>& /*ctx*/) {}
};

}  // namespace sph
