// The fluid's load on a submerged body held still: the hydrostatic check of a treatment on a body.
//
//   held_body [--boundary coupled_dynamic] [--slip free_slip] [--interpolation mls]
//             [--virtual-pressure interpolated] [--repulsion always] [--repulsive-depth 0.5] [--repulsion-scale 1]
//             [--dx 0.01] [--c0 20] [--kgc 1] [--wall-tension 1] [--end 1.0] [--release 0]
//
// A cylinder D = 0.2 m at mid-depth of still water 0.3 m deep in a 1.0 m x 0.5 m tank (dynamic
// walls); the body is added with Simulation::add_body and no driver, so it stays where it is.
// Prints the vertical load over the buoyancy rho0 g pi r^2 every 0.1 s and, last, its mean over
// the second half of the run (the load rings at the tank's acoustic modes: judge the mean).
//
// With --release 1 the cylinder is instead a Bullet body of the water's density (neutrally
// buoyant), released at rest: the set-up of the neutral-buoyancy test in
// tests/validation/test_floating_bodies.cpp. It prints the centre's excursion from its start
// every 0.1 s and, last, the largest excursion in units of D.
#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace sph;
  std::string boundary = "coupled_dynamic";
  TreatmentOptions o;
  o.words["slip"] = "free_slip";
  double dx = 0.01, c0 = 20, end = 1.0;
  bool kgc = true, wall_tension = true, release = false;
  CLI::App cli("The load on a submerged cylinder held still in still water, or released (docs/water_entry.md).",
               "held_body");
  cli.add_option("--boundary", boundary, "the body's boundary treatment")
      ->check(CLI::IsMember(boundary_treatment_names()))
      ->capture_default_str();
  // One flag per treatment option, from the treatments' own declarations (key with '-' for '_',
  // e.g. --virtual-pressure), checked again by make_boundary_treatment below.
  for (const auto& opt : boundary_treatment_options()) {
    std::string flag = "--" + opt.key;
    std::replace(flag.begin(), flag.end(), '_', '-');
    std::string users;
    for (const auto& t : opt.treatments) users += (users.empty() ? "" : ", ") + t;
    const std::string what = users + ": " + opt.description;
    const std::string key = opt.key;
    if (opt.is_word())
      cli.add_option_function<std::string>(flag, [&o, key](const std::string& v) { o.words[key] = v; }, what)
          ->check(CLI::IsMember(opt.choices));
    else
      cli.add_option_function<double>(flag, [&o, key](double v) { o.numbers[key] = v; }, what)
          ->check(CLI::Range(opt.min, opt.max));
  }
  cli.add_option("--dx", dx, "particle spacing [m]")->check(CLI::Range(1e-4, 0.05))->capture_default_str();
  cli.add_option("--c0", c0, "numerical sound speed [m/s]")->check(CLI::Range(0.1, 1e4))->capture_default_str();
  cli.add_option("--kgc", kgc, "kernel gradient correction (0 or 1)")->capture_default_str();
  cli.add_option("--wall-tension", wall_tension, "fluid tension enters the wall pairs (0 or 1)")->capture_default_str();
  cli.add_option("--end", end, "simulated time [s]")->check(CLI::Range(1e-6, 1e4))->capture_default_str();
  cli.add_option("--release", release, "release the body at t = 0 instead of holding it (0 or 1)")->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;  // --help: 0; a bad option or value: 2
  }
  try {
    (void)make_boundary_treatment<2>(boundary, o);  // an unknown option value is named here
  } catch (const std::exception& e) {
    std::fprintf(stderr, "held_body: %s\n", e.what());
    return 2;
  }
  // Over the ranks mpirun (or srun) started, if any: the run is split among them
  // (Simulation::distribute) and rank 0 speaks and writes for it.
  const auto ranks = launched_ranks();
  const bool root = !ranks || ranks->rank() == 0;
  if (!root && (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr))) return 1;
  const double length = 1.0, depth = 0.3, height = 0.5, r = 0.1, xc = 0.5, yc = 0.15;
  Settings<2> s;
  s.dx = Real(dx);
  s.eos.c0 = Real(c0);
  s.kernel_gradient_correction = kgc;
  s.wall_tension = wall_tension;
  Simulation<2> sim(s);
  const auto tank = box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(length), Real(height)), 3 * s.h());
  sim.add_boundary("tank", make_boundary_treatment<2>("dynamic"), tank);
  const auto solid = circle_solid(Vec<2>(Real(xc), Real(yc)), Real(r), s.dx);
  RigidPose<2> pose;
  pose.centre = Vec<2>(Real(xc), Real(yc));
  const double pi = std::acos(-1.0), buoyancy = 1000 * 9.81 * pi * r * r;
  // The water around the body, then steps to `end` with `each` called after every step.
  auto run = [&](const auto& each) {
    fill_box<2>(sim.particles(), s, Vec<2>(0, 0), Vec<2>(Real(length), Real(depth)), {&tank, &solid});
    set_hydrostatic<2>(sim.particles(), s, Real(depth));
    if (ranks) sim.distribute(ranks);
    sim.initialize();
    while (sim.time() < end) {
      sim.step();
      if (sim.failure()) {
        std::fprintf(stderr, "error: %s\n", sim.failure()->c_str());
        return false;
      }
      each();
    }
    return true;
  };
  double next = 0.1;
  if (release) {
    auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
    btTransform start;
    start.setIdentity();
    start.setOrigin(btVector3(xc, yc, 0));
    btRigidBody& cylinder = world->create_body(coupling::circle_shape(r), 1000 * pi * r * r, start);
    auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
    bodies->attach(sim, cylinder, "cylinder", make_boundary_treatment<2>(boundary, o), solid);
    double worst = 0;
    const bool ok = run([&] {
      const double dy = coupling::pose_of<2>(cylinder).centre.y() - yc;
      worst = std::max(worst, std::abs(dy));
      if (sim.time() >= next) {
        std::printf("t = %.2f s: centre %+.4f D from its start\n", sim.time(), dy / (2 * r));
        next += 0.1;
      }
    });
    if (!ok) return 3;
    std::printf("largest excursion over t in [0, %.2f] s: %.4f D\n", end, worst / (2 * r));
    return 0;
  }
  const auto body = sim.add_body("cylinder", make_boundary_treatment<2>(boundary, o), solid, pose);
  double sum = 0;
  long n = 0;
  const bool ok = run([&] {
    const double ratio = sim.load(body).force.y() / buoyancy;
    if (sim.time() >= next) {
      std::printf("t = %.2f s: vertical load / buoyancy %.4f\n", sim.time(), ratio);
      next += 0.1;
    }
    if (sim.time() > end / 2) {
      sum += ratio;
      ++n;
    }
  });
  if (!ok) return 3;
  std::printf("mean vertical load / buoyancy over t in [%.2f, %.2f] s: %.4f\n", end / 2, end, sum / n);
  return 0;
}
