#include "cases/dam_break_obstacle_case.hpp"
#include "framework/energy_series.hpp"

#include <sph/boundary/registry.hpp>

#include <cmath>
#include <sstream>

namespace sph::app {

Polygon obstacle_polygon(const ParameterSet& p) {
  const double Ho = p.real("obstacle.height");
  const auto& v = p.vector("obstacle.polygon");
  if (v.size() < 6 || v.size() % 2 != 0)
    throw CaseError("obstacle.polygon needs x, y pairs of at least 3 vertices; it has " + std::to_string(v.size()) +
                    " numbers");
  Polygon poly;
  for (std::size_t k = 0; k < v.size(); k += 2) poly.emplace_back(Real(v[k] * Ho), Real(v[k + 1] * Ho));
  return poly;
}

CaseDefinition<2> dam_break_obstacle_case() {
  CaseDefinition<2> def;
  def.name = "dam_break_obstacle";
  def.description =
      "Dam break against a sharp-edged obstacle (Liu, Shao & Chang 2012, sec. 5.2): pressure at P1, P2 on the "
      "obstacle's 45-degree face; lengths in units of obstacle.height (Ho).";
  def.defaults.dx = 0.01;
  // One evaluation per step, as before the schemes were chosen case by case: its validation test
  // passes with it; the sweep of its five treatments with either scheme is still to be run
  // (docs/time_schemes.md, *Which scheme each case ships with*).
  def.defaults.time_scheme = "velocity_verlet";
  // Twice the paper's 50 m/s (section 5.2): the jet off the apex reaches 10-15 m/s, a Mach number of
  // 0.2-0.3 at c0 = 50, and a particle striking a wall at U runs about U h / c0 into it before the
  // wall's pressure stops it; at 50 m/s both treatments let a particle in at dx = 0.01 m, at 100 m/s
  // neither does at dx = 0.04-0.01 m (docs/dam_break_obstacle.md, *Crossings*).
  def.defaults.c0 = 100;
  def.defaults.end_time = 1.7;
  def.defaults.snapshot_interval = 0.05;
  def.defaults.snapshot_times = {0.37, 0.8, 1.31, 1.67};  // the paper's Figure 12
  // The impact peaks last a few ms: sample finer than the dam break's 0.5 ms.
  def.defaults.probe_interval = 2e-4;
  def.defaults.treatment.numbers["lj_strength"] = 5 * 9.81 * 1.2;  // 5 g H, H the column height 2.4 Ho (docs/design.md)
  // On the face from the toe O = (3, 0) to the apex (2.5, 0.5) (Ho = 0.5 m): OP1 = 17.68 cm and
  // OP2 = 35.35 cm along it, a quarter and half of its length; the normal points out of the
  // obstacle into the fluid under the face, so each probe reads probe_offset dx inside the fluid.
  const double s = std::sqrt(0.5);
  def.defaults.probes = {{"P1", {2.875, 0.125}, {-s, -s}}, {"P2", {2.75, 0.25}, {-s, -s}}};
  // generalized_wall with its contact spring, as in the other cases: without it fluid entered the
  // walls at the default dx (docs/boundary_treatments.md, *The sweep*).
  def.derive = [](ParameterSet& p) { derive_wall_contact(p); };
  // ghost_mirror makes no image where two walls meet at other than a right angle, and the
  // obstacle's toe meets the floor at 45 degrees: fluid went through the floor there, with and
  // without its image contact (docs/boundary_treatments.md, *The sweep*).
  def.defaults.unsupported_boundaries = {"ghost_mirror"};
  def.defaults.unsupported_why = "which makes no image in the obstacle's 45-degree corner at its toe";
  def.declare = [](ParameterSet& p) {
    p.declare_real("obstacle.height", 0.5, "m",
                   "obstacle height Ho, the unit of every other length of this case (probes excepted: metres)", 1e-3,
                   1e3);
    p.declare_vector("obstacle.polygon", {5, 1, 7, 1, 7, 0, 6, 0}, "Ho",
                     "obstacle vertices x0, y0, x1, y1, ... in order (default: apex (5, 1), (7, 1), (7, 0), toe (6, 0))");
    p.declare_real("tank.length", 10, "Ho", "tank length (inner)", 0.01, 1e4);
    p.declare_real("tank.height", 8, "Ho", "tank height (inner; the tank is closed)", 0.01, 1e4);
    p.declare_real("column.length", 3, "Ho", "water column length, against the left wall", 0.001, 1e4);
    p.declare_real("column.height", 2.4, "Ho", "water column height", 0.001, 1e4);
  };
  def.build = [](const ParameterSet& p) {
    Settings<2> s = settings_from<2>(p);
    const Real Ho = Real(p.real("obstacle.height"));
    const Real L = Real(p.real("tank.length")) * Ho, Ht = Real(p.real("tank.height")) * Ho;
    const Real a = Real(p.real("column.length")) * Ho, H = Real(p.real("column.height")) * Ho;
    if (a > L) throw CaseError("column.length = " + number_text(a) + " m exceeds tank.length = " + number_text(L) + " m");
    if (H > Ht) throw CaseError("column.height = " + number_text(H) + " m exceeds tank.height = " + number_text(Ht) + " m");
    const Polygon poly = obstacle_polygon(p);
    for (const auto& v : poly)
      if (v.x() < 0 || v.x() > L || v.y() < 0 || v.y() > Ht)
        throw CaseError("obstacle.polygon: vertex (" + number_text(v.x()) + ", " + number_text(v.y()) +
                        ") m lies outside the tank [0, " + number_text(L) + "] x [0, " + number_text(Ht) + "] m");
    const SolidGeometry<2> obstacle = polygon_solid(poly);
    for (const auto& v : poly)
      if (v.x() < a && v.y() < H)
        throw CaseError("obstacle.polygon: vertex (" + number_text(v.x()) + ", " + number_text(v.y()) +
                        ") m lies in the water column [0, " + number_text(a) + "] x [0, " + number_text(H) + "] m");
    // Fluid that leaves the tank and its walls stops the run.
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<2>(-margin, -margin);
    s.domain_hi = Vec<2>(L + margin, Ht + margin);
    auto sim = std::make_unique<Simulation<2>>(s);
    fill_box<2>(sim->particles(), s, Vec<2>(0, 0), Vec<2>(a, H), {&obstacle});
    set_hydrostatic<2>(sim->particles(), s, H);
    sim->add_boundary("tank", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)),
                      box_tank<2>(Vec<2>(0, 0), Vec<2>(L, Ht), 3 * s.h()));
    sim->add_boundary("obstacle", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)), obstacle);
    return sim;
  };
  def.series = [](const ParameterSet&) {
    // inside_walls: distinct fluid particles found inside the tank's walls or the obstacle at any
    // step since the previous sample; inside_obstacle: in the obstacle alone (the sharp edge is
    // what this case tests).
    TimeSeriesSpec<2> walls{"walls.csv", {"inside_walls", "inside_obstacle"}, [](const Simulation<2>& sim) {
                              std::int32_t obstacle = -1;
                              for (std::size_t b = 0; b < sim.boundaries().size(); ++b)
                                if (sim.boundaries()[b].name == "obstacle") obstacle = std::int32_t(b);
                              return std::vector<double>{double(sim.entered()), double(sim.entered(obstacle))};
                            }};
    return std::vector<TimeSeriesSpec<2>>{walls, kinetic_energy_series<2>()};
  };
  def.figures = [](const ParameterSet& p, const std::filesystem::path& dir) {
    const double Ho = p.real("obstacle.height");
    run_plot_script("plot_obstacle.py", {dir.string(), std::to_string(Ho)});
    // The paper's Figure 12: pressure fields at 0.37, 0.8, 1.31 and 1.67 s (those reached).
    std::vector<std::string> args{dir.string(), (dir / "fields.png").string()};
    for (double t : {0.37, 0.8, 1.31, 1.67})
      if (t <= p.real("end_time") + 1e-9) args.push_back(std::to_string(t));
    if (args.size() == 2) return;
    const double L = p.real("tank.length") * Ho, Ht = p.real("tank.height") * Ho;
    args.insert(args.end(), {"--pmax", std::to_string(1000 * 9.81 * p.real("column.height") * Ho), "--window", "0",
                             std::to_string(L), "0", std::to_string(Ht), "--title",
                             "dam break against a sharp-edged obstacle: pressure [Pa], boundary " +
                                 p.string("boundary")});
    run_plot_script("plot_fields.py", args);
  };
  return def;
}

}  // namespace sph::app
