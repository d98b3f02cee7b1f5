// dynamic (Crespo et al. 2007): the wall particles' density with wall_diffusion.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"

TEST_CASE("dynamic with wall_diffusion: a compressed floor relaxes toward the water above it",
          "[boundary][dynamic]") {
  // The floor's top layer of dynamic particles starts 2% compressed (as a passed surge leaves it)
  // under still water. With the fluid's density diffusion also on them (Fourtakas, hydrostatic part
  // removed) their density falls back toward the value carried hydrostatically from the fluid
  // faster than by continuity alone.
  auto floor_excess = [](bool diffused) {
    sph::Settings<2> s;
    s.dx = Real(0.02);
    s.eos.c0 = 20;
    s.diffusion = sph::DensityDiffusion::fourtakas;
    sph::Simulation<2> sim(s);
    const Real H = Real(0.2);
    const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.3)), 3 * s.h());
    sph::TreatmentOptions o;
    o.words["wall_diffusion"] = diffused ? "on" : "off";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("dynamic", o), tank);
    sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.4), H));
    sph::set_hydrostatic<2>(sim.particles(), s, H);
    sim.initialize();
    auto& P = sim.particles();
    std::vector<Real> start(P.size(), 0);
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::dynamic && P.x[i].y() < 0 && P.x[i].y() > -s.dx && P.x[i].x() > 0 &&
          P.x[i].x() < Real(0.4)) {  // the floor's top layer, the one the fluid touches
        start[P.id[i]] = P.rho[i];
        P.rho[i] *= Real(1.02);
      }
    for (int k = 0; k < 400; ++k) sim.step();
    REQUIRE_FALSE(sim.failure().has_value());
    double excess = 0;
    int n = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (start[P.id[i]] > 0) {
        excess += (P.rho[i] - start[P.id[i]]) / start[P.id[i]];
        ++n;
      }
    return excess / n;
  };
  const double off = floor_excess(false), on = floor_excess(true);
  INFO("floor density excess after 400 steps (0.1 s): continuity alone " << off << ", with wall_diffusion " << on);
  // Measured: 0.35% of the 2% left by continuity alone (the over-pressure pushes the water up, and
  // the divergence brings part of it back), 0.12% with wall_diffusion. Where the surge has pushed
  // the water off the floor there is no such divergence: the dam break's floor kept many times the
  // pressure of the column above, less with the option (studies/near_wall/results.md, "Near the
  // floor after the surge").
  CHECK(off > 0.002);     // part of the compression stays
  CHECK(on < 0.5 * off);  // the diffusion takes away more than half of what stays
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("dynamic", {{}, {{"wall_diffusion", "maybe"}}}),
                    Catch::Contains("maybe") && Catch::Contains("off, on"));
}

