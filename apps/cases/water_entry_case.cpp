#include "cases/water_entry_case.hpp"
#include "framework/reference_data.hpp"
#include "framework/resources.hpp"

#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/io/atomic_file.hpp>
#include <sph/io/time_series.hpp>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace sph::app {

CaseDefinition<2> water_entry_case() {
  CaseDefinition<2> def;
  def.name = "water_entry";
  def.description =
      "Water entry of a cylinder (Liu, Shao & Chang 2012, sec. 5.3): a cylinder coupled with Bullet enters still "
      "water; penetration depth against Greenhow & Lin (1983) and Sun et al. (2018).";
  // dx = 5 mm (D/dx = 22) ends in a few minutes on 2 cores; the paper's 2.5 mm is
  // data/cases/water_entry_paper.toml.
  def.defaults.dx = 0.005;
  // Ten times the entry speed, and the splash's (about 2 V0) stays below c0 / 5.
  def.defaults.c0 = 40;
  def.defaults.end_time = 0.26;
  def.defaults.snapshot_interval = 0.01;
  def.defaults.snapshot_times = {0.006, 0.02, 0.03, 0.035, 0.2, 0.26};
  def.defaults.probe_interval = 5e-4;
  def.defaults.boundary = "coupled_dynamic";
  // One evaluation per step: every treatment's row of the sweep clean and the validation tests
  // within their bounds with it, at half the pair sums (docs/time_schemes.md, *Which scheme each
  // case ships with*).
  def.defaults.time_scheme = "velocity_verlet";
  // Free slip: at Re = V0 D / nu = 3e5 the boundary layer (about D / sqrt(Re) = 0.2 mm) is far
  // below dx, and a no-slip wall with the artificial viscosity acts as a friction of kinematic
  // viscosity alpha c0 h / 8 (5e-3 m^2/s at dx = 1 cm, 5000 times water's) that brakes the
  // cylinder short of Sun et al.'s depth (docs/water_entry.md, "Defaults and why": no slip against
  // free slip at dx = 1 cm with the paper-strict repulsion and virtual pressure).
  // The body's treatment as measured best for bodies (docs/water_entry.md): the soft repulsion of
  // eq (15) on approaching fluid (the paper's words: "a repulsive force on fluid particles
  // approaching solid boundaries"; at rest it would hold the fluid off the body and bias its
  // load), and on the rest only what exceeds its value at the spacing dx, so that fluid pushed
  // slowly by the water behind it cannot creep into a wall (with the approaching rule alone fluid
  // crept into the tank's floor at dx = 2.5 mm: docs/water_entry.md, "Why `approaching` was
  // replaced"); and the virtual particles' pressure carried from the fluid with g minus the
  // body's acceleration (Adami et al. 2012, eq 27). Better than the paper-strict
  // repulsion = "always", virtual_pressure = "interpolated" at dx = 2, 1 and 0.5 cm
  // (docs/water_entry.md, "Defaults and why", and its convergence tables). The preset is
  // coupling::body_treatment_options(), written out once there; here it becomes the
  // defaults of the case keys slip, repulsion and virtual_pressure.
  def.defaults.treatment = coupling::body_treatment_options();
  def.defaults.probes = {};
  def.derive = [](ParameterSet& p) {
    derive_wall_contact(p);  // fluid entered the cylinder without it (docs/boundary_treatments.md)
  };
  def.declare = [](ParameterSet& p) {
    p.declare_real("water.length", 2.0, "m", "length of the water (and of the tank)", 0.01, 1e3);
    p.declare_real("water.depth", 0.5, "m", "depth of the still water", 0.01, 1e3);
    p.declare_real("tank.height", 1.0, "m", "tank height (closed; room for the splash)", 0.01, 1e3);
    p.declare_real("body.diameter", 0.11, "m", "cylinder diameter D", 1e-3, 1e2);
    p.declare_real("body.density", 1000, "kg/m^3", "cylinder density (1000: neutrally buoyant)", 1, 1e5);
    p.declare_real("body.velocity", 2.955, "m/s", "initial downward speed of the cylinder", -1e3, 1e3);
    p.declare_real("body.x", 1.0, "m", "horizontal position of the cylinder's centre", -1e3, 1e3);
    p.declare_real("body.gap", 0.0, "m", "initial gap between the cylinder's lowest point and the surface", -1e2,
                   1e2);
  };
  def.build = [](const ParameterSet& p) {
    Settings<2> s = settings_from<2>(p);
    const double L = p.real("water.length"), H = p.real("water.depth"), Ht = p.real("tank.height");
    const double D = p.real("body.diameter"), r = D / 2, xc = p.real("body.x");
    const double yc = H + r + p.real("body.gap");
    if (H >= Ht) throw CaseError("water.depth = " + number_text(H) + " m must be below tank.height = " + number_text(Ht) + " m");
    if (xc - r < 0 || xc + r > L)
      throw CaseError("body.x = " + number_text(xc) + " m puts the cylinder (D = " + number_text(D) +
                      " m) outside the tank [0, water.length = " + number_text(L) + " m]");
    if (yc - r < 0)
      throw CaseError("body.gap = " + number_text(p.real("body.gap")) + " m puts the cylinder's lowest point at y = " +
                      number_text(yc - r) + " m, through the floor (water.depth = " + number_text(H) +
                      " m, body.diameter = " + number_text(D) + " m)");
    if (yc + r > Ht)
      throw CaseError("the cylinder's top (" + number_text(yc + r) + " m) is above tank.height = " + number_text(Ht) + " m");
    if (D < 4 * s.dx)
      throw CaseError("body.diameter = " + number_text(D) + " m is less than 4 dx (dx = " + number_text(s.dx) +
                      " m): the cylinder would not be resolved");
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<2>(-margin, -margin);
    s.domain_hi = Vec<2>(Real(L) + margin, Real(Ht) + margin);
    auto sim = std::make_unique<Simulation<2>>(s);
    const auto tank = box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(L), Real(Ht)), 3 * s.h());
    sim->add_boundary("tank", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)), tank);

    // The cylinder: a Bullet body of mass and inertia per metre of depth, its particles laid by
    // the case's treatment.
    auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
    const double t = 0.1;  // thickness of the static Bullet walls [m]
    world->add_static_box({-t, -t, 0}, {L + t, 0, 0});
    world->add_static_box({-t, 0, 0}, {0, Ht, 0});
    world->add_static_box({L, 0, 0}, {L + t, Ht, 0});
    world->add_static_box({-t, Ht, 0}, {L + t, Ht + t, 0});
    const double pi = std::acos(-1.0);
    btTransform start;
    start.setIdentity();
    start.setOrigin(btVector3(xc, yc, 0));
    btRigidBody& cylinder = world->create_body(coupling::circle_shape(r), p.real("body.density") * pi * r * r, start);
    cylinder.setLinearVelocity(btVector3(0, -p.real("body.velocity"), 0));
    const auto solid = circle_solid(Vec<2>(Real(xc), Real(yc)), Real(r), s.dx);
    auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
    bodies->attach(*sim, cylinder, "cylinder", make_boundary_treatment<2>(p.string("boundary"), treatment_options(p)),
                   solid);

    fill_box<2>(sim->particles(), s, Vec<2>(0, 0), Vec<2>(Real(L), Real(H)), {&tank, &solid});
    set_hydrostatic<2>(sim->particles(), s, Real(H));
    return sim;
  };
  def.series = [](const ParameterSet& p) {
    TimeSeriesSpec<2> bodies{"bodies.csv",
                             {"body", "x", "y", "angle", "vx", "vy", "omega", "fx", "fy", "torque"},
                             nullptr,
                             [](const Simulation<2>& sim) {
                               std::vector<std::vector<double>> rows;
                               double number = 0;
                               for (const auto& b : sim.boundaries()) {
                                 if (!b.rigid) continue;
                                 const auto& q = b.pose;
                                 rows.push_back({number++, q.centre.x(), q.centre.y(),
                                                 std::atan2(q.rotation(1, 0), q.rotation(0, 0)), q.velocity.x(),
                                                 q.velocity.y(), q.omega[0], b.load.force.x(), b.load.force.y(),
                                                 b.load.torque[0]});
                               }
                               return rows;
                             }};
    // The depth of the cylinder's lowest point below the undisturbed free surface y = H:
    // H - (y_c - r), evaluated as (H + r) - y_c because the build starts the centre at
    // (H + r) + gap: with body.gap = 0 the depth is exactly 0 at t = 0 and the series is the
    // centre's displacement bit for bit. Negative while the body is still above the water.
    const Real surface_to_centre = Real(p.real("water.depth") + p.real("body.diameter") / 2);
    TimeSeriesSpec<2> depth{"penetration.csv", {"depth"}, [surface_to_centre](const Simulation<2>& sim) {
                              for (const auto& b : sim.boundaries())
                                if (b.rigid) return std::vector<double>{surface_to_centre - b.pose.centre.y()};
                              return std::vector<double>{0.0};
                            }};
    TimeSeriesSpec<2> walls{"walls.csv", {"inside_solids"}, [](const Simulation<2>& sim) {
                              return std::vector<double>{double(sim.entered())};
                            }};
    return std::vector<TimeSeriesSpec<2>>{bodies, depth, walls};
  };
  def.report = [](const ParameterSet& p, const std::filesystem::path& dir) {
    const std::filesystem::path data = resources().data;
    try {
      const auto series = io::TimeSeries::load(dir / "penetration.csv");
      std::vector<double> t, depth;
      for (const auto& row : series.rows()) {
        t.push_back(row[0]);
        depth.push_back(row[1]);
      }
      const double D = p.real("body.diameter");
      // Times from the first contact, as penetration_rms_error measures them (throws for a series
      // without one).
      const double t_contact = contact_time(t, depth);
      const double t_end = (t.back() - t_contact) * std::sqrt(9.81 / D);
      // Two windows: to t* = 1.0, where Sun et al.'s SPH and their BEM solution agree within
      // 0.025 D, and to 1.9; between the two they part (docs/validation.md, *Water entry*).
      const auto sun = sun2018_sph_curve(data);
      const double t_early = std::min(1.0, t_end), t_max = std::min(1.9, t_end);
      const double rms_early = penetration_rms_error(t, depth, D, sun, t_early);
      const double rms = penetration_rms_error(t, depth, D, sun, t_max);
      std::fprintf(stderr,
                   "[water_entry] RMS of depth/D against Sun et al. 2018 SPH over t* in [0, %.2f] (where their SPH and "
                   "BEM agree): %.4f of the depth there; over [0, %.2f]: %.4f\n",
                   t_early, rms_early, t_max, rms);
      io::write_text_atomically(dir / "validation.toml",
                                "# water entry against Sun et al. (2018) delta+-SPH, D/dx = 200\n"
                                "t_star_early = " + number_text(t_early) + "\nrms_depth_error_early = " +
                                    number_text(rms_early) + "\nt_star_max = " + number_text(t_max) +
                                    "\nrms_depth_error_over_final_depth = " + number_text(rms) + "\n");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "warning: no comparison with Sun et al. 2018: %s\n", e.what());
    }
  };
  def.figures = [](const ParameterSet& p, const std::filesystem::path& dir) {
    const double D = p.real("body.diameter"), H = p.real("water.depth"), xc = p.real("body.x");
    run_plot_script("plot_water_entry.py", {dir.string(), std::to_string(D)});
    // The paper's Figure 15: pressure fields at 0.006, 0.02, 0.03, 0.035, 0.2 and 0.26 s (those reached).
    std::vector<std::string> args{dir.string(), (dir / "fields.png").string()};
    for (double t : {0.006, 0.02, 0.03, 0.035, 0.2, 0.26})
      if (t <= p.real("end_time") + 1e-9) args.push_back(std::to_string(t));
    if (args.size() == 2) return;
    const double w = std::max(4 * D, 0.3);
    args.insert(args.end(), {"--pmax", std::to_string(1000 * 9.81 * H), "--window", std::to_string(xc - w),
                             std::to_string(xc + w), std::to_string(H - 1.2 * w), std::to_string(H + 0.6 * w),
                             "--title", "water entry: pressure [Pa], boundary " + p.string("boundary")});
    run_plot_script("plot_fields.py", args);
  };
  return def;
}

double PenetrationCurve::at(double ts) const {
  if (t_star.empty()) throw std::logic_error("PenetrationCurve: empty");
  if (ts <= t_star.front()) return depth_star.front();
  if (ts >= t_star.back()) return depth_star.back();
  const auto k = static_cast<std::size_t>(std::upper_bound(t_star.begin(), t_star.end(), ts) - t_star.begin());
  const double w = (ts - t_star[k - 1]) / (t_star[k] - t_star[k - 1]);
  return (1 - w) * depth_star[k - 1] + w * depth_star[k];
}

namespace {
PenetrationCurve digitised_curve(const std::filesystem::path& file) {
  auto pts = read_reference_columns(file);
  std::sort(pts.begin(), pts.end());
  PenetrationCurve c;
  for (const auto& [a, b] : pts) {
    c.t_star.push_back(a);
    c.depth_star.push_back(b);
  }
  return c;
}
}  // namespace

PenetrationCurve sun2018_sph_curve(const std::filesystem::path& data_dir) {
  return digitised_curve(data_dir / "experiments" / "waterentry_sun2018_rho1000_SPH_adepu.csv");
}

PenetrationCurve sun2018_bem_curve(const std::filesystem::path& data_dir) {
  return digitised_curve(data_dir / "experiments" / "waterentry_sun2018_rho1000_BEM_adepu.csv");
}

double contact_time(const std::vector<double>& t, const std::vector<double>& depth) {
  if (t.empty() || t.size() != depth.size()) throw std::invalid_argument("contact_time: no samples, or t and depth differ in length");
  if (depth.front() > 0)
    throw std::invalid_argument("contact_time: the body starts below the surface (depth " + number_text(depth.front()) +
                                " m at t = " + number_text(t.front()) + " s, body.gap < 0): no contact in the series");
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (depth[k] < 0) continue;
    if (k == 0) return t[0];  // touching at the start (body.gap = 0)
    // The surface lies between the samples k - 1 (above) and k: linear in between.
    return t[k - 1] + (t[k] - t[k - 1]) * (-depth[k - 1]) / (depth[k] - depth[k - 1]);
  }
  throw std::invalid_argument("contact_time: the body never reaches the surface (largest depth " +
                              number_text(*std::max_element(depth.begin(), depth.end())) + " m)");
}

double penetration_rms_error(const std::vector<double>& t, const std::vector<double>& depth, double diameter,
                             const PenetrationCurve& reference, double t_star_max, double g) {
  const double scale = std::sqrt(g / diameter);
  const double t_contact = contact_time(t, depth);
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double ts = (t[k] - t_contact) * scale;
    if (ts < 0 || ts > t_star_max + 1e-9) continue;
    const double e = depth[k] / diameter - reference.at(ts);
    sum += e * e;
    ++n;
  }
  if (n == 0) throw std::invalid_argument("penetration_rms_error: no sample in [0, t*max]");
  return std::sqrt(sum / n) / reference.at(t_star_max);
}

}  // namespace sph::app
