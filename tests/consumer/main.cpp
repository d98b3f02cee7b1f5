// Builds a still-water tank with the installed library and takes a few steps.
#include <coupling/rigid_world.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <cstdio>

int main() {
  sph::Settings<2> s;
  s.dx = 0.02;
  s.eos.c0 = 20;
  sph::Simulation<2> sim(s);
  sph::fill_box<2>(sim.particles(), s, {0, 0}, {0.2, 0.1});
  sph::set_hydrostatic<2>(sim.particles(), s, 0.1);
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("dynamic"), sph::box_tank<2>({0, 0}, {0.3, 0.2}, 0.1));
  sim.initialize();
  for (int k = 0; k < 5; ++k) sim.step();
  coupling::RigidWorld world(0, -9.81, 0, 2);
  world.step(1e-4);
  std::printf("consumer: %zu particles, t = %g s\n", sim.particles().size(), sim.time());
  return sim.failure() ? 1 : 0;
}
