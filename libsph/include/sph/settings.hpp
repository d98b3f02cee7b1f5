#pragma once
/// Numerical settings of a simulation: a plain struct (no file format knows about it here; the
/// apps fill it from the case file).
#include <sph/eos.hpp>
#include <sph/kernel.hpp>
#include <sph/real.hpp>

#include <string>
#include <string_view>

namespace sph {

/// Density diffusion added to the continuity equation.
enum class DensityDiffusion {
  none,
  molteni,    ///< Molteni & Colagrossi (2009): delta h c0 sum psi_ij . grad W_ij V_j
  fourtakas,  ///< the same with the hydrostatic part of the density difference removed
              ///< (Fourtakas et al. 2019), so still water is not diffused towards uniform density
};

std::string_view diffusion_name(DensityDiffusion d);
DensityDiffusion parse_diffusion(std::string_view name);

/// Eddy-viscosity model of the momentum equation (sph/turbulence.hpp).
enum class Turbulence {
  off,
  mixing_length,  ///< Prandtl mixing length l = C dx: nu_t = (C dx)^2 |S| (Settings::turbulence_constant)
  sps,            ///< sub-particle-scale stress of Dalrymple & Rogers (2006): Smagorinsky nu_t = (Cs dx)^2 |S|
                  ///< plus the isotropic part 2/3 C_I dx^2 |S|^2 (Settings::sps_cs, sps_ci)
};

std::string_view turbulence_name(Turbulence t);
Turbulence parse_turbulence(std::string_view name);


template <int D>
struct Settings {
  Real dx = Real(0.01);             ///< initial particle spacing [m]
  Real h_over_dx = Real(1.33);      ///< smoothing length h = h_over_dx * dx
  KernelType kernel = KernelType::cubic_spline;
  EquationOfState eos{};            ///< rho0, c0, gamma
  Vec<D> gravity = Vec<D>::Unit(D - 1) * Real(-9.81);  ///< [m/s^2]
  Real viscosity = Real(1.0e-3);    ///< dynamic viscosity mu of the fluid [Pa s], Morris term of eq (6)
  Real alpha = Real(0.08);          ///< Monaghan artificial viscosity, linear term only (paper, sec. 2)
  /// Whether the artificial viscosity also acts between fluid and virtual (wall) particles. With
  /// mirrored (no-slip) wall velocities it is a wall friction of kinematic viscosity about
  /// alpha c0 h / 8 (0.01 m^2/s in the dam break at dx = 0.02 m, 10^4 times water's).
  bool wall_artificial_viscosity = true;
  /// Whether fluid in tension (p < 0, gauge) pulls on wall particles; every treatment keeps its
  /// own pressure >= 0. Off: in a fluid-virtual pair the fluid particle's pressure enters the
  /// momentum term as max(p_i, 0), so a wall only pushes. Off stops a splash particle in tension
  /// from being drawn into the obstacle's apex (obstacle case, dx = 0.04 m, contact repulsion),
  /// but it also cuts the real suction on a body: the water entry and a neutrally buoyant
  /// cylinder both do worse (studies/treatments/results.md, "Four readings of the soft
  /// repulsion", with the commands). So on by default.
  bool wall_tension = true;
  /// Sum the fluid's force on fixed walls too (Boundary::load), not only on bodies: the exact
  /// reaction of what their virtual particles add to the fluid, for load and conservation checks.
  bool wall_loads = false;
  bool kernel_gradient_correction = true;
  /// Whether the corrected gradient L_i grad W_ij is also used in the fluid's pairs with wall and
  /// body particles (continuity and momentum), or only between fluid particles, the wall pairs
  /// then taking the plain gradient (the reactions on bodies follow the same rule).
  bool kgc_walls = true;
  /// KGC falls back to the plain gradient where |det| of the uncorrected matrix is below this
  /// (free surface, sparse neighbourhoods); for a full neighbourhood det is about 1. At 0.3 the
  /// rows just under a free surface are corrected from a one-sided support and still water ends
  /// below hydrostatic, in 3D far more than in 2D; at 0.5 both are close to it (docs/design.md,
  /// "Kernel gradient correction").
  Real kgc_min_determinant = Real(0.5);
  DensityDiffusion diffusion = DensityDiffusion::none;
  Real delta = Real(0.1);           ///< density diffusion coefficient
  int shepard_interval = 0;         ///< re-initialise fluid density by Shepard every n steps (0 = off)
  /// Eddy viscosity added to the momentum equation (sph/turbulence.hpp); off by default.
  Turbulence turbulence = Turbulence::off;
  Real turbulence_constant = Real(0.1);  ///< mixing_length: l = turbulence_constant dx
  Real sps_cs = Real(0.12);              ///< sps: Smagorinsky constant Cs (Dalrymple & Rogers 2006, DualSPHysics)
  Real sps_ci = Real(0.0066);            ///< sps: isotropic constant C_I (Dalrymple & Rogers 2006, DualSPHysics)
  /// How a step advances the particles: a registered scheme's name (sph/time_scheme.hpp,
  /// time_scheme_names()). The paper's two-stage scheme by default: the one the cases were
  /// validated with, and the one that lets no particle through a wall in the dam break where the
  /// one-evaluation velocity Verlet does (docs/time_schemes.md).
  std::string time_scheme = "predictor_corrector";
  bool adaptive_dt = true;
  double dt = 1.0e-5;               ///< fixed time step [s] when adaptive_dt is false
  Real cfl_sound = Real(0.2);       ///< dt <= cfl_sound h / (c0 + |v|max)
  Real cfl_force = Real(0.25);      ///< dt <= cfl_force sqrt(h / |a|max)
  Real cfl_viscous = Real(0.125);   ///< dt <= cfl_viscous h^2 / nu
  int reorder_interval = 1;         ///< reorder particles by cell every n steps; a list kept over
                                    ///< steps (neighbour_skin) at its first build and at those of
                                    ///< its builds where 1/32 of the particles are out of cell
                                    ///< order; 0 = never
  /// Verlet skin of the neighbour list, as a fraction of the kernel's support radius 2h: the list
  /// holds the pairs closer than 2h (1 + skin) and is kept over the steps until a particle may
  /// have moved half the skin (Simulation::rebuild_neighbours). 0 rebuilds it every step.
  Real neighbour_skin = Real(0.1);
  /// A fluid particle outside [domain_lo, domain_hi] stops the run.
  Vec<D> domain_lo = Vec<D>::Constant(-1e30);
  Vec<D> domain_hi = Vec<D>::Constant(1e30);

  Real h() const { return h_over_dx * dx; }
  Real particle_volume() const {
    Real v = 1;
    for (int d = 0; d < D; ++d) v *= dx;
    return v;
  }
};

}  // namespace sph
