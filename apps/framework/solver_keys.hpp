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
  /// Treatments the case does not offer (refused at input, left out of the choices), and why
  /// (said in the key's description, so --help and the refusal's message say it).
  std::vector<std::string> unsupported_boundaries;
  std::string unsupported_why;
  bool kgc = true;        ///< kernel gradient correction
  bool kgc_walls = true;  ///< KGC also in fluid-wall pairs
  std::string time_scheme = "predictor_corrector";  ///< by name (sph/time_scheme.hpp); docs/time_schemes.md
  /// The case's defaults of the treatments' options (sph::boundary_treatment_options()), where
  /// they differ from the treatments' own: e.g. the water entry's body preset.
  TreatmentOptions treatment;
  std::vector<Probe> probes;
};

/// Declares: dx, h_over_dx, kernel, eos, rho0, c0, tait_gamma, gravity, viscosity, alpha, kgc,
/// kgc_min_determinant, density_diffusion, delta, shepard_interval, turbulence, turbulence_constant, sps_cs,
/// sps_ci, time_scheme, adaptive_dt, dt, cfl_*,
/// end_time, boundary, probes, probe_offset and output.*.
void declare_solver_keys(ParameterSet& params, int dimension, const SolverDefaults& defaults);

/// Settings from the declared keys (domain bounds are left to the case).
template <int D>
Settings<D> settings_from(const ParameterSet& params);

/// The options of the boundary treatments, every declared key (sph::boundary_treatment_options()).
TreatmentOptions treatment_options(const ParameterSet& params);

/// generalized_wall's walls carry pressure only and push nothing at contact: a case's derive
/// gives that treatment its contact spring (wall_contact = "on", zero for fluid at rest at the
/// spacing dx) unless its case file or --set says otherwise. Without it fluid entered the walls
/// after the impact in the 3D dam break, the obstacle and the water entry
/// (docs/boundary_treatments.md, *The sweep*); the 2D dam break sets it in its own defaults.
void derive_wall_contact(ParameterSet& params);

}  // namespace sph::app
