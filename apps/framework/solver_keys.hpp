#pragma once
/// The case keys every SPH case shares (numerics, output, run control), declared once, and their
/// translation into sph::Settings.
#include "framework/parameters.hpp"

#include <sph/boundary/registry.hpp>
#include <sph/settings.hpp>

namespace sph::app {

/// Case-specific defaults of the shared keys.
struct SolverDefaults {
  double dx = 0.01;
  double c0 = 40;
  double end_time = 1.0;
  double snapshot_interval = 0.05;
  std::vector<double> snapshot_times;  ///< extra snapshots (the paper's figure times)
  double probe_interval = 5e-4;
  std::string boundary = "dynamic";
  std::string slip = "no_slip";  ///< coupled_dynamic and generalized_wall: no_slip or free_slip
  std::string repulsion = "always";               ///< coupled_dynamic: always, approaching, contact or approaching_contact
  std::string virtual_pressure = "interpolated";  ///< coupled_dynamic: interpolated or hydrostatic
  bool kgc = true;        ///< kernel gradient correction
  bool kgc_walls = true;  ///< KGC also in fluid-wall pairs
  std::string wall_diffusion = "off";  ///< dynamic: density diffusion on the wall particles (off, on)
  std::string wall_contact = "off";    ///< generalized_wall: contact spring on fluid closer than dx (off, on)
  double lj_strength = 30;  ///< D of eq (10), of the order of the largest velocity squared
  std::vector<Probe> probes;
};

/// Declares: dx, h_over_dx, kernel, eos, rho0, c0, tait_gamma, gravity, viscosity, alpha, kgc,
/// kgc_min_determinant, density_diffusion, delta, shepard_interval, adaptive_dt, dt, cfl_*,
/// end_time, boundary, probes, probe_offset and output.*.
void declare_solver_keys(ParameterSet& params, int dimension, const SolverDefaults& defaults);

/// Settings from the declared keys (domain bounds are left to the case).
template <int D>
Settings<D> settings_from(const ParameterSet& params);

/// The options of the boundary treatments (interpolation, slip, lj_strength).
TreatmentOptions treatment_options(const ParameterSet& params);

}  // namespace sph::app
