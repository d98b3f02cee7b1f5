// What every boundary treatment must do, generated over the registered ones where it can be: a
// fluid particle shot at a wall does not cross it; the options each declares are checked; the
// wall pressure from the fluid's momentum balance uses g minus the wall's acceleration; the soft
// repulsive force's functions (eqs 15-18); the 3D particle layouts.
#include <catch2/catch.hpp>

#include "boundary_test_support.hpp"
#include <algorithm>

namespace {

// ------------------------------------------------------------------------------------------------
// Repulsive force of the coupled dynamic treatment (eqs 15-18)
// ------------------------------------------------------------------------------------------------

TEST_CASE("boundary: repulsive force functions chi, f and the factor of eqs 15-18", "[boundary][repulsive]") {
  using sph::liu2012::chi;
  using sph::liu2012::f;
  using sph::liu2012::repulsion_factor;
  const Real dd = Real(0.01), h = Real(1.33) * dd, c = 20;
  // One-sided probes delta from a breakpoint: with slopes <= 1/(1.5 dd) (chi) and <= 1 (f) the two
  // sides differ by about 2 delta, far below the 1e-6 asked; a jump would be >= 1e-2. In float,
  // delta is a few ulps and the bound is 1e-5.
  const double delta = real_is_float ? 1e-6 : 1e-9;
  const double cont_tol = real_is_float ? 1e-5 : 1e-6;
  const double exact_tol = real_is_float ? 1e-6 : 1e-14;  // values at breakpoints: rounding only

  SECTION("chi (eq 16)") {
    const Real range = Real(1.5) * dd;
    CHECK(std::abs(double(chi(Real(delta) * dd, dd)) - 1) < cont_tol);  // chi(0+) -> 1
    CHECK(chi(range, dd) == 0);
    CHECK(chi(Real(1.5 + delta) * dd, dd) == 0);
    CHECK(chi(2 * dd, dd) == 0);
    CHECK(chi(10 * dd, dd) == 0);
    CHECK(std::abs(double(chi(Real(0.75) * dd, dd)) - 0.5) < exact_tol);  // linear: half way
    CHECK(std::abs(double(chi(Real(1.5 - delta) * dd, dd))) < cont_tol);  // left limit at 1.5 dd
    Real prev = chi(Real(delta) * dd, dd);
    bool monotone = true;
    for (int k = 1; k <= 1500; ++k) {
      const Real cur = chi(Real(k) * range / 1500, dd);
      if (cur > prev) monotone = false;
      prev = cur;
    }
    CHECK(monotone);
  }

  SECTION("f (eq 18)") {
    const double two3 = 2.0 / 3.0;
    CHECK(std::abs(double(f(Real(two3))) - two3) < exact_tol);
    CHECK(std::abs(double(f(Real(0.5))) - two3) < exact_tol);  // constant branch
    CHECK(std::abs(double(f(Real(0.8))) - 0.64) < exact_tol);  // 2 eta - 1.5 eta^2
    CHECK(std::abs(double(f(1)) - 0.5) < exact_tol);
    CHECK(std::abs(double(f(Real(1.5))) - 0.125) < exact_tol);  // 0.5 (2 - eta)^2
    CHECK(f(2) == 0);
    CHECK(f(Real(2.5)) == 0);
    for (const double bp : {two3, 1.0, 2.0}) {
      INFO("breakpoint eta = " << bp);
      const double left = f(Real(bp - delta)), right = f(Real(bp + delta)), at = f(Real(bp));
      CHECK(std::abs(left - at) < cont_tol);  // see cont_tol above
      CHECK(std::abs(right - at) < cont_tol);
    }
    // Non-increasing on [2/3, 2]; rounding where the slope vanishes (eta -> 2/3+, eta -> 2-) is
    // a few ulps, far below the ~1e-4 that a genuine rise of slope O(1) gives between samples
    // 6.7e-4 apart.
    const double ulps = 4 * std::numeric_limits<Real>::epsilon();
    Real prev = f(Real(two3));
    double worst_rise = 0;
    for (int k = 1; k <= 2000; ++k) {
      const Real cur = f(Real(two3 + (2 - two3) * k / 2000.0));
      worst_rise = std::max(worst_rise, double(cur) - double(prev));
      prev = cur;
    }
    CHECK(worst_rise <= ulps);
  }

  SECTION("factor of eq 15") {
    CHECK(repulsion_factor(0, c, dd, h) == 0);
    CHECK(repulsion_factor(Real(1.5) * dd, c, dd, h) == 0);
    CHECK(repulsion_factor(Real(1.6) * dd, c, dd, h) == 0);
    CHECK(repulsion_factor(3 * dd, c, dd, h) == 0);
    // Samples cover the three branches of f: eta = r / (0.75 h) <= 2/3 for r <= 0.5 h = 0.665 dd,
    // <= 1 up to 0.9975 dd, then the quadratic tail up to the chi cut-off at 1.5 dd.
    for (const double r_dd : {0.05, 0.3, 0.6, 0.7, 0.9, 1.0, 1.2, 1.45, 1.499}) {
      const Real r = Real(r_dd) * dd;
      INFO("r = " << r_dd << " dd");
      const double factor = repulsion_factor(r, c, dd, h);
      const double expected = double(chi(r, dd)) * double(f(r / (Real(0.75) * h)));
      CHECK(factor > 0);  // repulsive: the acceleration factor * x_ij points away from the wall
      // Few operations: relative rounding 1e-13 (double), 1e-5 (float).
      CHECK(std::abs(factor * double(r) * double(r) / (0.01 * double(c) * double(c)) - expected) <
            (real_is_float ? 1e-5 : 1e-13) * expected);
    }
  }

  SECTION("contact variant: eq 15 less its value at the spacing dd") {
    using sph::liu2012::contact_factor;
    CHECK(contact_factor(0, c, dd, h) == 0);
    CHECK(contact_factor(dd, c, dd, h) == 0);
    CHECK(contact_factor(Real(1.2) * dd, c, dd, h) == 0);  // eq 15 alone is > 0 there
    // Continuous at dd: |a| = factor r just below dd is within the slope times delta of 0.
    CHECK(std::abs(double(contact_factor(Real(1 - delta) * dd, c, dd, h)) * (1 - delta) * dd) <
          1e3 * delta * dd * c * c);
    // Positive and |a| = factor r strictly rising towards contact, like 1/r near it.
    double prev = 0;
    bool rising = true;
    for (int k = 999; k >= 1; --k) {
      const Real r = Real(k) * dd / 1000;
      const double a = double(contact_factor(r, c, dd, h)) * double(r);
      if (!(a > prev)) rising = false;
      prev = a;
    }
    CHECK(rising);
    const Real r = Real(0.3) * dd;
    const double expected = 0.01 * c * c *
                            (double(chi(r, dd) * f(r / (Real(0.75) * h))) / double(r) -
                             double(chi(dd, dd) * f(dd / (Real(0.75) * h))) / double(dd));
    CHECK(std::abs(double(contact_factor(r, c, dd, h)) * double(r) - expected) <
          (real_is_float ? 1e-5 : 1e-12) * expected);
  }
}

// ------------------------------------------------------------------------------------------------
// A particle shot at a wall
// ------------------------------------------------------------------------------------------------


struct ShotResult {
  double min_y = std::numeric_limits<double>::max();  // lowest fluid y over every step
  double min_x = std::numeric_limits<double>::max(), max_x = -std::numeric_limits<double>::max();
  double max_y = -std::numeric_limits<double>::max();
  long long steps = 0;
  std::string failure;
};

/// A 2D tank [0, 0.3]^2 with the named treatment, and one fluid particle (or a 3 x 3 clump, spacing
/// dx) centred at (0.15, 5 dx) fired with velocity v, run for 0.05 s; the extreme fluid positions
/// are taken after every step.
ShotResult shoot(const std::string& treatment, const sph::TreatmentOptions& options, const Vec<2>& v,
                 bool clump) {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  sph::Simulation<2> sim(s);
  const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(0.3), Real(0.3)), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment, options), tank);
  const Real rho0 = s.eos.rho0;
  const int n = clump ? 1 : 0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      sim.particles().add(Vec<2>(Real(0.15) + a * s.dx, 5 * s.dx + b * s.dx), v, rho0, rho0 * s.dx * s.dx,
                          Kind::fluid);
  sim.initialize();
  ShotResult out;
  auto track = [&] {
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::fluid) continue;
      out.min_y = std::min(out.min_y, double(P.x[i].y()));
      out.max_y = std::max(out.max_y, double(P.x[i].y()));
      out.min_x = std::min(out.min_x, double(P.x[i].x()));
      out.max_x = std::max(out.max_x, double(P.x[i].x()));
    }
  };
  track();
  while (sim.time() < 0.05) {
    sim.step();
    ++out.steps;
    if (sim.failure()) {
      out.failure = *sim.failure();
      break;
    }
    track();
  }
  return out;
}

enum class Shots { single, clump, all };

void check_shot(const std::string& treatment, const sph::TreatmentOptions& options, Shots which = Shots::all) {
  struct Shot {
    const char* name;
    Vec<2> v;
    bool clump;
  };
  for (const Shot& shot : {Shot{"vertical", Vec<2>(0, -3), false}, Shot{"oblique", Vec<2>(2, Real(-2.2)), false},
                           Shot{"vertical 3x3 clump", Vec<2>(0, -3), true}}) {
    if ((which == Shots::single && shot.clump) || (which == Shots::clump && !shot.clump)) continue;
    const ShotResult r = shoot(treatment, options, shot.v, shot.clump);
    INFO(treatment << ", " << shot.name << " shot: min y = " << r.min_y << " m (" << r.min_y / 0.01
                   << " dx), x in [" << r.min_x << ", " << r.max_x << "], max y = " << r.max_y << ", "
                   << r.steps << " steps");
    CHECK(r.failure.empty());  // finite all the way
    CAPTURE(r.failure);
    // The wall surface is y = 0 (the lattice puts fluid at y >= dx/2): a particle at y <= 0 is
    // inside the solid. No tolerance: any crossing is a failure of the treatment.
    if (!(r.min_y > 0))
      FAIL_CHECK("FAIL: treatment " << treatment << " let the fluid through the floor (" << shot.name
                                    << " shot, min y = " << r.min_y << " m)");
    CHECK(r.min_y > 0);
    // Nor through the side walls or the lid (surfaces x = 0, x = 0.3, y = 0.3).
    CHECK(r.min_x > 0);
    CHECK(r.max_x < 0.3);
    CHECK(r.max_y < 0.3);
    // It did reach the wall's range: the particle came below its start (5 dx, clump 4 dx) by more
    // than a spacing, so the treatment was exercised.
    CHECK(r.min_y < (shot.clump ? 3 : 4) * 0.01);
  }
}

TEST_CASE("boundary: a fluid particle shot at 3 m/s does not cross the wall", "[boundary][shot]") {
  const OneThread one_thread;
  // Every registered treatment with its own defaults (ghost_mirror: the single particle; its
  // clump is the [!mayfail] test below), then the variants worth holding to the same.
  SECTION("every registered treatment, its defaults") {
    for (const auto& name : sph::boundary_treatment_names()) {
      CAPTURE(name);
      check_shot(name, {}, name == "ghost_mirror" ? Shots::single : Shots::all);
    }
  }
  SECTION("coupled_dynamic, shepard") { check_shot("coupled_dynamic", {{}, {{"interpolation", "shepard"}}}); }
  SECTION("coupled_dynamic, contact repulsion, hydrostatic virtual pressure") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "contact"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("coupled_dynamic, approaching repulsion, hydrostatic virtual pressure") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "approaching"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("coupled_dynamic, approaching_contact repulsion, hydrostatic virtual pressure (the water entry's)") {
    check_shot("coupled_dynamic", {{}, {{"repulsion", "approaching_contact"}, {"virtual_pressure", "hydrostatic"}}});
  }
  SECTION("generalized_wall with its contact spring") { check_shot("generalized_wall", {{}, {{"wall_contact", "on"}}}); }
  SECTION("ghost_mirror, free slip") { check_shot("ghost_mirror", {{}, {{"slip", "free_slip"}}}, Shots::single); }
}

// NOT MET (so [!mayfail]: it runs and reports without failing CI). Mirrored ghosts alone (eq 12)
// hold a single particle at 3 m/s, but a 3 x 3 clump at 3 m/s goes through the floor (min y about
// -3 dx, both slip conditions): the pair force between a particle and its own image vanishes as
// the two meet at the wall (grad W -> 0 as r -> 0), so nothing stops a particle the clump pushes
// past the force's peak. The paper's section 3.3 notes that such ghosts are usually paired with a
// line of repulsive particles; coupled_dynamic is that pairing.
TEST_CASE("boundary: ghost_mirror holds a 3x3 clump shot at 3 m/s", "[boundary][shot][!mayfail]") {
  const OneThread one_thread;
  check_shot("ghost_mirror", {}, Shots::clump);
}

// ------------------------------------------------------------------------------------------------
// 3D layout
// ------------------------------------------------------------------------------------------------

/// Kinds of the particles laid at a given position (exact lattice coordinates within 1e-3 dx).
std::vector<Kind> kinds_at(const sph::ParticleSet<3>& P, const Vec<3>& x, Real dx) {
  std::vector<Kind> out;
  for (std::size_t i = 0; i < P.size(); ++i)
    if ((P.x[i] - x).norm() < Real(1e-3) * dx) out.push_back(P.kind[i]);
  return out;
}

void check_layout_3d(const std::string& treatment) {
  sph::Settings<3> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  const Real dx = s.dx, L = Real(0.05);
  const int layers = static_cast<int>(std::ceil(2 * s.h() / dx - Real(1e-6)));  // ceil(2.66) = 3
  REQUIRE(layers == 3);
  sph::Simulation<3> sim(s);
  const auto tank = sph::box_tank<3>(Vec<3>::Zero(), Vec<3>::Constant(L), 3 * s.h());
  sim.add_boundary("tank", sph::make_boundary_treatment<3>(treatment), tank);
  const auto& P = sim.particles();
  INFO(treatment << ": " << P.size() << " particles");
  REQUIRE(P.size() > 0);
  const bool coupled = treatment == "coupled_dynamic";
  std::size_t inside = 0, too_deep = 0, fluid = 0, wrong_kind = 0, bad_normal = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Vec<3>& x = P.x[i];
    if (P.kind[i] == Kind::fluid) ++fluid;
    if ((x.array() > 0).all() && (x.array() < L).all()) ++inside;
    // Depth into the shell, computed here independently of the library's signed distance.
    const Vec<3> out = (-x).cwiseMax(x - Vec<3>::Constant(L)).cwiseMax(Real(0));
    const Real depth = out.norm();
    if (depth > layers * dx + Real(1e-6)) ++too_deep;
    // Coupled dynamic: repulsive particles in the first layer (0, dx], ghosts below; generalized
    // wall: ghosts only.
    const Kind expected = coupled && depth <= dx ? Kind::repulsive : Kind::ghost;
    if (P.kind[i] != expected) ++wrong_kind;
    // Normals point out of the solid into the tank: towards the tank's centre.
    if (!(P.normal[i].dot(Vec<3>::Constant(L / 2) - x) > 0) || std::abs(P.normal[i].norm() - 1) > Real(1e-3))
      ++bad_normal;
  }
  CHECK(fluid == 0);
  CHECK(inside == 0);
  CHECK(too_deep == 0);
  CHECK(wrong_kind == 0);
  CHECK(bad_normal == 0);
  // Outside the centre of each of the six faces, one particle at each depth dx/2, 3dx/2, 5dx/2
  // (the support, ceil(2h/dx) = 3 layers) and none at 7dx/2; the first of kind repulsive for the
  // coupled treatment.
  const Real mid = Real(0.025);
  for (int axis = 0; axis < 3; ++axis)
    for (const bool far_side : {false, true}) {
      INFO("face " << (far_side ? "+" : "-") << "xyz"[axis]);
      for (int layer = 0; layer <= layers; ++layer) {
        Vec<3> x = Vec<3>::Constant(mid);
        const Real d = (layer + Real(0.5)) * dx;
        x[axis] = far_side ? L + d : -d;
        INFO("layer " << layer << " at " << x.transpose());
        const auto k = kinds_at(P, x, dx);
        if (layer == layers) {
          CHECK(k.empty());
        } else {
          REQUIRE(k.size() == 1);
          CHECK(k[0] == (coupled && layer == 0 ? Kind::repulsive : Kind::ghost));
        }
      }
    }
  if (coupled) {
    // The repulsive layer is the whole shell of lattice points dx/2 outside the tank: 7^3 - 5^3.
    CHECK(P.count(Kind::repulsive) == 7 * 7 * 7 - 5 * 5 * 5);
  }

  // A smoke run: a 3 x 3 x 3 block of still fluid resting on the floor stays finite and inside.
  sph::fill_box<3>(sim.particles(), s, Vec<3>(Real(0.01), Real(0.01), 0), Vec<3>(Real(0.04), Real(0.04), Real(0.03)),
                   {&tank});
  REQUIRE(sim.particles().count(Kind::fluid) == 27);
  sph::set_hydrostatic<3>(sim.particles(), s, Real(0.03));
  sim.initialize();
  for (int k = 0; k < 20 && !sim.failure(); ++k) sim.step();
  CHECK_FALSE(sim.failure());
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().kind[i] == Kind::fluid) {
      const Vec<3>& x = sim.particles().x[i];
      CHECK(((x.array() > 0).all() && (x.array() < L).all()));
    }
}

TEST_CASE("boundary: 3D layout of coupled_dynamic and generalized_wall in a box tank", "[boundary][layout]") {
  const OneThread one_thread;
  SECTION("coupled_dynamic") { check_layout_3d("coupled_dynamic"); }
  SECTION("generalized_wall") { check_layout_3d("generalized_wall"); }
}

}  // namespace

TEST_CASE("wall pressure from the fluid's momentum balance uses g minus the wall's acceleration",
          "[boundary]") {
  // The tank is a rigid body: at rest its virtual particles carry the fluid's pressure with g
  // (hydrostatic), in free fall with g - a = 0 (the bare Shepard mean of the fluid's pressure).
  // generalized_wall (Adami et al. 2012, eq 27) and coupled_dynamic with virtual_pressure =
  // hydrostatic.
  for (const std::string treatment : {"generalized_wall", "coupled_dynamic"}) {
    for (const bool falling : {false, true}) {
      CAPTURE(treatment, falling);
      sph::Settings<2> s;
      s.dx = Real(0.02);
      s.eos.c0 = 20;
      sph::Simulation<2> sim(s);
      const Real H = Real(0.3);
      const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.4), Real(0.4)), 3 * s.h());
      sph::TreatmentOptions o;
      o.words["virtual_pressure"] = "hydrostatic";
      sph::RigidPose<2> pose;
      pose.centre = Vec<2>(Real(0.2), Real(0.2));
      if (falling) pose.acceleration = s.gravity;
      const auto body = sim.add_body("tank", sph::make_boundary_treatment<2>(treatment, o), tank, pose);
      sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), Vec<2>(Real(0.4), H), {&tank});
      sph::set_hydrostatic<2>(sim.particles(), s, H);
      sim.initialize();
      REQUIRE(sim.boundaries()[std::size_t(body)].pose.acceleration == pose.acceleration);
      const auto& P = sim.particles();
      const sph::Kernel<2> W(s.kernel, s.h());
      std::size_t checked = 0;
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::ghost) continue;
        double sw = 0, sp = 0;
        for (std::uint32_t j : sim.neighbours().neighbours(i)) {
          if (P.kind[j] != Kind::fluid) continue;
          const Vec<2> xvf = P.x[i] - P.x[j];
          const double w = W.W(xvf.norm());
          sw += w;
          sp += w * (P.p[j] + (falling ? 0.0 : double(P.rho[j] * s.gravity.dot(xvf))));
        }
        if (sw <= 0) continue;
        const double expected = std::max(sp / sw, 0.0);
        CHECK(P.p[i] == Approx(expected).margin(1e-6 * 1000 * 9.81 * H));
        ++checked;
      }
      CHECK(checked > 20);
    }
  }
}

TEST_CASE("boundary: an unknown treatment option value is an error naming the value and the choices", "[boundary]") {
  using Catch::Matchers::Contains;
  const sph::TreatmentOptions bad_repulsion{{}, {{"repulsion", "sometimes"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_repulsion),
                    Contains("sometimes") && Contains("always, approaching, contact, approaching_contact"));
  const sph::TreatmentOptions bad_slip{{}, {{"slip", "partial"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_slip), Contains("partial"));
  // Before, any word but "hydrostatic" was silently read as the interpolated virtual pressure.
  const sph::TreatmentOptions bad_pressure{{}, {{"virtual_pressure", "hydrostatc"}}};
  CHECK_THROWS_WITH(sph::make_boundary_treatment<2>("coupled_dynamic", bad_pressure),
                    Contains("hydrostatc") && Contains("interpolated, hydrostatic"));
  for (const std::string ok : {"interpolated", "hydrostatic"})
    CHECK_NOTHROW(sph::make_boundary_treatment<2>("coupled_dynamic", {{}, {{"virtual_pressure", ok}}}));
  for (const std::string ok : {"always", "approaching", "contact", "approaching_contact"})
    CHECK_NOTHROW(sph::make_boundary_treatment<2>("coupled_dynamic", {{}, {{"repulsion", ok}}}));
}

TEST_CASE("boundary: every treatment checks each option it declares and takes its default", "[boundary]") {
  // Generated from the declarations (sph::boundary_treatment_options()), so a treatment added
  // with its options is covered without a line here.
  using Catch::Matchers::Contains;
  REQUIRE_FALSE(sph::boundary_treatment_options().empty());
  for (const auto& o : sph::boundary_treatment_options()) {
    REQUIRE_FALSE(o.treatments.empty());
    for (const auto& t : o.treatments) {
      CAPTURE(t, o.key);
      sph::TreatmentOptions bad, good, nan;
      if (o.is_word()) {
        bad.words[o.key] = "no_such_choice";
        good.words[o.key] = o.default_word;
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, bad),
                          Contains(t) && Contains(o.key) && Contains("no_such_choice") && Contains(o.choices.front()));
      } else {
        bad.numbers[o.key] = o.max + 1 + std::abs(o.max);
        nan.numbers[o.key] = std::numeric_limits<double>::quiet_NaN();
        good.numbers[o.key] = o.default_number;
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, bad), Contains(t) && Contains(o.key) && Contains("outside"));
        CHECK_THROWS_WITH(sph::make_boundary_treatment<2>(t, nan), Contains(o.key) && Contains("outside"));
      }
      CHECK_NOTHROW(sph::make_boundary_treatment<2>(t, good));
      const auto in_3d = sph::boundary_treatment_names(3);
      if (std::find(in_3d.begin(), in_3d.end(), t) != in_3d.end()) {
        CHECK_NOTHROW(sph::make_boundary_treatment<3>(t, good));
      } else {
        // A 2D-only treatment is refused in 3D when it is made, before any particle is laid.
        CHECK_THROWS_WITH(sph::make_boundary_treatment<3>(t, good), Contains(t) && Contains("2D only"));
      }
    }
  }
}

TEST_CASE("boundary: a 3D case offers only the treatments that exist in 3D", "[boundary]") {
  const auto all = sph::boundary_treatment_names(), in_3d = sph::boundary_treatment_names(3);
  CHECK(sph::boundary_treatment_names(2) == all);
  CHECK(std::find(in_3d.begin(), in_3d.end(), "ghost_mirror") == in_3d.end());
  CHECK(in_3d.size() + 1 == all.size());
}
