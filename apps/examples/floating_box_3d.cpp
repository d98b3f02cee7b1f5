// Example of the coupling API in 3D: your own Bullet body floating in SPH water.
//
//   floating_box_3d [--density 500] [--dx 0.02] [--end 2.5] [--tilt 0.2] [--out floating_box_3d.csv]
//                   [--repulsion approaching_contact] [--threads N]
//
// A cube 0.15 m across of the given density (kg/m^3), tilted by --tilt rad about the x axis, is
// released just above still water 0.3 m deep in a tank 0.6 m x 0.6 m (0.55 m high). The cube is
// an ordinary btRigidBody (a btBoxShape; in 3D its mass is in kg and its inertia a tensor, like
// the fluid's particle masses rho0 dx^3) free in all six degrees of freedom;
// coupling::CoupledBodies<3> lays its virtual particles with the coupled dynamic treatment and
// exchanges force, torque (a vector) and pose with Bullet at every step. Writes t, the centre, the
// tilt, the load and its torque every 0.01 s to the CSV file and prints the draught it settles at
// beside Archimedes' (mass / (rho0 edge^2)).
//
// The default dx = 0.02 m puts 7.5 particles across the cube, 3.75 in its draught and 15 in the
// water depth. The cube
// floats a fraction of dx too high: at dx = 0.025 m (6 across) this drop gives a draught 0.08 a
// short of Archimedes' (--tilt 0; --repulsion contact the same), while released at rest near its
// equilibrium in a smaller tank (tests/validation/test_floating_body_3d.cpp) it comes within
// 0.032 a. Use a finer dx (0.015 m, 10 across, costs about 3x) for a draught to a few percent.
//
// A cube of density 500 does not float flat: its metacentric height is
// GM = KB + BM - KG = a (s/2 + 1/(12 s) - 1/2) = -a/12 at specific gravity s = 0.5 (flat is
// stable only for s < 0.211 or s > 0.789), so a tilted release rolls it towards an edge-up
// attitude, a rotation about a horizontal axis. The draught printed is measured at the centre,
// free surface + a/2 - centre height, which equals the flat draught mass / (rho0 a^2) at any
// attitude for s = 0.5: every plane through a cube's centre cuts it in halves of equal volume.
#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <CLI/CLI.hpp>

#include <omp.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

int main(int argc, char** argv) {
  double density = 500, dx = 0.02, end = 2.5, tilt = 0.2;
  int threads = 0;
  std::string out = "floating_box_3d.csv", repulsion = "approaching_contact";
  CLI::App cli("A cube of your own Bullet body floating in 3D SPH water (the coupling API example in 3D).",
               "floating_box_3d");
  cli.add_option("--density", density, "the cube's density [kg/m^3]; below 1000 it floats")
      ->check(CLI::Range(1e-3, 999.999))
      ->capture_default_str();
  cli.add_option("--dx", dx, "particle spacing [m]")->check(CLI::Range(1e-3, 0.03))->capture_default_str();
  cli.add_option("--end", end, "simulated time [s]")->check(CLI::Range(1e-6, 1e4))->capture_default_str();
  cli.add_option("--tilt", tilt, "initial rotation about the x axis [rad]")
      ->check(CLI::Range(-1.5, 1.5))
      ->capture_default_str();
  cli.add_option("--repulsion", repulsion, "the coupled dynamic treatment's repulsion on the cube")
      ->check(CLI::IsMember({"approaching_contact", "contact", "approaching", "always"}))
      ->capture_default_str();
  cli.add_option("--threads", threads, "OpenMP threads (default: OMP_NUM_THREADS or all cores)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--out", out, "CSV file of t, centre, tilt, force and torque")->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help prints and exits 0; a bad option or value exits 2 with CLI11's message.
    return cli.exit(e) == 0 ? 0 : 2;
  }
  if (threads > 0) omp_set_num_threads(threads);
  // Over the ranks mpirun (or srun) started, if any: the run is split among them
  // (Simulation::distribute) and rank 0 speaks and writes for it.
  const auto ranks = sph::launched_ranks();
  const bool root = !ranks || ranks->rank() == 0;
  if (!root && (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))) return 1;
  using sph::Real;
  using sph::Vec;
  // 0.55 m high: tilted by 0.2 rad and released dx above the water the cube's top edge is at
  // 0.50 m, clear of the lid (add_body refuses a body that reaches into a wall).
  const double length = 0.6, width = 0.6, height = 0.55, depth = 0.3, edge = 0.15;

  // 1. The SPH side: settings (gravity along -z in 3D), the tank as a fixed boundary.
  sph::Settings<3> s;
  s.dx = Real(dx);
  s.eos.c0 = 20;  // about 10 sqrt(g depth)
  sph::Simulation<3> sim(s);
  const auto tank = sph::box_tank<3>(Vec<3>(0, 0, 0), Vec<3>(Real(length), Real(width), Real(height)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<3>("dynamic"), tank);

  // 2. The Bullet side: a world with the case's gravity (a Vec<3>, so a 3D world: bodies are
  //    free) and your body, here a cube released just above the water, its lowest edge dx above
  //    the surface.
  auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
  const double mass = density * edge * edge * edge;  // kg
  const double lowest = 0.5 * edge * (std::cos(tilt) + std::abs(std::sin(tilt)));
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(length / 2, width / 2, depth + lowest + dx));
  start.setRotation(btQuaternion(btVector3(1, 0, 0), tilt));
  const btVector3 half(edge / 2, edge / 2, edge / 2);
  btBoxShape shape(half);
  btVector3 inertia;
  shape.calculateLocalInertia(mass, inertia);  // m a^2 / 6 about every axis: exact for a box
  btRigidBody cube(btRigidBody::btRigidBodyConstructionInfo(mass, nullptr, &shape, inertia));
  cube.setCenterOfMassTransform(start);

  // 3. Attach it: its solid in the lab frame where it now is (coupling::box_solid, the same box
  //    as the btBoxShape), and a treatment with the options measured best for bodies
  //    (coupling::body_treatment_options, docs/water_entry.md).
  const auto solid = coupling::box_solid(coupling::pose_of<3>(cube), Vec<3>::Constant(Real(edge / 2)));
  sph::TreatmentOptions options = coupling::body_treatment_options();
  options.words["repulsion"] = repulsion;
  auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
  const auto index =
      bodies->attach(sim, cube, "cube", sph::make_boundary_treatment<3>("coupled_dynamic", options), solid);

  // 4. The water, then run.
  sph::fill_box<3>(sim.particles(), s, Vec<3>(0, 0, 0), Vec<3>(Real(length), Real(width), Real(depth)),
                   {&tank, &solid});
  sph::set_hydrostatic<3>(sim.particles(), s, Real(depth));
  const double water_volume = double(sim.particles().count(sph::Kind::fluid)) * dx * dx * dx;
  std::fprintf(stderr, "floating_box_3d: %zu particles (%zu fluid), cube %.0f kg/m^3, mass %.3f kg, to t = %.2f s, %d rank(s)\n",
               sim.particles().size(), sim.particles().count(sph::Kind::fluid), density, mass, end,
               ranks ? ranks->size() : 1);
  if (ranks) sim.distribute(ranks);
  sim.initialize();
  std::ofstream csv;
  if (root) csv.open(out);
  csv.precision(12);
  csv << "t,x,y,z,tilt,fx,fy,fz,tx,ty,tz\n";
  // The tilt: the angle between the cube's z axis and the vertical (any rotation about a
  // horizontal axis shows in it).
  auto tilt_of = [](const sph::RigidPose<3>& p) { return std::acos(std::min(Real(1), std::abs(p.rotation(2, 2)))); };
  const auto wall0 = std::chrono::steady_clock::now();
  double next = 0, mean_z = 0, mean_tilt = 0;
  int samples = 0;
  while (sim.time() < end) {
    sim.step();
    if (sim.failure()) {
      std::fprintf(stderr, "error: %s\n", sim.failure()->c_str());
      return 3;
    }
    if (sim.time() >= next) {
      next += 0.01;
      const auto pose = coupling::pose_of<3>(cube);
      const auto& load = sim.load(index);
      csv << sim.time() << ',' << pose.centre.x() << ',' << pose.centre.y() << ',' << pose.centre.z() << ','
          << tilt_of(pose) << ',' << load.force.x() << ',' << load.force.y() << ',' << load.force.z() << ','
          << load.torque.x() << ',' << load.torque.y() << ',' << load.torque.z() << '\n';
      if (sim.time() > end - 0.5) {
        mean_z += pose.centre.z();
        mean_tilt += tilt_of(pose);
        ++samples;
      }
      if (std::fmod(sim.time(), 0.25) < 0.01)
        std::fprintf(stderr, "  t = %.2f s: centre (%.4f, %.4f, %.4f) m, tilt %.3f rad, %.0f s wall\n", sim.time(),
                     pose.centre.x(), pose.centre.y(), pose.centre.z(), tilt_of(pose),
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
    }
  }
  mean_z /= samples;
  mean_tilt /= samples;
  // Archimedes: the submerged volume is mass / rho0; floating flat, the draught is that over the
  // base area edge^2, and the free surface has risen by the submerged volume over the tank's area.
  const double submerged = mass / double(s.eos.rho0);
  const double surface = (water_volume + submerged) / (length * width);
  const double archimedes = submerged / (edge * edge);
  const double draught = surface + edge / 2 - mean_z;  // at the centre (see the top of this file)
  std::printf("settled over the last 0.5 s: centre height %.4f m, tilt %.3f rad; draught %.4f m, Archimedes "
              "mass/(rho0 a^2) %.4f m; difference %.4f m = %.2f dx = %.3f a\n",
              mean_z, mean_tilt, draught, archimedes, draught - archimedes, (draught - archimedes) / dx,
              (draught - archimedes) / edge);
  const auto entered = sim.entered();  // over every rank
  std::printf("fluid particles ever inside the cube or the tank: %lld\n", static_cast<long long>(entered));
  return 0;
}
