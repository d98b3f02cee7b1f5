#include "framework/solver_keys.hpp"

#include <sph/boundary/registry.hpp>
#include <sph/time_scheme.hpp>

#include <algorithm>

namespace sph::app {

void declare_solver_keys(ParameterSet& p, int dimension, const SolverDefaults& d) {
  p.declare_real("dx", d.dx, "m", "initial particle spacing", 1e-4, 1.0);
  p.declare_real("h_over_dx", 1.33, "", "smoothing length h in units of dx (1.2-1.33 is usual)", 0.5, 3.0);
  p.declare_choice("kernel", "wendland_c2", {"cubic_spline", "wendland_c2"},
                   "smoothing kernel (support radius 2h)");
  p.declare_choice("eos", "linear", {"linear", "tait"},
                   "equation of state: linear p = c0^2 (rho - rho0) (paper eq 7) or Tait, gamma = tait_gamma");
  p.declare_real("rho0", 1000, "kg/m^3", "reference density of the fluid", 1, 1e5);
  p.declare_real("c0", d.c0, "m/s", "numerical sound speed (see eq 9 for choosing it)", 0.1, 1e4);
  p.declare_real("tait_gamma", 7, "", "exponent of the Tait equation of state", 1, 10);
  std::vector<double> g(static_cast<std::size_t>(dimension), 0.0);
  g.back() = -9.81;
  p.declare_vector("gravity", g, "m/s^2", "gravitational acceleration", static_cast<std::size_t>(dimension));
  p.declare_real("viscosity", 1e-3, "Pa s", "dynamic viscosity of the fluid (Morris term of eq 6)", 0, 1e3);
  p.declare_real("alpha", 0.08, "", "artificial viscosity, linear term (paper section 2: 0.05-0.1)", 0, 10);
  p.declare_bool("wall_artificial_viscosity", true,
                 "artificial viscosity also between fluid and wall particles (with no-slip walls it acts as friction)");
  p.declare_bool("wall_tension", true,
                 "fluid in tension (p < 0) pulls on wall particles (false: a wall only pushes, the fluid's own p enters fluid-wall pairs as max(p, 0))");
  p.declare_bool("kgc", d.kgc, "kernel gradient correction of the pressure and continuity terms (the paper uses it)");
  p.declare_bool("kgc_walls", d.kgc_walls,
                 "kgc also in the fluid's pairs with wall and body particles (false: between fluid particles only)");
  p.declare_real("kgc_min_determinant", 0.5, "",
                 "KGC falls back to the plain gradient where the correction matrix's determinant is smaller", 0, 1);
  p.declare_choice("density_diffusion", "fourtakas", {"none", "molteni", "fourtakas"},
                   "density diffusion in the continuity equation (delta-SPH; fourtakas removes the hydrostatic part)");
  p.declare_real("delta", 0.1, "", "density diffusion coefficient", 0, 1);
  p.declare_choice("turbulence", "off", {"off", "mixing_length", "sps"},
                   "eddy viscosity in the momentum equation: mixing_length (Prandtl mixing length l = "
                   "turbulence_constant dx, nu_t = l^2 |S|, for the paper's RANS model of its section 2, whose form "
                   "the paper leaves to its ref. 12, Yang & Peng 2010) or sps "
                   "(the sub-particle-scale stress of Dalrymple & Rogers 2006, as in DualSPHysics); "
                   "|S| from the (corrected) velocity gradient (docs/design.md, Turbulence)");
  p.declare_real("turbulence_constant", 0.1, "",
                 "turbulence = mixing_length: the mixing length in units of dx, l = C dx "
                 "(0.1, at the low end of the usual Smagorinsky-type range 0.1-0.2; the paper gives no value)",
                 0, 10);
  p.declare_real("sps_cs", 0.12, "",
                 "turbulence = sps: Smagorinsky constant Cs, nu_t = (Cs dx)^2 |S| (0.12: Dalrymple & Rogers 2006, "
                 "DualSPHysics)", 0, 10);
  p.declare_real("sps_ci", 0.0066, "",
                 "turbulence = sps: isotropic constant C_I of the SPS stress, 2/3 C_I dx^2 |S|^2 "
                 "(0.0066: Dalrymple & Rogers 2006, DualSPHysics)", 0, 10);
  p.declare_integer("shepard_interval", 0, "steps", "Shepard density filter every n steps (0 = off)", 0, 1000000);
  std::string schemes = "time integration:";
  for (const auto& t : time_schemes()) schemes += " " + t.name + " (" + t.description + ");";
  schemes.back() = ' ';
  schemes += "(docs/time_schemes.md)";
  p.declare_choice("time_scheme", d.time_scheme, time_scheme_names(), schemes);
  p.declare_bool("adaptive_dt", true, "adaptive time step (CFL, force and viscous limits) instead of dt");
  p.declare_real("dt", 1e-5, "s", "fixed time step when adaptive_dt = false (the paper: 1e-5 s)", 1e-9, 1);
  p.declare_real("cfl_sound", 0.2, "", "dt <= cfl_sound h / (c0 + |v|max)", 1e-3, 1);
  p.declare_real("cfl_force", 0.25, "", "dt <= cfl_force sqrt(h / |a|max)", 1e-3, 1);
  p.declare_real("cfl_viscous", 0.125, "", "dt <= cfl_viscous h^2 / nu", 1e-3, 1);
  p.declare_real("neighbour_skin", 0.1, "",
                 "Verlet skin of the neighbour list, a fraction of the support radius 2h: the list is kept over steps "
                 "until a particle may have moved half of it (0 = rebuilt every step)", 0, 1);
  p.declare_real("end_time", d.end_time, "s", "simulated time at which the run stops", 0, 1e6);
  std::vector<std::string> offered;
  for (auto& name : boundary_treatment_names(dimension))
    if (std::find(d.unsupported_boundaries.begin(), d.unsupported_boundaries.end(), name) == d.unsupported_boundaries.end())
      offered.push_back(name);
  std::string description = "solid boundary treatment of the walls";
  if (!d.unsupported_boundaries.empty()) {
    description += " (not offered here:";
    for (const auto& name : d.unsupported_boundaries) description += " " + name;
    description += ", " + d.unsupported_why + ")";
  }
  p.declare_choice("boundary", d.boundary, offered, description);
  // The treatments' options, as each treatment declares them (sph/boundary/registry.hpp), with
  // the case's own defaults where it sets one (SolverDefaults::treatment).
  for (const auto& o : boundary_treatment_options()) {
    std::string users;
    for (const auto& t : o.treatments) users += (users.empty() ? "" : ", ") + t;
    const std::string description = users + ": " + o.description;
    if (o.is_word()) {
      const auto it = d.treatment.words.find(o.key);
      p.declare_choice(o.key, it == d.treatment.words.end() ? o.default_word : it->second, o.choices, description);
    } else {
      const auto it = d.treatment.numbers.find(o.key);
      p.declare_real(o.key, it == d.treatment.numbers.end() ? o.default_number : it->second, o.unit, description,
                     o.min, o.max);
    }
  }
  p.declare_probes("probes", d.probes, "m",
                   "pressure probes: list of { name, at = [x, y], normal = [nx, ny] (optional, into the fluid), size = face length "
                   "(optional, 2D: the mean over a sensor face that long, across the normal) }, "
                   "one column of probes.csv each, in this order");
  p.declare_real("probe_offset", 1.5, "dx",
                 "a probe with a normal reads the pressure this far inside the fluid from its wall point", 0, 10);
  p.declare_real("output.snapshot_interval", d.snapshot_interval, "s",
                 "simulated time between particle snapshots (0 = only output.snapshot_times)", 0, 1e6);
  p.declare_vector("output.snapshot_times", d.snapshot_times, "s", "extra snapshot times (the paper's figures)", 0, 0, 1e6);
  p.declare_real("output.probe_interval", d.probe_interval, "s", "simulated time between probe samples", 0, 1e6);
  p.declare_real("output.checkpoint_interval", 0.1, "s", "simulated time between checkpoints", 1e-6, 1e6);
  p.declare_real("output.progress_interval", 5, "s", "wall-clock seconds between progress lines", 0.1, 1e6);
  p.declare_bool("output.figures", true, "write PNG figures at the end (needs python3-matplotlib)");
}

template <int D>
Settings<D> settings_from(const ParameterSet& p) {
  Settings<D> s;
  s.dx = Real(p.real("dx"));
  s.h_over_dx = Real(p.real("h_over_dx"));
  s.kernel = parse_kernel(p.string("kernel"));
  s.eos.type = parse_eos(p.string("eos"));
  s.eos.rho0 = Real(p.real("rho0"));
  s.eos.c0 = Real(p.real("c0"));
  s.eos.gamma = Real(p.real("tait_gamma"));
  const auto& g = p.vector("gravity");
  for (int k = 0; k < D; ++k) s.gravity[k] = Real(g[static_cast<std::size_t>(k)]);
  s.viscosity = Real(p.real("viscosity"));
  s.alpha = Real(p.real("alpha"));
  s.wall_artificial_viscosity = p.boolean("wall_artificial_viscosity");
  s.wall_tension = p.boolean("wall_tension");
  s.kernel_gradient_correction = p.boolean("kgc");
  s.kgc_walls = p.boolean("kgc_walls");
  s.kgc_min_determinant = Real(p.real("kgc_min_determinant"));
  s.diffusion = parse_diffusion(p.string("density_diffusion"));
  s.delta = Real(p.real("delta"));
  s.shepard_interval = static_cast<int>(p.integer("shepard_interval"));
  s.turbulence = parse_turbulence(p.string("turbulence"));
  s.turbulence_constant = Real(p.real("turbulence_constant"));
  s.sps_cs = Real(p.real("sps_cs"));
  s.sps_ci = Real(p.real("sps_ci"));
  s.time_scheme = p.string("time_scheme");
  s.adaptive_dt = p.boolean("adaptive_dt");
  s.dt = p.real("dt");
  s.cfl_sound = Real(p.real("cfl_sound"));
  s.cfl_force = Real(p.real("cfl_force"));
  s.cfl_viscous = Real(p.real("cfl_viscous"));
  s.neighbour_skin = Real(p.real("neighbour_skin"));
  return s;
}

TreatmentOptions treatment_options(const ParameterSet& p) {
  TreatmentOptions o;
  for (const auto& option : boundary_treatment_options()) {
    if (option.is_word()) o.words[option.key] = p.string(option.key);
    else o.numbers[option.key] = p.real(option.key);
  }
  return o;
}

template Settings<2> settings_from<2>(const ParameterSet&);
template Settings<3> settings_from<3>(const ParameterSet&);

void derive_wall_contact(ParameterSet& params) {
  if (params.string("boundary") == "generalized_wall") params.derive_default("wall_contact", std::string("on"));
}

}  // namespace sph::app
