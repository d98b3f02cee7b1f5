#pragma once
/// The coupled dynamic solid boundary treatment of Liu, Shao & Chang (2012), section 4.
///
/// Two kinds of virtual particles: one line of repulsive particles on the boundary (spacing dx)
/// and ghost particles on the lattice inside the solid, as deep as the kernel support, laid once
/// and never moved relative to the solid. Every stage:
///   1. repulsive particles take density and velocity from their fluid neighbours,
///   2. ghosts from their fluid and repulsive neighbours,
/// by the Shepard filter (eq 21) or MLS (eqs 22-24); pressure follows from the EOS; the velocity
/// shown to the fluid is the interpolated one mirrored about the wall's own velocity (no slip:
/// v = 2 v_wall - v_interp, eq 20 for a fixed wall; free slip mirrors the normal part only). A
/// virtual particle with nothing to interpolate from gets rho0 and the wall velocity. Both kinds
/// then enter the fluid's continuity and momentum sums, and the repulsive particles push
/// approaching fluid away with the soft force of eqs (15)-(18).
///
/// Placement: the repulsive line is the solid's surface moved `repulsive_depth` (default dx/2)
/// into the solid, so that it stands one spacing dx from the first row of fluid, which the
/// lattice puts dx/2 from the surface; ghosts fill depths from repulsive_depth + dx/2 to the
/// support depth. (On the surface itself the repulsive force at dx/2 would be ~100 g.)
#include <sph/boundary/boundary_treatment.hpp>
#include <sph/boundary/detail/interpolation.hpp>

#include <vector>

namespace sph {

enum class Slip { no_slip, free_slip };
enum class Repulsion { always, approaching, contact, approaching_contact };

template <int D>
class CoupledDynamicBoundary final : public BoundaryTreatment<D> {
 public:
  struct Options {
    Interpolation interpolation = Interpolation::mls;
    Slip slip = Slip::no_slip;
    Real repulsive_depth_dx = Real(0.5);  ///< depth of the repulsive line below the surface [dx]
    Real repulsion_scale = 1;             ///< factor on eq (15) (1 = the paper; 0 switches it off)
    /// Which fluid neighbours eq (15) acts on (option `repulsion`):
    ///  - always: every neighbour closer than 1.5 dx, as the paper writes it. At rest the first row
    ///    of fluid, one spacing dx from the line, feels 0.01 c^2 chi(dx) f / dx (13 g at dx = 2 cm,
    ///    c0 = 40; 1/dx, so 109 g at 2.5 mm): it carries part of the fluid's weight and holds a gap.
    ///  - approaching: only fluid approaching the repulsive particle ((v_i - v_wall) . x_ij < 0),
    ///    one reading of the paper's words ("a repulsive force on fluid particles approaching solid
    ///    boundaries"). Nothing at rest, but it is a ratchet, not a spring: a particle pushed slowly
    ///    by the fluid behind it creeps in (it let fluid into the tank's floor in the water entry
    ///    at dx = 2.5 mm: docs/water_entry.md, "Why `approaching` was replaced").
    ///  - contact: eq (15) less its value at the lattice spacing dx, on every neighbour closer than
    ///    dx, so that a particle at the spacing of the initial lattice feels nothing and one pushed
    ///    closer meets a force that grows like 1/r (a conservative, velocity-free spring).
    ///  - approaching_contact: eq (15) on approaching fluid, the contact force on the rest, so that
    ///    what creeps in under the approaching rule meets the spring.
    Repulsion repulsion = Repulsion::always;
    /// Pressure of the virtual particles from their fluid neighbours' pressures carried
    /// hydrostatically to them, p_v = sum_f W_vf (p_f + rho_f g . (x_v - x_f)) / sum_f W_vf (the
    /// wall pressure of Adami et al. 2012 for a wall at rest), density from the EOS, instead of the
    /// density by eq (19). Option `pressure = "hydrostatic"`. On a moving body g becomes g - a_v,
    /// a_v the rigid motion's acceleration at the particle. On a cylinder held still at mid-depth
    /// the load rings far less than with eq (19)'s pressure (docs/water_entry.md, "The hydrostatic
    /// virtual pressure alone").
    bool hydrostatic_pressure = false;
    /// The fluid's continuity sum (eq 5) takes the virtual particles at the wall's own velocity and
    /// their mirrored velocity (eq 20, or its free-slip form) enters the viscous terms only (option
    /// `continuity_velocity = "wall"`, as for generalized_wall). With the no-slip velocity in eq (5)
    /// fluid running along a wall into a corner sees the other wall's virtual particles move against
    /// it and its density falls there (studies/resolution/results.md, "The coupled treatment near
    /// the floor").
    bool continuity_wall = false;
  };
  explicit CoupledDynamicBoundary(const Options& options) : options_(options) {}

  std::string_view name() const override { return "coupled_dynamic"; }
  void lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings, std::int32_t body,
                     ParticleSet<D>& particles) override;
  bool in_fluid_sums(Kind k) const override { return k == Kind::repulsive || k == Kind::ghost; }
  /// The ghosts interpolate from the fluid and their body's repulsive particles (section 4).
  bool lists_every_neighbour(Kind k) const override { return k == Kind::ghost; }
  int virtual_depth() const override { return 2; }  // ghosts from the fluid and the repulsive line, itself from the fluid
  void initialize(StageContext<D>& ctx) override { update_virtual(ctx); }
  void update_virtual(StageContext<D>& ctx) override;
  void add_fluid_forces(StageContext<D>& ctx) override;
  bool continuity_takes_wall_velocity() const override { return options_.continuity_wall; }

 private:
  void interpolate_kind(StageContext<D>& ctx, Kind kind);
  Options options_;
  std::vector<Vec<D>> v_fluid_;  ///< interpolated (unmirrored) fluid velocity per particle index
};

extern template class CoupledDynamicBoundary<2>;
extern template class CoupledDynamicBoundary<3>;

}  // namespace sph
