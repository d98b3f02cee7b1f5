// ghost_mirror (eq 12 of the paper, after Colagrossi & Landrini 2003): the mirror images' fields
// and the clear errors.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"

#include <map>

// ------------------------------------------------------------------------------------------------
// ghost_mirror (eq 12)
// ------------------------------------------------------------------------------------------------

TEST_CASE("ghost_mirror: every fluid particle near a wall has its mirror image with eq (12)'s fields",
          "[boundary][ghost_mirror]") {
  for (const bool no_slip : {true, false}) {
    CAPTURE(no_slip);
    sph::Settings<2> s;
    s.dx = Real(0.01);
    sph::Simulation<2> sim(s);
    const Real L = Real(0.2);
    const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(L, L), 3 * s.h());
    sph::TreatmentOptions o;
    o.words["slip"] = no_slip ? "no_slip" : "free_slip";
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("ghost_mirror", o), tank);
    // Three particles: near the floor only, near the floor-left corner, and far from every wall.
    const Real rho0 = s.eos.rho0, m = rho0 * s.dx * s.dx;
    const Vec<2> floor_x(Real(0.1), Real(0.007)), corner_x(Real(0.004), Real(0.009)), far_x(Real(0.1), Real(0.1));
    const Vec<2> v(Real(0.3), Real(-0.4));
    sim.particles().add(floor_x, v, rho0 * Real(1.002), m, Kind::fluid);
    sim.particles().add(corner_x, v, rho0 * Real(1.001), m, Kind::fluid);
    sim.particles().add(far_x, v, rho0, m, Kind::fluid);
    sim.initialize();
    const auto& P = sim.particles();
    struct Expect {
      Vec<2> x, v;
      Real rho;   // of the fluid particle mirrored
      Vec<2> xi;  // its position
    };
    auto mirror_y = [](Vec<2> a) { return Vec<2>(a.x(), -a.y()); };
    auto mirror_x = [](Vec<2> a) { return Vec<2>(-a.x(), a.y()); };
    const Vec<2> v_floor = no_slip ? Vec<2>(-v) : mirror_y(v);
    const Vec<2> v_side = no_slip ? Vec<2>(-v) : mirror_x(v);
    const std::vector<Expect> expected = {
        {mirror_y(floor_x), v_floor, rho0 * Real(1.002), floor_x},
        {mirror_y(corner_x), v_floor, rho0 * Real(1.001), corner_x},
        {mirror_x(corner_x), v_side, rho0 * Real(1.001), corner_x},
        {-corner_x, -v, rho0 * Real(1.001), corner_x},  // through the corner, both components reversed
    };
    std::size_t active = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::ghost && P.m[i] > 0) ++active;
    CHECK(active == expected.size());  // the far particle has none
    for (const auto& e : expected) {
      bool found = false;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::ghost || P.m[i] == 0 || (P.x[i] - e.x).norm() > 1e-12) continue;
        found = true;
        CHECK((P.v[i] - e.v).norm() < 1e-12);
        // p_g = p_i + rho_i g . (x_g - x_i): the hydrostatic step across the mirror (2 rho g d
        // under the floor, none across the side wall), and rho_g from the equation of state.
        const Real pg = s.eos.pressure(e.rho) + e.rho * s.gravity.dot(e.x - e.xi);
        CHECK(P.p[i] == Approx(pg).epsilon(1e-12));
        CHECK(P.rho[i] == Approx(s.eos.density(pg)).epsilon(1e-12));
        CHECK(P.m[i] == m);
      }
      CAPTURE(e.x.transpose());
      CHECK(found);
    }
  }
}

TEST_CASE("ghost_mirror: a clear error in 3D and for a solid without outlines", "[boundary][ghost_mirror]") {
  sph::Settings<3> s3;
  sph::ParticleSet<3> P3;
  const auto tank3 = sph::box_tank<3>(Vec<3>::Zero(), Vec<3>::Constant(Real(0.1)), Real(0.03));
  CHECK_THROWS_WITH(sph::make_boundary_treatment<3>("ghost_mirror")->lay_particles(tank3, s3, 0, P3),
                    Catch::Contains("ghost_mirror") && Catch::Contains("3D"));
  sph::Settings<2> s2;
  sph::ParticleSet<2> P2;
  sph::SolidGeometry<2> bare;
  bare.signed_distance = [](const Vec<2>& x) { return -x.y(); };
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("ghost_mirror")->lay_particles(bare, s2, 0, P2),
                    Catch::Contains("outlines"));
}


TEST_CASE("ghost_mirror: a list kept with a skin gives the sums of images made afresh every step",
          "[boundary][ghost_mirror]") {
  // A small dam break in a box: the column collapses along the floor and runs up the far wall,
  // so fluid particles enter and leave the walls' reach between two searches. With a skin the
  // slots reach half the skin beyond 2h and each image is switched on where eq (12)'s condition
  // holds at that stage; without one every step makes the images afresh. The two runs sum the
  // same pairs in another order (the lists differ), so they agree to round-off grown over the
  // steps, not bit for bit: 1e-9 m of positions after 1000 steps, against dx = 2 cm.
  boundary_tests::OneThread one;
  auto run = [](Real skin, long long* builds, std::vector<std::size_t>* active) {
    sph::Settings<2> s = boundary_tests::pool_settings(2e-4);
    s.neighbour_skin = skin;
    s.time_scheme = "velocity_verlet";
    sph::Simulation<2> sim(s);
    const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(0.6), Real(0.4)), 3 * s.h());
    sim.add_boundary("tank", sph::make_boundary_treatment<2>("ghost_mirror", sph::TreatmentOptions{}), tank);
    sph::fill_box<2>(sim.particles(), s, Vec<2>(0, 0), Vec<2>(Real(0.2), Real(0.3)));
    sim.initialize();
    for (int k = 0; k < 1000; ++k) {
      sim.step();
      // The images with mass (eq (12)'s condition at the step's last evaluation).
      std::size_t a = 0;
      for (std::size_t i = 0; i < sim.particles().size(); ++i)
        a += sim.particles().kind[i] == sph::Kind::ghost && sim.particles().m[i] > 0;
      active->push_back(a);
    }
    *builds = sim.neighbour_builds();
    std::map<std::uint32_t, Vec<2>> x;  // by particle id: the runs reorder by cell at different steps
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == sph::Kind::fluid) x[P.id[i]] = P.x[i];
    return x;
  };
  long long kept = 0, fresh = 0;
  std::vector<std::size_t> active_kept, active_fresh;
  const auto xs = run(Real(0.1), &kept, &active_kept);
  const auto xf = run(Real(0), &fresh, &active_fresh);
  CHECK(kept < fresh / 4);  // the point of the skin: few searches
  // The same images at every step: a fluid particle that came within 2h between two searches
  // had its slot (the margin), and one that left lost its image.
  std::size_t steps_differing = 0;
  for (std::size_t k = 0; k < active_kept.size(); ++k) steps_differing += active_kept[k] != active_fresh[k];
  INFO(steps_differing << " of " << active_kept.size() << " steps with another number of active images");
  CHECK(steps_differing == 0);
  REQUIRE(xs.size() == xf.size());
  Real worst = 0, front = 0;
  for (const auto& [id, x] : xs) {
    worst = std::max(worst, (x - xf.at(id)).norm());
    front = std::max(front, x.x());
  }
  CHECK(front > Real(0.3));  // the surge has run along the floor (the column's foot was at 0.2 m)
  INFO("largest position difference " << worst << " m, " << kept << " and " << fresh << " searches");
  CHECK(worst < (boundary_tests::real_is_float ? Real(1e-4) : Real(1e-9)));
}
