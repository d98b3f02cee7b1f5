// Still water in a closed tank with the dynamic boundary: after 1 s the pressure at the bottom
// is hydrostatic and no fluid particle has crossed a wall.
#include <catch2/catch.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/probes.hpp>
#include <sph/simulation.hpp>

#include <cmath>

using namespace sph;

namespace {

struct StillWaterResult {
  double bottom_pressure;   // mean over the last 0.1 s of the probe at the floor's centre [Pa]
  double expected;          // rho0 |g| (H - y_probe)
  std::size_t outside;      // fluid particles outside the tank's inner box at the end
  double mass_before, mass_after;
};

template <int D>
StillWaterResult still_water(Real dx, Real depth, Real width, Real c0, double end_time) {
  Settings<D> s;
  s.dx = dx;
  s.eos.c0 = c0;
  s.kernel = KernelType::wendland_c2;
  s.h_over_dx = Real(1.33);
  s.diffusion = DensityDiffusion::fourtakas;
  // The paper's kernel gradient correction: without it the lattice sum of the Wendland gradient
  // at h = 1.33 dx is 2% short, and the pressure must rise by as much to carry the weight.
  s.kernel_gradient_correction = true;
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Constant(width), water = Vec<D>::Constant(width);
  hi[D - 1] = depth + 4 * dx;
  water[D - 1] = depth;
  s.domain_lo = lo - Vec<D>::Constant(1);
  s.domain_hi = hi + Vec<D>::Constant(1);
  Simulation<D> sim(s);
  fill_box<D>(sim.particles(), s, lo, water);
  set_hydrostatic<D>(sim.particles(), s, depth);
  sim.add_boundary("tank", make_boundary_treatment<D>("dynamic"), box_tank<D>(lo, hi, 3 * s.h()));
  sim.initialize();
  auto fluid_mass = [&] {
    double m = 0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().kind[i] == Kind::fluid) m += sim.particles().m[i];
    return m;
  };
  StillWaterResult r{};
  r.mass_before = fluid_mass();
  Vec<D> probe = Vec<D>::Constant(width / 2);
  probe[D - 1] = Real(1.5) * dx;
  double sum = 0;
  int samples = 0;
  while (sim.time() < end_time) {
    sim.step();
    REQUIRE_FALSE(sim.failure());
    if (sim.time() > end_time - 0.1) {
      sum += probe_pressure<D>(sim.particles(), sim.kernel(), probe);
      ++samples;
    }
  }
  r.bottom_pressure = sum / samples;
  r.expected = s.eos.rho0 * 9.81 * (depth - probe[D - 1]);
  const auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid && ((P.x[i].array() < lo.array()).any() || (P.x[i].array() > hi.array()).any()))
      ++r.outside;
  r.mass_after = fluid_mass();
  return r;
}

}  // namespace

TEST_CASE("hydrostatic: 2D still water with dynamic walls, 1 s", "[validation]") {
  const auto r = still_water<2>(Real(0.01), Real(0.3), Real(0.6), Real(20), 1.0);
  INFO("bottom pressure " << r.bottom_pressure << " Pa, hydrostatic " << r.expected << " Pa");
  // 3%: the bound. The window mean over the last 0.1 s (> one period 4H/c0 = 0.06 s of
  // the tank's vertical acoustic mode) keeps the ringing out of the figure.
  CHECK(std::abs(r.bottom_pressure - r.expected) < 0.03 * r.expected);
  CHECK(r.outside == 0);
  CHECK(r.mass_after == r.mass_before);  // masses never change: exact
}

TEST_CASE("hydrostatic: 3D still water with dynamic walls, 1 s", "[validation]") {
  const auto r = still_water<3>(Real(0.02), Real(0.12), Real(0.16), Real(12), 1.0);
  INFO("bottom pressure " << r.bottom_pressure << " Pa, hydrostatic " << r.expected << " Pa");
  // 3% as in 2D, at a coarse 6 particles over the depth so the test runs in CI time.
  CHECK(std::abs(r.bottom_pressure - r.expected) < 0.03 * r.expected);
  CHECK(r.outside == 0);
  CHECK(r.mass_after == r.mass_before);
}
