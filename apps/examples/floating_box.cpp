// Example of the coupling API: your own Bullet body in SPH water.
//
//   floating_box [--density 500] [--dx 0.01] [--end 2.0] [--out floating_box.csv]
//
// A 0.2 m x 0.1 m box of the given density (kg/m^3), tilted by 0.2 rad, is released just above
// still water 0.3 m deep in a 1.0 m x 0.6 m tank. The box is an ordinary btRigidBody (a
// btBoxShape extruded over a unit depth, so its mass and inertia are per metre, like the fluid's
// 2D particle masses); coupling::CoupledBodies lays its virtual particles with the coupled dynamic
// treatment and exchanges force, torque and pose with Bullet at every step. Writes t, x, y, angle,
// fx, fy, torque every 0.01 s to the CSV file and prints the draught it settles at beside
// Archimedes' (mass / (rho0 width)).
#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>

#include <btBulletDynamicsCommon.h>

#include <CLI/CLI.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  double density = 500, dx = 0.01, end = 2.0;
  std::string out = "floating_box.csv";
  CLI::App cli("A box of your own Bullet body floating in SPH water (the coupling API example).", "floating_box");
  cli.add_option("--density", density, "the box's density [kg/m^3]; below 1000 it floats")
      ->check(CLI::Range(1e-3, 999.999))
      ->capture_default_str();
  cli.add_option("--dx", dx, "particle spacing [m]")->check(CLI::Range(1e-4, 0.02))->capture_default_str();
  cli.add_option("--end", end, "simulated time [s]")->check(CLI::Range(1e-6, 1e4))->capture_default_str();
  cli.add_option("--out", out, "CSV file of t, x, y, angle, fx, fy, torque")->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0; a bad option or value exits 2 with CLI11's message.
    return cli.exit(e) == 0 ? 0 : 2;
  }
  // Over the ranks mpirun (or srun) started, if any: the run is split among them
  // (Simulation::distribute) and rank 0 speaks and writes for it.
  const auto ranks = sph::launched_ranks();
  const bool root = !ranks || ranks->rank() == 0;
  if (!root && (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))) return 1;
  using sph::Real;
  using sph::Vec;
  const double length = 1.0, height = 0.6, depth = 0.3, width = 0.2, tall = 0.1, angle = 0.2;

  // 1. The SPH side: settings, the tank as a fixed boundary.
  sph::Settings<2> s;
  s.dx = Real(dx);
  s.eos.c0 = 20;  // about 10 sqrt(g depth)
  sph::Simulation<2> sim(s);
  const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(length), Real(height)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("dynamic"), tank);

  // 2. The Bullet side: a world with the case's gravity (2D: bodies stay in the x-y plane) and
  //    your body, here a box released just above the water with its lowest corner at the surface.
  auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
  const double mass = density * width * tall;  // per metre of depth
  const double lowest = 0.5 * (width * std::sin(angle) + tall * std::cos(angle));
  const Vec<2> centre(Real(length / 2), Real(depth + lowest + dx));
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(centre.x(), centre.y(), 0));
  start.setRotation(btQuaternion(btVector3(0, 0, 1), angle));
  btBoxShape shape(btVector3(width / 2, tall / 2, 0.5));
  btVector3 inertia;
  shape.calculateLocalInertia(mass, inertia);
  btRigidBody box(btRigidBody::btRigidBodyConstructionInfo(mass, nullptr, &shape, inertia));
  box.setCenterOfMassTransform(start);

  // 3. Attach it: its solid in the lab frame where it now is (here a polygon), and a treatment.
  sph::Polygon outline;
  const sph::Mat<2> R = sph::rotation_2d(Real(angle));
  for (const auto& c : {Vec<2>(-1, -1), Vec<2>(1, -1), Vec<2>(1, 1), Vec<2>(-1, 1)})
    outline.push_back(centre + R * Vec<2>(c.x() * Real(width / 2), c.y() * Real(tall / 2)));
  const auto solid = sph::polygon_solid(outline);
  // The options measured best for bodies (coupling::body_treatment_options, docs/water_entry.md).
  const sph::TreatmentOptions options = coupling::body_treatment_options();
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  const auto index = bodies->attach(sim, box, "box", sph::make_boundary_treatment<2>("coupled_dynamic", options), solid);

  // 4. The water, then run.
  sph::fill_box<2>(sim.particles(), s, Vec<2>(0, 0), Vec<2>(Real(length), Real(depth)), {&tank, &solid});
  sph::set_hydrostatic<2>(sim.particles(), s, Real(depth));
  const double water_area = double(sim.particles().count(sph::Kind::fluid)) * dx * dx;
  std::fprintf(stderr, "floating_box: %zu particles, box %.0f kg/m^3, mass %.3f kg/m, to t = %.2f s, %d rank(s)\n",
               sim.particles().size(), density, mass, end, ranks ? ranks->size() : 1);
  if (ranks) sim.distribute(ranks);
  sim.initialize();
  std::ofstream csv;
  if (root) csv.open(out);
  csv.precision(12);
  csv << "t,x,y,angle,fx,fy,torque\n";
  double next = 0, mean_y = 0;
  int samples = 0;
  while (sim.time() < end) {
    sim.step();
    if (sim.failure()) {
      std::fprintf(stderr, "error: %s\n", sim.failure()->c_str());
      return 3;
    }
    if (sim.time() >= next) {
      next += 0.01;
      const auto pose = coupling::pose_of<2>(box);
      const auto& load = sim.load(index);
      csv << sim.time() << ',' << pose.centre.x() << ',' << pose.centre.y() << ','
          << std::atan2(pose.rotation(1, 0), pose.rotation(0, 0)) << ',' << load.force.x() << ','
          << load.force.y() << ',' << load.torque[0] << '\n';
      if (sim.time() > end - 0.5) {
        mean_y += pose.centre.y();
        ++samples;
      }
      if (std::fmod(sim.time(), 0.25) < 0.01)
        std::fprintf(stderr, "  t = %.2f s: centre (%.4f, %.4f) m, angle %.3f rad\n", sim.time(), pose.centre.x(),
                     pose.centre.y(), std::atan2(pose.rotation(1, 0), pose.rotation(0, 0)));
    }
  }
  // Archimedes: the submerged area is mass / rho0; floating flat, the draught is that over the
  // width, and the surface has risen by the submerged area over the tank length.
  const double submerged = mass / 1000;
  const double surface = (water_area + submerged) / length;
  const double expected_centre = surface - submerged / width + tall / 2;
  std::printf("settled centre height over the last 0.5 s: %.4f m; Archimedes (floating flat): %.4f m; difference "
              "%.4f m = %.2f dx\n",
              mean_y / samples, expected_centre, mean_y / samples - expected_centre,
              (mean_y / samples - expected_centre) / dx);
  return 0;
}
