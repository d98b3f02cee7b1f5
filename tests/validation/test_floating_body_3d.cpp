// A body in 3D still water, coupled two-way with Bullet free in six degrees of freedom: a cube of
// density 500 settles at its Archimedes draught, mass / (rho0 a^2) = a / 2 (the 3D form of
// apps/examples/floating_box_3d.cpp, in a smaller tank). Coarse: a/dx = 8, c0 = 20 m/s; coupled
// dynamic treatment with coupling::body_treatment_options() on the cube, dynamic on the tank.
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

TEST_CASE("a cube of density 500 settles at its Archimedes draught in 3D", "[validation][coupling]") {
  // A tank 0.45 m x 0.45 m (0.4 m high), water 0.25 m deep, the cube 0.15 m across in its middle:
  // 0.15 m of water beside each face and 0.175 m under it, and its faces on the lattice's cell faces
  // (x, y from 0.15 to 0.3 m) so that the water fills up to them.
  const double dx = 0.01875, length = 0.45, height = 0.4, depth = 0.25, a = 0.15, rho_body = 500;
  Settings<3> s;
  s.dx = Real(dx);
  s.eos.c0 = 20;  // 10 sqrt(g depth) and more
  Simulation<3> sim(s);
  const auto tank = box_tank<3>(Vec<3>::Zero(), Vec<3>(Real(length), Real(length), Real(height)), 3 * s.h());
  sim.add_boundary("tank", make_boundary_treatment<3>("dynamic"), tank);
  auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
  const double mass = rho_body * a * a * a, submerged = mass / double(s.eos.rho0);
  // Released flat and at rest, a/8 above its equilibrium (the surface raised by the submerged
  // volume, a/2 of the cube below it), so that it has to find it.
  const double surface_estimate = depth + submerged / (length * length);
  const double z0 = surface_estimate - submerged / (a * a) + a / 2 + a / 8;
  btTransform start;
  start.setIdentity();
  start.setOrigin(btVector3(length / 2, length / 2, z0));
  const btVector3 half(a / 2, a / 2, a / 2);
  btRigidBody& cube = world->create_body(std::make_unique<btBoxShape>(half), mass, start);
  auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
  const auto solid = coupling::box_solid(coupling::pose_of<3>(cube), Vec<3>::Constant(Real(a / 2)));
  bodies->attach(sim, cube, "cube", make_boundary_treatment<3>("coupled_dynamic", coupling::body_treatment_options()),
                 solid);
  fill_box<3>(sim.particles(), s, Vec<3>::Zero(), Vec<3>(Real(length), Real(length), Real(depth)), {&tank, &solid});
  set_hydrostatic<3>(sim.particles(), s, Real(depth));
  sim.initialize();
  const double water_volume = double(sim.particles().count(Kind::fluid)) * dx * dx * dx;
  // The free surface at rest with the cube floating: the water and the submerged volume over the
  // tank's area.
  const double surface = (water_volume + submerged) / (length * length);
  const double duration = 2.5, from = 1.5;
  double sum = 0, tilt = 0;
  int n = 0;
  double next = 0;
  while (sim.time() < duration) {
    sim.step();
    REQUIRE(!sim.failure());
    if (sim.time() >= next) {
      next += 0.01;
      const auto pose = coupling::pose_of<3>(cube);
      if (std::fmod(sim.time(), 0.25) < 0.01)
        UNSCOPED_INFO("t " << sim.time() << " s: centre " << pose.centre.transpose() << " m, R_zz "
                           << pose.rotation(2, 2));
      if (sim.time() >= from) {
        sum += pose.centre.z();
        tilt = std::acos(std::min(1.0, std::abs(double(pose.rotation(2, 2)))));
        ++n;
      }
    }
  }
  // The draught at the centre, surface + a/2 - centre height: at density 500 it is the flat
  // draught at any attitude (every plane through a cube's centre halves it), and the cube may
  // roll, flat being unstable at specific gravity 0.5 (GM = -a/12; apps/examples/floating_box_3d.cpp).
  const double draught = surface + a / 2 - sum / n, archimedes = submerged / (a * a);
  INFO("draught " << draught << " m, Archimedes " << archimedes << " m: error " << (draught - archimedes) / a
                  << " a = " << (draught - archimedes) / dx << " dx; tilt at the end " << tilt << " rad");
  // The bound, 0.05 a = 7.5 mm = 0.4 dx here. The test runs the library's default scheme, the
  // predictor-corrector: measured +0.022 a (0.18 dx deep); velocity Verlet read -0.015 a (the cube
  // 0.12 dx high). The mean over the last second removes the remaining heave
  // oscillation (period about 0.6 s). The bias is a fraction of dx, so at coarse dx it is a large
  // part of the bound: at a/dx = 6 (dx = 0.025 m, where this test ran before) velocity Verlet read
  // -0.053 a, its cube at rest from 1.5 s, and the predictor-corrector -0.032 a, its cube still
  // sinking 1 mm/s at 2.5 s; the same cube dropped from above into the example's wider tank floats
  // higher still (floating_box_3d --dx 0.025 --tilt 0: -0.08 a), the reason this test releases it
  // near its equilibrium.
  CHECK(std::abs(draught - archimedes) < 0.05 * a);
}
