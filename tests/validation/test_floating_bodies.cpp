// Bodies in still water, coupled two-way with Bullet: a cylinder of density 500 settles at its
// Archimedes draught (half submerged), and a neutrally buoyant one released at rest stays where it
// is. Coarse: D/dx = 20, c0 = 20 m/s; coupled dynamic treatment on the body, dynamic on the tank.
#include <catch2/catch.hpp>

#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <cmath>
#include <memory>
#include <vector>

using namespace sph;

namespace {

constexpr double pi = 3.14159265358979323846;

struct Float {
  std::vector<double> t, y;  // centre height over time
  double water_area;         // fluid particles times dx^2
};

// A cylinder of diameter D and density rho_body released at rest with its centre at y0 in water
// `depth` deep in a tank `length` wide; its centre height sampled every 0.01 s.
Float release_cylinder(double rho_body, double y0, double duration, double dx = 0.01) {
  const double length = 1.0, depth = 0.3, height = 0.5, D = 0.2, r = D / 2, xc = length / 2;
  Settings<2> s;
  s.dx = Real(dx);
  s.eos.c0 = 20;  // 10 sqrt(g depth) and more
  Simulation<2> sim(s);
  const auto tank = box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(length), Real(height)), 3 * s.h());
  sim.add_boundary("tank", make_boundary_treatment<2>("dynamic"), tank);
  auto world = std::make_shared<coupling::RigidWorld>(0, -9.81, 0, 2);
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(xc, y0, 0));
  btRigidBody& body = world->create_body(coupling::circle_shape(r), rho_body * pi * r * r, start);
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  const auto solid = circle_solid(Vec<2>(Real(xc), Real(y0)), Real(r), s.dx);
  // Free slip, as in the water entry: no boundary layer is resolved at D/dx = 20, and a no-slip
  // wall with artificial viscosity pushes the fluid off the body (the load on the body held still
  // at mid-depth with no slip and with free slip: docs/water_entry.md, "Bodies at rest";
  // apps/held_body).
  // The body treatment of the water_entry case (coupling::body_treatment_options: free slip,
  // approaching_contact repulsion, hydrostatic virtual pressure; docs/water_entry.md). With the
  // paper-strict options (repulsion always, MLS virtual pressure) the neutrally buoyant cylinder
  // below sinks: the repulsion holds the fluid off the body at rest and biases its load
  // (apps/held_body --release 1; docs/water_entry.md, "Bodies at rest").
  bodies->attach(sim, body, "cylinder", make_boundary_treatment<2>("coupled_dynamic", coupling::body_treatment_options()),
                 solid);
  fill_box<2>(sim.particles(), s, Vec<2>(0, 0), Vec<2>(Real(length), Real(depth)), {&tank, &solid});
  set_hydrostatic<2>(sim.particles(), s, Real(depth));
  sim.initialize();
  Float f;
  f.water_area = double(sim.particles().count(Kind::fluid)) * s.dx * s.dx;
  double next = 0;
  while (sim.time() < duration) {
    if (sim.time() >= next) {
      f.t.push_back(sim.time());
      f.y.push_back(coupling::pose_of<2>(body).centre.y());
      next += 0.01;
    }
    sim.step();
    REQUIRE(!sim.failure());
  }
  return f;
}

double mean_after(const Float& f, double t0) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < f.t.size(); ++k)
    if (f.t[k] >= t0) {
      sum += f.y[k];
      ++n;
    }
  return sum / n;
}

}  // namespace

TEST_CASE("a cylinder of density 500 settles at its Archimedes draught", "[validation][coupling]") {
  const double D = 0.2, r = D / 2, length = 1.0;
  // Released at rest a quarter radius above its equilibrium, so that it has to find it.
  const auto f = release_cylinder(500, 0.3 + r / 4, 3.0);
  // Half submerged: the centre on the free surface, which the half-submerged cylinder raises to
  // (water area + pi r^2 / 2) / length.
  const double surface = (f.water_area + pi * r * r / 2) / length;
  const double settled = mean_after(f, 2.0);
  INFO("settled centre " << settled << " m, free surface " << surface << " m: draught error "
                         << (settled - surface) / D << " D");
  // The bound, 0.05 D = 1 cm = 1 dx here: the mean over the last second removes the
  // remaining heave oscillation (period about 0.6 s).
  CHECK(std::abs(settled - surface) < 0.05 * D);
}

// The bound asks for the vertical load to match the weight to about 0.5%. Measured with this
// set-up (apps/held_body --release 1 --virtual-pressure hydrostatic --repulsion approaching_contact):
// 0.0057 D (0.011 D with --repulsion approaching); with the paper-strict options 0.10 D.
TEST_CASE("a neutrally buoyant cylinder released at rest stays put for 1 s", "[validation][coupling]") {
  const double D = 0.2, y0 = 0.15;  // centre at mid-depth, 0.05 m of water above and below
  const auto f = release_cylinder(1000, y0, 1.0);
  double worst = 0;
  for (std::size_t k = 0; k < f.y.size(); ++k) {
    worst = std::max(worst, std::abs(f.y[k] - y0));
    if (k % 10 == 0) UNSCOPED_INFO("t " << f.t[k] << " s: centre " << (f.y[k] - y0) / D << " D from its start");
  }
  INFO("largest excursion " << worst / D << " D");
  // The bound: 0.05 D over 1 s.
  CHECK(worst < 0.05 * D);
}
