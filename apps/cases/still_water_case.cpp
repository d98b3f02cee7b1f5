#include "cases/still_water_case.hpp"
#include "framework/energy_series.hpp"

#include <sph/geometry.hpp>
#include <sph/settle.hpp>

#include <iostream>

#include <cmath>

namespace sph::app {

CaseDefinition<2> still_water_case() {
  CaseDefinition<2> def;
  def.name = "still_water";
  def.description =
      "Still water in a closed tank (the dam break's column at rest): bottom pressure, wall crossings and "
      "near-wall pressure noise of a boundary treatment.";
  def.defaults.dx = 0.01;
  // One evaluation per step: every treatment's row of the sweep clean and the validation tests
  // within their bounds with it, at half the pair sums (docs/time_schemes.md, *Which scheme each
  // case ships with*).
  def.defaults.time_scheme = "velocity_verlet";
  def.defaults.c0 = 40;
  def.defaults.end_time = 2.0;
  def.defaults.snapshot_interval = 0.5;
  def.defaults.probe_interval = 1e-3;
  def.defaults.treatment.numbers["lj_strength"] = 5 * 9.81 * 0.6;
  def.defaults.probes = {{"bottom", {0.6, 0.0}, {0.0, 1.0}}};
  def.declare = [](ParameterSet& p) {
    p.declare_real("tank.length", 1.2, "m", "tank length (inner), filled with water", 0.01, 1e3);
    p.declare_real("tank.height", 0.8, "m", "tank height (inner; closed)", 0.01, 1e3);
    p.declare_real("water.depth", 0.6, "m", "water depth H", 0.001, 1e3);
    p.declare_choice("water.lattice", "square", {"square", "hexagonal"},
                     "how the water's particles are laid: the case's square lattice of spacing dx, or the "
                     "close (hexagonal) packing of the same density that water at rest settles into "
                     "(sph::fill_box_hexagonal)");
    p.declare_real("settle.time", 0, "s",
                   "simulated time the water settles with its velocities damped before the run's t = 0, so that the "
                   "initial square lattice rearranges first (0 = start from the lattice)", 0, 1e4);
    p.declare_real("settle.damping_rate", 1.5, "1/s",
                   "while settling, the fluid's velocities decay as exp(-rate t)", 0, 1e6);
  };
  def.prepare = [](Simulation<2>& sim, const ParameterSet& p) {
    const double time = p.real("settle.time");
    if (!(time > 0)) return;
    std::cerr << "[still_water] settling for " << time << " s (velocities damped at "
              << p.real("settle.damping_rate") << " 1/s)\n";
    const long long steps = settle<2>(sim, time, p.real("settle.damping_rate"));
    std::cerr << "[still_water] settled in " << steps << " steps; the run starts at t = 0 from there\n";
  };
  def.build = [](const ParameterSet& p) {
    Settings<2> s = settings_from<2>(p);
    s.wall_loads = true;  // the floor's load (walls.csv's floor_pressure) needs the wall particles' forces
    const Real L = Real(p.real("tank.length")), Ht = Real(p.real("tank.height")), H = Real(p.real("water.depth"));
    if (H > Ht) throw CaseError("water.depth = " + std::to_string(H) + " m exceeds tank.height");
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<2>(-margin, -margin);
    s.domain_hi = Vec<2>(L + margin, Ht + margin);
    auto sim = std::make_unique<Simulation<2>>(s);
    if (p.string("water.lattice") == "hexagonal") fill_box_hexagonal(sim->particles(), s, Vec<2>(0, 0), Vec<2>(L, H));
    else fill_box<2>(sim->particles(), s, Vec<2>(0, 0), Vec<2>(L, H));
    set_hydrostatic<2>(sim->particles(), s, H);
    sim->add_boundary("tank", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)),
                      box_tank<2>(Vec<2>(0, 0), Vec<2>(L, Ht), 3 * s.h()));
    return sim;
  };
  def.series = [](const ParameterSet& p) {
    const double dx = p.real("dx"), L = p.real("tank.length"), H = p.real("water.depth");
    const double rho0 = p.real("rho0"), g = -p.vector("gravity")[1];
    // floor_pressure: the load on the middle half of the floor (x in [L/4, 3L/4]), minus the sum of
    // the vertical forces the fluid puts on the wall particles below y = 0 there (every layer;
    // the pair reactions and any repulsive or contact force), over the length L/2 [Pa]. In still
    // water it is the column's weight per length, rho0 g H, whatever gap the treatment keeps
    // between the fluid and the floor, where a probe at a fixed height reads the column's level
    // as well (a column standing higher reads higher).
    TimeSeriesSpec<2> walls{"walls.csv", {"inside_walls", "near_wall_noise", "floor_pressure"}, [=](const Simulation<2>& sim) {
                              const auto& P = sim.particles();
                              const auto& f = sim.wall_force();
                              double floor = 0;
                              for (std::size_t i = 0; i < P.size() && i < f.size(); ++i)
                                if (P.kind[i] != Kind::fluid && P.x[i].y() < 0 && P.x[i].x() >= 0.25 * L &&
                                    P.x[i].x() < 0.75 * L)
                                  floor -= double(f[i].y());
                              double sum = 0;
                              std::size_t n = 0;
                              for (std::size_t i = 0; i < P.size(); ++i) {
                                if (P.kind[i] != Kind::fluid) continue;
                                const double x = P.x[i].x(), y = P.x[i].y();
                                if (std::min({x, L - x, y}) > 3 * dx) continue;
                                const double e = (P.p[i] - rho0 * g * (H - y)) / (rho0 * g * H);
                                sum += e * e;
                                ++n;
                              }
                              return std::vector<double>{double(sim.entered()),
                                                         n ? std::sqrt(sum / double(n)) : 0.0, floor / (0.5 * L)};
                            }};
    // Still water that stays still lets its kinetic energy decay after the start-up
    // (docs/reliability.md: 20 s of settled still water).
    return std::vector<TimeSeriesSpec<2>>{walls, kinetic_energy_series<2>()};
  };
  return def;
}

}  // namespace sph::app
