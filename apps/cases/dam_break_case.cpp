#include "cases/dam_break_case.hpp"
#include "framework/energy_series.hpp"

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/probes.hpp>

#include <algorithm>
#include <sstream>

namespace sph::app {

CaseDefinition<2> dam_break_case() {
  CaseDefinition<2> def;
  def.name = "dam_break";
  def.description =
      "Dam break against a vertical wall (Liu, Shao & Chang 2012, sec. 5.1): pressure at P1, P2 on the "
      "right wall against Buchner (2002).";
  def.defaults.dx = 0.01;
  def.defaults.c0 = 40;
  def.defaults.end_time = 2.5;
  def.defaults.snapshot_interval = 0.05;
  def.defaults.treatment.numbers["lj_strength"] = 5 * 9.81 * 0.6;  // 5 g H (docs/design.md)
  // The fixed-wall default: Adami et al.'s generalized wall without the kernel gradient correction.
  // With KGC on, every pressure-carrying treatment reads the wall far below the converged solution
  // near the floor after the surge and generalized_wall lets fluid into the floor; without it
  // generalized_wall is leak-free at dx = 0.02 m, its floor carries the water column above it and
  // the wall pressure grows toward the floor (docs/boundary_treatments.md, "Why these defaults";
  // the runs: studies/near_wall/results.md, "Near the floor after the surge").
  def.defaults.boundary = "generalized_wall";
  def.defaults.kgc = false;
  // With its contact spring (zero for fluid at rest on the wall): without it particles crept into
  // the floor beside the right wall after the surge at dx = 0.01 and 0.005 m; with it none, and P1
  // at 0.16 m is closer to De Courcy et al.'s window means (studies/near_wall/results.md, "Keeping
  // the fluid out of the pressure-only walls").
  def.defaults.treatment.words["wall_contact"] = "on";
  // No slip through the laminar viscous term alone: the dummy particles' no-slip velocity stays out
  // of the continuity sum (as TrixiParticles keeps it) and the wall takes no artificial viscosity.
  // Either in the pairs opened a gap of about 0.8 h between the fluid and the wall after the surge,
  // where the probes read the fluid's pressure and the wall carried half of it
  // (studies/resolution/results.md, "Why they disagree").
  def.defaults.treatment.words["continuity_velocity"] = "wall";
  // Buchner's sensors on the right wall (declared at the default tank.length; `derive` moves them
  // onto the wall of the tank actually built).
  // P1_buchner at 0.2 H = 0.12 m is where PySPH and SPHinXsys read Buchner's P1 curve; W6, W30, W60
  // are low on the wall (6, 30, 60 mm: De Courcy et al. 2024's and TrixiParticles' sensors), where
  // a wall load must be right too; P1_face90 is P1 read over Buchner's own 90 mm sensor face
  // centred at 0.16 m, the other candidate for the experiment's early plateau.
  def.defaults.probes = {{"P1", {3.22, 0.16}, {-1.0, 0.0}},       {"P2", {3.22, 0.584}, {-1.0, 0.0}},
                         {"P1_buchner", {3.22, 0.12}, {-1.0, 0.0}}, {"W6", {3.22, 0.006}, {-1.0, 0.0}},
                         {"W30", {3.22, 0.03}, {-1.0, 0.0}},        {"W60", {3.22, 0.06}, {-1.0, 0.0}},
                         {"P1_face90", {3.22, 0.16}, {-1.0, 0.0}, 0.09}};
  def.declare = [](ParameterSet& p) {
    p.declare_real("tank.length", 3.22, "m", "tank length (inner)", 0.01, 1e3);
    p.declare_real("tank.height", 1.8, "m", "tank height (inner; the tank is closed)", 0.01, 1e3);
    p.declare_real("column.length", 1.2, "m", "water column length, against the left wall", 0.001, 1e3);
    p.declare_real("column.height", 0.6, "m", "water column height H", 0.001, 1e3);
    p.declare_bool("wall_loads", false,
                   "write wall_loads.csv: the fluid's horizontal force on the right wall (the sum of the pair "
                   "reactions), on the whole tank, the fluid's momentum, and the pressure read along the right "
                   "wall integrated over its height (a conservation check; costs the walls' reaction sums)");
  };
  def.derive = [](ParameterSet& p) {
    // The contact spring is generalized_wall's default here; dynamic walls (which may take it too)
    // keep their plain form unless asked, as the studies of this case ran them.
    if (p.string("boundary") != "generalized_wall") p.derive_default("wall_contact", std::string("off"));
    // ghost_mirror takes its own contact spring (a particle on the wall's line is its own image, and
    // the pair's pressure force vanishes there, the paper's section 3.3): without it a particle of
    // the back-flow ended under the floor in the sweep of docs/boundary_treatments.md, with it none.
    if (p.string("boundary") == "ghost_mirror") p.derive_default("image_contact", std::string("on"));
    // No slip through the laminar viscous term alone (the wall's own velocity in the continuity sum,
    // no wall artificial viscosity) for both treatments whose virtual particles take the fluid's
    // pressure: for coupled_dynamic too it closes the gap after the surge and the low fall of
    // the pressure toward the floor (studies/resolution/results.md, "The coupled treatment near
    // the floor"). The wall's artificial viscosity stays on for the others, as their studies ran them.
    const bool pressure_walls = p.string("boundary") == "generalized_wall" || p.string("boundary") == "coupled_dynamic";
    if (!pressure_walls) p.derive_default("continuity_velocity", std::string("no_slip"));
    p.derive_default("wall_artificial_viscosity", !pressure_walls);
    // The default probes follow the right wall, x = tank.length, at Buchner's heights.
    std::vector<Probe> probes = p.probes("probes");
    for (Probe& q : probes) q.at[0] = p.real("tank.length");
    p.derive_default("probes", probes);
  };
  def.build = [](const ParameterSet& p) {
    Settings<2> s = settings_from<2>(p);
    const Real L = Real(p.real("tank.length")), Ht = Real(p.real("tank.height"));
    const Real a = Real(p.real("column.length")), H = Real(p.real("column.height"));
    if (a > L) throw CaseError("column.length = " + number_text(a) + " m exceeds tank.length = " + number_text(L) + " m");
    if (H > Ht) throw CaseError("column.height = " + number_text(H) + " m exceeds tank.height = " + number_text(Ht) + " m");
    // Fluid that leaves the tank and its walls stops the run.
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<2>(-margin, -margin);
    s.domain_hi = Vec<2>(L + margin, Ht + margin);
    s.wall_loads = p.boolean("wall_loads");
    auto sim = std::make_unique<Simulation<2>>(s);
    fill_box<2>(sim->particles(), s, Vec<2>(0, 0), Vec<2>(a, H));
    set_hydrostatic<2>(sim->particles(), s, H);
    sim->add_boundary("tank", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)),
                      box_tank<2>(Vec<2>(0, 0), Vec<2>(L, Ht), 3 * s.h()));
    return sim;
  };
  def.series = [](const ParameterSet& p) {
    const Real dx = Real(p.real("dx"));
    TimeSeriesSpec<2> front{"front.csv", {"x_front"}, [dx](const Simulation<2>& sim) {
                              // Surge front: the largest x of fluid particles within 2 dx of the floor.
                              // Each thread over its own particles of the steps' split (a max is
                              // exact in any order): one thread reading them all would leave the
                              // other core's positions shared in its cache, and the next step's
                              // kick would wait to take them back.
                              const auto& P = sim.particles();
                              const auto& split = sim.split();
                              Real x = 0;
#pragma omp parallel reduction(max : x)
                              for (auto [i, end] = split.range(P.size()); i < end; ++i)
                                if (P.kind[i] == Kind::fluid && P.x[i].y() < 2 * dx) x = std::max(x, P.x[i].x());
                              return std::vector<double>{double(x)};
                            }};
    TimeSeriesSpec<2> walls{"walls.csv", {"inside_walls"}, [](const Simulation<2>& sim) {
                              return std::vector<double>{double(sim.entered())};
                            }};
    std::vector<TimeSeriesSpec<2>> series{front, walls, kinetic_energy_series<2>()};
    if (p.boolean("wall_loads")) {
      // Per metre of depth. Fx_right: the sum of the horizontal forces on the wall particles
      // beyond x = L (the right wall, its corners included); Fx_tank: on every wall particle;
      // Px_fluid: sum m v_x of the fluid (so dPx/dt = -Fx_tank - ... gravity has no x part);
      // p_dy_right: the pressure read as the probes read it at x = L, y = (k + 1/2) dx, summed
      // times dx up to the tank's height.
      const Real L = Real(p.real("tank.length")), Ht = Real(p.real("tank.height"));
      series.push_back({"wall_loads.csv", {"Fx_right", "Fx_tank", "Px_fluid", "p_dy_right"},
                        [dx, L, Ht](const Simulation<2>& sim) {
                          const auto& P = sim.particles();
                          const auto& f = sim.wall_force();
                          double right = 0, tank = 0, px = 0, integral = 0;
                          for (std::size_t i = 0; i < P.size(); ++i) {
                            if (P.kind[i] == Kind::fluid) {
                              px += double(P.m[i]) * double(P.v[i].x());
                            } else if (i < f.size()) {
                              tank += double(f[i].x());
                              if (P.x[i].x() > L) right += double(f[i].x());
                            }
                          }
                          std::vector<Vec<2>> points;
                          for (Real y = dx / 2; y < Ht; y += dx) points.emplace_back(L, y);
                          for (const Real pressure : probe_pressures<2>(P, sim.kernel(), points, sim.split()))
                            integral += double(pressure) * double(dx);
                          return std::vector<double>{right, tank, px, integral};
                        }});
    }
    return series;
  };
  def.figures = [](const ParameterSet& p, const std::filesystem::path& dir) {
    run_plot_script("plot_dam_break.py", {dir.string(), std::to_string(p.real("column.height"))});
    // The paper's Figure 9: pressure fields at 0.3, 0.8, 1.4, 1.6, 1.8 and 2.2 s (those reached).
    std::vector<std::string> args{dir.string(), (dir / "fields.png").string()};
    for (double t : {0.3, 0.8, 1.4, 1.6, 1.8, 2.2})
      if (t <= p.real("end_time") + 1e-9) args.push_back(std::to_string(t));
    if (args.size() == 2) return;
    args.insert(args.end(), {"--pmax", std::to_string(1000 * 9.81 * p.real("column.height")), "--title",
                             "dam break: pressure [Pa], boundary " + p.string("boundary")});
    run_plot_script("plot_fields.py", args);
  };
  return def;
}

}  // namespace sph::app
