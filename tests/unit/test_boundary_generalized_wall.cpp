// generalized_wall (Adami, Hu & Adams 2012): eq 27 at the midpoint stage, the contact spring.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"

using boundary_tests::CompressAtMidpoint;
using boundary_tests::pool_settings;

TEST_CASE("generalized_wall: the second stage's wall pressure is eq 27 of the midpoint fluid state",
          "[boundary][generalized_wall]") {
  // Adami et al. 2012, eq (27): p_w = (sum_f p_f W_wf + g . sum_f rho_f x_wf W_wf) / sum_f W_wf, all
  // at one time level. The second stage evaluates it at t^n + dt/2, so p_f must be EOS(rho_f) of
  // the midpoint densities, not the pressures left from t^n (the wall would then be first order
  // in time and lag an impact by half a step). The driver compresses the fluid by 2% between the
  // stages, which makes the two readings differ by about 0.02 rho0 c0^2 / gamma.
  const sph::Settings<2> s = pool_settings(1e-5);
  sph::Simulation<2> sim(s);
  const Real H = Real(0.2);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.3), Real(0.3)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("generalized_wall"), tank);
  sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.3), H));
  sph::set_hydrostatic<2>(sim.particles(), s, H);
  auto driver = std::make_shared<CompressAtMidpoint>();
  sim.add_driver(driver);
  sim.initialize();
  sim.step();
  const auto& P = sim.particles();
  REQUIRE(driver->x.size() == P.size());  // no reordering inside a step
  const sph::Kernel<2> W(s.kernel, s.h());
  std::size_t checked = 0;
  double worst = 0;
  for (std::size_t w = 0; w < P.size(); ++w) {
    if (P.kind[w] != Kind::ghost) continue;
    double sw = 0, sp = 0;
    for (std::size_t f = 0; f < P.size(); ++f) {
      if (P.kind[f] != Kind::fluid) continue;
      const Vec<2> xwf = driver->x[w] - driver->x[f];
      const double wk = W.W(xwf.norm());
      if (wk <= 0) continue;
      sw += wk;
      sp += wk * (double(s.eos.pressure(driver->rho[f])) + double(driver->rho[f] * s.gravity.dot(xwf)));
    }
    if (sw <= 0) continue;
    const double expected = std::max(sp / sw, 0.0);
    worst = std::max(worst, std::abs(double(P.p[w]) - expected));
    ++checked;
  }
  CHECK(checked > 20);
  // Round-off of sums of ~20 terms of a few kPa; the stale reading is off by ~8 kPa.
  CHECK(worst < (real_is_float ? 1.0 : 1e-6));
}


TEST_CASE("wall contact spring (generalized_wall, dynamic): a fluid particle closer than dx to a wall particle is pushed out, one at rest is not",
          "[boundary][generalized_wall][dynamic]") {
  // The same spring (boundary/detail/contact_spring.hpp) for both treatments that fill the solid.
  const std::string treatment = GENERATE(as<std::string>{}, "generalized_wall", "dynamic");
  INFO("treatment " << treatment);
  // A lone particle at rho0 (p = 0) and no gravity feels no pressure from Adami's walls wherever
  // it is: that is how fluid crept into the floor at dx = 0.005 m. With contact = on the dummy
  // particle below it pushes it back (liu2012::contact_factor) once it is closer than dx; at the
  // rest position (one spacing above the dummy particle, i.e. dx/2 above the floor) nothing changes.
  // (dynamic: its wall particles start at rho0, p = 0, and a particle at rest does not compress them.)
  auto vertical_acceleration = [&treatment](bool contact, Real height_dx) {
    sph::Settings<2> s;
    s.dx = Real(0.01);
    s.gravity = Vec<2>::Zero();
    s.kernel_gradient_correction = false;
    sph::Simulation<2> sim(s);
    const Real layers = std::ceil(2 * s.h() / s.dx);
    const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.3), Real(0.2)), layers * s.dx);
    sph::TreatmentOptions o;
    o.words["wall_contact"] = contact ? "on" : "off";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment, o), tank);
    // Directly above the dummy particle nearest to (0.15, -dx/2), the first layer under the floor.
    auto& P = sim.particles();
    Vec<2> below(Real(0.15), -s.dx / 2);
    Real best = std::numeric_limits<Real>::max();
    Vec<2> site = below;
    for (std::size_t i = 0; i < P.size(); ++i)
      if ((P.x[i] - below).norm() < best) best = (P.x[i] - below).norm(), site = P.x[i];
    REQUIRE(best < s.dx);
    P.add(Vec<2>(site.x(), site.y() + s.dx / 2 + height_dx * s.dx), Vec<2>::Zero(), s.eos.rho0,
          s.eos.rho0 * s.particle_volume(), Kind::fluid);
    sim.initialize();
    sim.step();
    for (std::size_t i = 0; i < sim.particles().size(); ++i)
      if (sim.particles().kind[i] == Kind::fluid) return sim.acceleration()[i];
    return Vec<2>(Vec<2>::Zero());
  };
  // 0.2 dx above the floor: 0.7 dx from the dummy particle below.
  const Vec<2> off = vertical_acceleration(false, Real(0.2)), on = vertical_acceleration(true, Real(0.2));
  INFO("contact off: " << off.transpose() << ", on: " << on.transpose() << " m/s^2");
  CHECK(off.norm() < 1e-9);
  // contact_factor at r = 0.7 dx times r: of order 0.01 c0^2 / dx = 160 m/s^2.
  CHECK(on.y() > 10);
  CHECK(std::abs(on.x()) < 1e-6 * on.y());
  // Just above the rest position: 0.52 dx above the floor, 1.02 dx from the dummy particle, the same as off.
  CHECK(vertical_acceleration(true, Real(0.52)) == vertical_acceleration(false, Real(0.52)));
}


/// The fluid's midpoint densities of one step of a sheared layer on a generalized_wall floor.
std::vector<Real> sheared_layer_midpoint(const std::string& slip, const std::string& continuity) {
  return boundary_tests::sheared_layer_midpoint("generalized_wall", slip, continuity);
}

TEST_CASE("generalized_wall, continuity_velocity = wall: the no-slip velocity stays out of the continuity sum",
          "[boundary][generalized_wall]") {
  // With no slip the dummy particles carry 2 v_wall - v_fluid (Adami et al. 2012, eq 22) for the
  // viscous terms. With continuity_velocity = wall the continuity sum (eq 5) takes them at the
  // wall's own velocity, as under free slip, so the first stage's density rates are those of the
  // free-slip wall, bit for bit; with the default (no_slip) the sheared layer's bottom rows see the
  // mirrored velocity and their rates differ.
  boundary_tests::OneThread one;
  const auto free_slip = sheared_layer_midpoint("free_slip", "no_slip");
  const auto wall = sheared_layer_midpoint("no_slip", "wall");
  const auto mirrored = sheared_layer_midpoint("no_slip", "no_slip");
  REQUIRE(free_slip.size() == wall.size());
  REQUIRE(free_slip.size() == mirrored.size());
  const std::size_t same = boundary_tests::bit_identical(wall, free_slip);
  const std::size_t differ = free_slip.size() - boundary_tests::bit_identical(mirrored, free_slip);
  INFO(free_slip.size() << " fluid particles: " << same << " bit-identical with continuity_velocity = wall, "
                        << differ << " different with the default");
  CHECK(same == free_slip.size());
  CHECK(differ > 20);  // at least the bottom row (20 particles across 0.4 m at dx = 0.02 m)
}
