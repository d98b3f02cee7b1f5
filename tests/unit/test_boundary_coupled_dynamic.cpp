// coupled_dynamic (Liu, Shao & Chang 2012): the virtual pressure carried hydrostatically, the wall's
// velocity in the continuity sum.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"

TEST_CASE("coupled_dynamic with hydrostatic virtual pressure carries still water's pressure into the wall",
          "[boundary]") {
  // Still water at hydrostatic rest: every fluid neighbour's pressure carried hydrostatically to
  // a virtual particle, p_f + rho_f g (y_f - y_v), is rho0 g (H - y_v) up to
  // (rho_f - rho0) g |y_f - y_v| <= (rho0 g H / c0^2) g 2h: 3.9 Pa here.
  sph::Settings<2> s;
  s.dx = sph::Real(0.02);
  s.eos.c0 = 20;
  s.adaptive_dt = false;
  s.dt = 1e-6;
  sph::Simulation<2> sim(s);
  const sph::Real H = 0.3;
  const auto tank = sph::box_tank<2>(sph::Vec<2>::Zero(), sph::Vec<2>(0.4, 0.4), 3 * s.h());
  sph::TreatmentOptions o;
  o.words["virtual_pressure"] = "hydrostatic";
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("coupled_dynamic", o), tank);
  sph::fill_box<2>(sim.particles(), s, sph::Vec<2>::Zero(), sph::Vec<2>(0.4, H), {&tank});
  sph::set_hydrostatic<2>(sim.particles(), s, H);
  sim.initialize();
  sim.step();
  const auto& P = sim.particles();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == sph::Kind::fluid) continue;
    // Below the water, beside the side walls or under the floor, away from the surface's kernel.
    if (P.x[i].y() > H - 3 * s.h() || P.x[i].y() < -2 * s.h()) continue;
    if (P.x[i].y() > 0 && P.x[i].x() > 0 && P.x[i].x() < 0.4) continue;
    bool has_fluid = false;
    for (std::uint32_t j : sim.neighbours().neighbours(i))
      if (P.kind[j] == sph::Kind::fluid && (P.x[i] - P.x[j]).norm() < 2 * s.h()) has_fluid = true;
    if (!has_fluid) continue;
    const double expected = 1000 * 9.81 * (H - P.x[i].y());
    const double bound = (1000 * 9.81 * H / (20.0 * 20.0)) * 9.81 * 2 * s.h();
    CHECK(std::abs(P.p[i] - expected) < bound);
    ++checked;
  }
  CHECK(checked > 20);
}


TEST_CASE("coupled_dynamic, continuity_velocity = wall: the virtual particles' velocity stays out of the continuity sum",
          "[boundary]") {
  // The virtual particles carry the interpolated fluid velocity mirrored about the wall's (eq 20;
  // free slip mirrors its normal part only) for the viscous terms. With continuity_velocity = wall
  // the continuity sum (eq 5) takes them at the wall's own velocity, so the first stage's density
  // rates of a sheared layer are the same, bit for bit, whatever slip condition they carry; with
  // the default (their own velocity in eq 5) the mirrored velocity changes the rates of the layer's
  // bottom rows.
  OneThread one;
  const auto no_slip = boundary_tests::sheared_layer_midpoint("coupled_dynamic", "no_slip", "wall");
  const auto free_slip = boundary_tests::sheared_layer_midpoint("coupled_dynamic", "free_slip", "wall");
  const auto mirrored = boundary_tests::sheared_layer_midpoint("coupled_dynamic", "no_slip", "no_slip");
  REQUIRE(no_slip.size() == free_slip.size());
  REQUIRE(no_slip.size() == mirrored.size());
  const std::size_t same = boundary_tests::bit_identical(no_slip, free_slip);
  const std::size_t differ = no_slip.size() - boundary_tests::bit_identical(mirrored, no_slip);
  INFO(no_slip.size() << " fluid particles: " << same << " bit-identical between the two slips with "
                      << "continuity_velocity = wall, " << differ << " different with the default");
  CHECK(same == no_slip.size());
  CHECK(differ > 20);  // at least the bottom row (20 particles across 0.4 m at dx = 0.02 m)
}
