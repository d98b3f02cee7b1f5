#include "cases/dam_break_3d_case.hpp"

#include <sph/boundary/registry.hpp>
#include <sph/water_height.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace sph::app {

namespace {

/// The nearest multiple of dx (halves away from zero), where a face lies midway between two
/// lattice layers (sph/geometry.hpp).
Real on_lattice(double v, double dx) { return Real(std::round(v / dx) * dx); }

std::string triple(const Vec<3>& v) {
  return "(" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + ")";
}

// Kleefsman et al. (2005), section 4.1 and their Figure 13, in this case's frame (x from the left
// wall, the box downstream of the water): pressure sensors on the box, 0.021-0.141 m up its face
// and the same distances back from that face along its top; wave gauges on the centre line.
constexpr double sensor_offsets[4] = {0.021, 0.061, 0.101, 0.141};

}  // namespace

DamBreak3dGeometry dam_break_3d_geometry(const ParameterSet& p) {
  const double dx = p.real("dx");
  const auto& lo = p.vector("box.lo");
  const auto& size = p.vector("box.size");
  DamBreak3dGeometry g;
  g.tank = Vec<3>(on_lattice(p.real("tank.length"), dx), on_lattice(p.real("tank.width"), dx),
                  on_lattice(p.real("tank.height"), dx));
  g.fitted = p.string("column.fill") == "fitted";
  if (g.fitted) {
    // The column's depth as given and its length such that, over the tank's width as built, it
    // holds the benchmark's volume: the free faces need not lie on the lattice (fill_box_fitted).
    const double length = p.real("column.length") * p.real("tank.width") / double(g.tank.y());
    g.column_x0 = Real(double(g.tank.x()) - length);
    g.column_height = Real(p.real("column.height"));
  } else {
    g.column_x0 = on_lattice(p.real("tank.length") - p.real("column.length"), dx);
    g.column_height = on_lattice(p.real("column.height"), dx);
  }
  for (int d = 0; d < 3; ++d) {
    g.box_lo[d] = on_lattice(lo[std::size_t(d)], dx);
    g.box_hi[d] = on_lattice(lo[std::size_t(d)] + size[std::size_t(d)], dx);
  }
  return g;
}

CaseDefinition<3> dam_break_3d_case() {
  CaseDefinition<3> def;
  def.name = "dam_break_3d";
  def.description =
      "SPHERIC Test 2 (Kleefsman et al. 2005): a 3D dam break against a box; pressure P1-P8 on the box and water "
      "heights H1-H4 against the MARIN experiment. x along the tank, y across, z up; lengths in metres.";
  // dx = 0.04 m: about 10 000 fluid particles, a 6 s run in well under an hour on two cores
  // (docs/dam_break_3d.md has the runs).
  def.defaults.dx = 0.04;
  // c0 = 40 m/s as the 2D dam break of a column of similar height (0.6 m there, 0.55 m here):
  // about 9 times the shallow-water front speed 2 sqrt(g H) = 4.6 m/s, so density varies by about 1%.
  def.defaults.c0 = 40;
  def.defaults.end_time = 6;
  def.defaults.snapshot_interval = 0.1;
  // The experiment's samples are 1 ms apart; its impact on P1 rises over about 20 ms.
  def.defaults.probe_interval = 1e-3;
  // Adami's generalized wall, as the 2D dam break, with its contact taken on the box's surface
  // (derive, below): of the treatments that let no fluid into the box at dx = 0.05-0.02 m it reads
  // nearest the experiment at the first impact, over the face's mean and in the reservoir
  // (docs/dam_break_3d.md, *The walls in 3D*).
  def.defaults.boundary = "generalized_wall";
  // One evaluation per step: every treatment's row of the sweep clean and the validation tests
  // within their bounds with it, at half the pair sums (docs/time_schemes.md, *Which scheme each
  // case ships with*).
  def.defaults.time_scheme = "velocity_verlet";
  // Without the kernel gradient correction, as the 2D dam break: the probes P1 and P5 read within
  // 2 dx of the floor or the box's edge, where the correction read the wall pressure far below the
  // converged solution in 2D (docs/boundary_treatments.md, "Why these defaults"); and in 3D it is
  // a 3 x 3 matrix inverse per particle per step.
  def.defaults.kgc = false;
  def.defaults.treatment.numbers["lj_strength"] = 5 * 9.81 * 0.55;  // 5 g H (docs/design.md)
  def.declare = [](ParameterSet& p) {
    p.declare_real("tank.length", 3.22, "m", "tank length along x (inner)", 0.01, 1e3);
    p.declare_real("tank.width", 1.0, "m", "tank width along y (inner)", 0.01, 1e3);
    p.declare_real("tank.height", 1.0, "m", "tank height along z (inner; the tank is closed)", 0.01, 1e3);
    p.declare_real("column.length", 1.228, "m", "water column length along x, against the right wall x = tank.length",
                   0.001, 1e3);
    p.declare_real("column.height", 0.55, "m", "water column depth (the column fills the tank's width)", 0.001, 1e3);
    p.declare_choice("column.fill", "fitted", {"fitted", "lattice"},
                     "how the column is laid: fitted (whole layers stretched to its depth and to the length that "
                     "holds column.length x tank.width x column.height over the tank's width as built, mass from "
                     "each cell) or lattice (on the library's lattice, its free faces moved to multiples of dx: a "
                     "volume error of up to dx/2 per face)");
    p.declare_vector("box.lo", {0.6635, 0.2985, 0.0}, "m",
                     "the box obstacle's lower corner x, y, z (default: 0.6635 m from the left wall, centred across, "
                     "on the floor)",
                     3, -1e3, 1e3);
    p.declare_vector("box.size", {0.161, 0.403, 0.161}, "m", "the box's length (x), width (y) and height (z)", 3, 0,
                     1e3);
    p.declare_probes("heights", {}, "m",
                     "water-height gauges: name and at = [x, y] on the floor; heights.csv has one column each "
                     "(default H1-H4 of Kleefsman et al. 2005 on the centre line y = tank.width / 2)");
  };
  def.derive = [](ParameterSet& p) {
    if (p.string("boundary") == "generalized_wall") {
      // The contact on the distance to the solid's surface: the particles' spring is spent before
      // a particle cutting across the box's edges reaches the box, and the flow drawn round them
      // by its tension got in there (docs/dam_break_3d.md, *The walls in 3D*).
      p.derive_default("wall_contact", std::string("surface"));
      // No slip through the laminar viscous term alone, as in the 2D dam break: the wall's
      // artificial viscosity held the face's load and the reservoir's height away from the
      // experiment's, and the no-slip velocity in the continuity sum delayed the impact.
      p.derive_default("continuity_velocity", std::string("wall"));
      p.derive_default("wall_artificial_viscosity", false);
    }
    // The pressure sensors follow the box as built (its faces on the lattice): P1-P4 on the face
    // that meets the water, normal +x, on the box's centre line; P5-P8 on its top, normal +z, the
    // same distances back from that face.
    const DamBreak3dGeometry g = dam_break_3d_geometry(p);
    const auto& lo = p.vector("box.lo");
    const auto& size = p.vector("box.size");
    const double yc = lo[1] + size[1] / 2;
    std::vector<Probe> probes;
    for (int k = 0; k < 4; ++k)
      probes.push_back({"P" + std::to_string(k + 1), {double(g.box_hi.x()), yc, sensor_offsets[k]}, {1.0, 0.0, 0.0}});
    for (int k = 0; k < 4; ++k)
      probes.push_back({"P" + std::to_string(k + 5), {double(g.box_hi.x()) - sensor_offsets[k], yc, double(g.box_hi.z())},
                        {0.0, 0.0, 1.0}});
    p.derive_default("probes", probes);
    // Kleefsman et al. (2005), section 4.1: H4 in the reservoir 2.638 m from the left wall, H3, H2
    // and H1 at 1.488, 0.992 and 0.496 m, on the centre line (docs/dam_break_3d.md checks these
    // and the experiment file's column order).
    const double yt = p.real("tank.width") / 2;
    p.derive_default("heights", std::vector<Probe>{{"H1", {0.496, yt}, {}},
                                                   {"H2", {0.992, yt}, {}},
                                                   {"H3", {1.488, yt}, {}},
                                                   {"H4", {2.638, yt}, {}}});
  };
  def.build = [](const ParameterSet& p) {
    Settings<3> s = settings_from<3>(p);
    const DamBreak3dGeometry g = dam_break_3d_geometry(p);
    const Real dx = s.dx;
    const auto& lo = p.vector("box.lo");
    const auto& size = p.vector("box.size");
    if (p.real("column.length") > p.real("tank.length"))
      throw CaseError("column.length = " + number_text(p.real("column.length")) + " m exceeds tank.length = " +
                      number_text(p.real("tank.length")) + " m");
    if (p.real("column.height") > p.real("tank.height"))
      throw CaseError("column.height = " + number_text(p.real("column.height")) + " m exceeds tank.height = " +
                      number_text(p.real("tank.height")) + " m");
    const Vec<3> tank_hi(Real(p.real("tank.length")), Real(p.real("tank.width")), Real(p.real("tank.height")));
    for (int d = 0; d < 3; ++d) {
      const double a = lo[std::size_t(d)], b = a + size[std::size_t(d)];
      if (a < 0 || b > double(tank_hi[d]) + 1e-12)
        throw CaseError("box.lo = [" + number_text(lo[0]) + ", " + number_text(lo[1]) + ", " + number_text(lo[2]) +
                        "] m with box.size = [" + number_text(size[0]) + ", " + number_text(size[1]) + ", " +
                        number_text(size[2]) + "] m: the box leaves the tank [0, " + number_text(tank_hi.x()) +
                        "] x [0, " + number_text(tank_hi.y()) + "] x [0, " + number_text(tank_hi.z()) + "] m");
    }
    const double column_x0 = p.real("tank.length") - p.real("column.length");
    if (lo[0] + size[0] > column_x0 && lo[2] < p.real("column.height"))
      throw CaseError("box.lo = [" + number_text(lo[0]) + ", ...] m with box.size = [" + number_text(size[0]) +
                      ", ...] m: the box reaches x = " + number_text(lo[0] + size[0]) +
                      " m, into the water column, which starts at tank.length - column.length = " +
                      number_text(column_x0) + " m");
    for (int d = 0; d < 3; ++d)
      if (!(g.box_hi[d] > g.box_lo[d]))
        throw CaseError("box.size = [" + number_text(size[0]) + ", " + number_text(size[1]) + ", " +
                        number_text(size[2]) + "] m: thinner than dx = " + number_text(dx) +
                        " m along some axis, so the box has no particle layer");
    std::cerr << "[dam_break_3d] geometry on the lattice of dx = " << number_text(dx) << " m: tank "
              << triple(g.tank) << " m, column x from " << number_text(g.column_x0) << " m, depth "
              << number_text(g.column_height) << " m, box " << triple(g.box_lo) << " - " << triple(g.box_hi) << " m\n";
    // Fluid that leaves the tank and its walls stops the run.
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<3>::Constant(-margin);
    s.domain_hi = g.tank + Vec<3>::Constant(margin);
    auto sim = std::make_unique<Simulation<3>>(s);
    // The box: a solid is positive inside (sph/geometry.hpp), box_distance negative inside.
    SolidGeometry<3> box;
    const Vec<3> blo = g.box_lo, bhi = g.box_hi;
    box.signed_distance = [blo, bhi](const Vec<3>& x) { return -box_distance<3>(x, blo, bhi); };
    box.lo = blo;
    box.hi = bhi;
    const Vec<3> column_lo(g.column_x0, 0, 0), column_hi(g.tank.x(), g.tank.y(), g.column_height);
    if (g.fitted)
      fill_box_fitted<3>(sim->particles(), s, column_lo, column_hi, {&box});
    else
      fill_box<3>(sim->particles(), s, column_lo, column_hi, {&box});
    // The water's volume as laid, the particles' m / rho0, against the benchmark's.
    double volume = 0;
    for (std::size_t i = 0; i < sim->particles().size(); ++i)
      if (sim->particles().kind[i] == Kind::fluid) volume += double(sim->particles().m[i]) / double(s.eos.rho0);
    const double benchmark = p.real("column.length") * p.real("tank.width") * p.real("column.height");
    std::ostringstream error;
    error << std::fixed << std::setprecision(2) << 100 * (volume / benchmark - 1);
    std::cerr << "[dam_break_3d] water volume " << number_text(volume) << " m^3 against column.length x tank.width x "
              << "column.height = " << number_text(benchmark) << " m^3 (" << error.str()
              << "%, column.fill = " << p.string("column.fill") << ")\n";
    set_hydrostatic<3>(sim->particles(), s, g.column_height);
    sim->add_boundary("tank", make_boundary_treatment<3>(p.string("boundary"), treatment_options(p)),
                      box_tank<3>(Vec<3>::Zero(), g.tank, 3 * s.h()));
    sim->add_boundary("box", make_boundary_treatment<3>(p.string("boundary"), treatment_options(p)), box);
    return sim;
  };
  def.series = [](const ParameterSet& p) {
    // heights.csv: one column per gauge, the water height [m] at its (x, y) (sph/water_height.hpp),
    // sampled along z from the first particle layer, dx/2 above the floor, in steps of dx/4.
    std::vector<std::string> names;
    std::vector<Vec<3>> bases;
    for (const auto& q : p.probes("heights")) {
      if (q.at.size() != 2)
        throw CaseError("heights: gauge '" + q.name + "' has 'at' of " + std::to_string(q.at.size()) +
                        " components; it takes [x, y] on the floor");
      names.push_back(q.name);
      bases.emplace_back(Real(q.at[0]), Real(q.at[1]), 0);
    }
    const Real dx = Real(p.real("dx"));
    const Real top = dam_break_3d_geometry(p).tank.z();
    TimeSeriesSpec<3> heights{"heights.csv", names, [bases, dx, top](const Simulation<3>& sim) {
                                std::vector<double> out;
                                for (const auto& b : bases)
                                  out.push_back(double(water_height<3>(sim.particles(), sim.kernel(), b,
                                                                       Vec<3>::UnitZ(), dx / 2, top, dx / 4)));
                                return out;
                              }};
    // inside_walls: distinct fluid particles found inside the tank's walls or the box at any step
    // since the previous sample; inside_box: in the box alone.
    TimeSeriesSpec<3> walls{"walls.csv", {"inside_walls", "inside_box"}, [](const Simulation<3>& sim) {
                              std::int32_t box = -1;
                              for (std::size_t b = 0; b < sim.boundaries().size(); ++b)
                                if (sim.boundaries()[b].name == "box") box = std::int32_t(b);
                              return std::vector<double>{double(sim.entered()), double(sim.entered(box))};
                            }};
    return std::vector<TimeSeriesSpec<3>>{heights, walls};
  };
  def.figures = [](const ParameterSet&, const std::filesystem::path& dir) {
    // Each probe and gauge against the experiment, and validation.csv (peaks, means, RMS).
    run_plot_script("plot_dam_break_3d.py", {dir.string()});
  };
  return def;
}

}  // namespace sph::app
