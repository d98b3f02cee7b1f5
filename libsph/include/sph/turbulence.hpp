#pragma once
/// Eddy viscosity of the momentum equation: the strain rate S of each fluid particle from its
/// neighbours, and from it the turbulent stress tau_i / rho_i^2 that the fluid's momentum sum
/// takes as sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij (Settings::turbulence).
///
/// Both models share one stress (Dalrymple & Rogers 2006, eq 12 with the k term absorbed as
/// DualSPHysics does):
///   tau_ab / rho = 2 nu_t S_ab - 2/3 nu_t S_kk delta_ab - 2/3 C_I dx^2 |S|^2 delta_ab,
///   |S| = sqrt(2 S_ab S_ab),
/// - `sps`: the Smagorinsky eddy viscosity nu_t = (Cs dx)^2 |S|, Cs = Settings::sps_cs,
///   C_I = Settings::sps_ci (0.12 and 0.0066, the values of Dalrymple & Rogers and DualSPHysics);
/// - `mixing_length`: Prandtl's mixing length tied to the particle spacing, l = C dx,
///   nu_t = l^2 |S|: for the RANS model of Liu, Shao & Chang 2012, section 2, whose form the
///   paper leaves to its ref. [12] (Yang & Peng 2010, not at hand); Prandtl's mixing length is the
///   simplest RANS closure, and with l = C dx it has the Smagorinsky form of the SPS model, with
///   C = Settings::turbulence_constant and C_I = 0. It takes the same tensor form rather than a
///   Morris-type laminar term with nu_i + nu_j: the tensor form is the divergence of a stress
///   and conserves linear momentum pair by pair, it is exact for a variable nu_t (the Morris
///   form assumes nu constant across the support), and the two models then share one code path.
///
/// The strain rate is the symmetric part of the SPH velocity gradient
///   (grad v)_i = sum_j V_j (v_j - v_i) (x) grad_i W_ij,
/// with L_i grad_i W_ij where the kernel gradient correction is on (Settings::kgc_walls deciding
/// for the pairs with wall particles, as in the fluid's sums), so it is exact for a linear
/// velocity field wherever the correction is.
///
/// Near walls: every particle that enters the fluid's sums enters S with its velocity v, the one
/// the treatment gives it for the viscous term (dynamic and repulsive_lj: the wall's velocity;
/// coupled_dynamic's ghosts: the velocity interpolated from the fluid, with free or no slip;
/// generalized_wall: 2 v_wall - the fluid's Shepard average with no slip, v_wall with free slip;
/// ghost_mirror: the mirrored velocity of eq (12)). Not the wall velocity that some treatments
/// put into the continuity equation instead (BoundaryTreatment::continuity_takes_wall_velocity):
/// S is a viscous quantity, and the no-slip velocity is what carries the wall's shear into it.
/// Wall and body particles carry the stress of the fluid particle they meet (tau_j = tau_i in the
/// pair: a stress of zero normal gradient at the wall, as the walls carry the fluid's pressure):
/// a uniform stress then sums to no force over a support cut by a wall. With tau_j = 0 instead,
/// the stress's isotropic part (the 2/3 C_I dx^2 |S|^2 of sps, a pressure) and its normal
/// components had nothing to balance them behind the wall and pushed the fluid into it. The
/// body reactions take the same pair term, so a body's load stays the exact
/// reaction.
///
/// The divergence takes the plain kernel gradient even with the correction on: the pair term is
/// then antisymmetric and the model conserves the fluid's linear momentum exactly.
#include <sph/kernel.hpp>
#include <sph/neighbour_grid.hpp>
#include <sph/particles.hpp>
#include <sph/real.hpp>
#include <sph/settings.hpp>
#include <sph/work_split.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace sph {

/// |S| = sqrt(2 S_ab S_ab) of a symmetric strain-rate tensor.
template <int D>
inline Real strain_magnitude(const Mat<D>& S) {
  return std::sqrt(2 * S.squaredNorm());
}

/// The model's eddy viscosity nu_t [m^2/s] at strain-rate magnitude |S| (0 with the model off).
template <int D>
inline Real eddy_viscosity(const Settings<D>& s, Real strain_rate) {
  Real c = 0;
  if (s.turbulence == Turbulence::mixing_length) c = s.turbulence_constant;
  if (s.turbulence == Turbulence::sps) c = s.sps_cs;
  const Real l = c * s.dx;
  return l * l * strain_rate;
}

/// tau / rho of the strain rate S (the header's formula).
template <int D>
inline Mat<D> stress_over_density(const Settings<D>& s, const Mat<D>& S) {
  const Real magnitude = strain_magnitude<D>(S);
  const Real nu_t = eddy_viscosity<D>(s, magnitude);
  const Real ci = s.turbulence == Turbulence::sps ? s.sps_ci : Real(0);
  const Real isotropic =
      Real(2) / 3 * (nu_t * S.trace() + ci * s.dx * s.dx * magnitude * magnitude);
  return 2 * nu_t * S - isotropic * Mat<D>::Identity();
}

/// For every fluid particle i (over split's ranges, chunks of which a finished thread takes from a
/// slower one; each i computed by one thread: the same bits for any thread count): its strain
/// rate S_i into strain and tau_i / rho_i^2 into tau_rho2; the other particles get zeros. volume
/// holds m / rho of every particle, in_sums which particles enter the fluid's sums (Simulation's
/// flags). chunks is prepared here; the pass records no time into split (the fluid sums do).
template <int D>
void turbulent_stress(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                      const Settings<D>& settings, const WorkSplit& split, WorkSplit::Stealing& chunks,
                      const std::vector<std::uint8_t>& in_sums, const std::vector<Real>& volume,
                      std::vector<Mat<D>>& strain, std::vector<Mat<D>>& tau_rho2);

}  // namespace sph
