#pragma once
/// The generalized wall boundary condition of Adami, Hu & Adams (2012), "A generalized wall
/// boundary condition for smoothed particle hydrodynamics", J Comput Phys 231:7057.
///
/// Dummy particles on the lattice inside the solid, as deep as the kernel support. Every stage a
/// dummy particle w takes its pressure from the fluid around it, with the hydrostatic and
/// wall-acceleration term that keeps a wall under still water at the right pressure (their eq 27):
///   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
/// its density from the EOS, and for no slip the velocity 2 v_wall - sum_f v_f W_wf / sum_f W_wf
/// (their eq 22). As in the other treatments the pressure is kept >= 0 so that a wall never pulls
/// fluid. The wall acceleration a_w is zero for fixed walls; on a body it is the rigid motion's
/// (RigidPose::acceleration_at, which the coupling sets from the body's last load).
///
/// The pressure alone lets a fluid particle be squeezed between the fluid above it and a dummy
/// particle below (the Wendland gradient vanishes at r -> 0): in the dam break fluid crept into
/// the floor beside the right wall after the surge (studies/near_wall/results.md, "Keeping the
/// fluid out of the pressure-only walls"). With
/// `contact` (our addition, off by default in the library) each dummy particle also pushes a fluid
/// particle closer to it than the lattice spacing with the contact form of Liu et al.'s soft
/// repulsive force (eq 15 less its value at dx, liu2012::contact_factor). A fluid particle at
/// rest on the wall is one spacing from the nearest dummy particle, so the spring is zero there
/// and the still-water pressure is Adami's. With `surface` the same law is taken on the distance to
/// the solid's surface instead (boundary/detail/surface_contact.hpp), which reaches round convex
/// edges and corners, where the nearest dummy particle is farther than dx/2 from the surface.
#include <sph/boundary/boundary_treatment.hpp>

namespace sph {

template <int D>
class GeneralizedWallBoundary final : public BoundaryTreatment<D> {
 public:
  /// `continuity_wall`: with no slip, the fluid's continuity sum takes the dummy particles at the
  /// wall's velocity and their no-slip velocity enters the viscous terms only (as TrixiParticles
  /// keeps it, in a separate wall-velocity field of its viscosity model); otherwise the no-slip
  /// velocity enters every term.
  GeneralizedWallBoundary(bool no_slip, WallContact contact, bool continuity_wall = false)
      : no_slip_(no_slip), contact_(contact), continuity_wall_(continuity_wall) {}
  std::string_view name() const override { return "generalized_wall"; }
  void lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings, std::int32_t body,
                     ParticleSet<D>& particles) override;
  bool in_fluid_sums(Kind k) const override { return k == Kind::ghost; }
  int virtual_depth() const override { return 1; }  // pressure and velocity extrapolated from the fluid (eq 27)
  void initialize(StageContext<D>& ctx) override { update_virtual(ctx); }
  void update_virtual(StageContext<D>& ctx) override;
  void add_fluid_forces(StageContext<D>& ctx) override;
  bool continuity_takes_wall_velocity() const override { return no_slip_ && continuity_wall_; }

 private:
  bool no_slip_;
  WallContact contact_;
  bool continuity_wall_;
};

extern template class GeneralizedWallBoundary<2>;
extern template class GeneralizedWallBoundary<3>;

}  // namespace sph
