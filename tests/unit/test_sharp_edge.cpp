// The sharp-edged obstacle of the dam break (Liu, Shao & Chang 2012, section 5.2): the polygon
// wall generator at the obstacle's 45-degree apex and at its toe, where the face meets the tank
// floor, and a fluid particle shot at the apex and into the toe.
#include <catch2/catch.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/boundary/detail/solid_layout.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace {

using sph::Kind;
using sph::Polygon;
using sph::Real;
using sph::Vec;

/// The case's obstacle for obstacle height Ho: apex (5Ho, Ho), (7Ho, Ho), (7Ho, 0), toe (6Ho, 0).
Polygon obstacle(Real Ho) { return {Vec<2>(5 * Ho, Ho), Vec<2>(7 * Ho, Ho), Vec<2>(7 * Ho, 0), Vec<2>(6 * Ho, 0)}; }

struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

/// Distance from x to the nearest particle of P whose index passes keep.
template <class Keep>
double nearest(const sph::ParticleSet<2>& P, const Vec<2>& x, Keep keep) {
  double best = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (keep(i)) best = std::min(best, double((P.x[i] - x).norm()));
  return best;
}

/// Points every `step` along the segment a -> b, both ends included.
std::vector<Vec<2>> along(const Vec<2>& a, const Vec<2>& b, Real step) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  std::vector<Vec<2>> out;
  for (int k = 0; k <= n; ++k) out.push_back(a + (b - a) * (Real(k) / Real(n)));
  return out;
}

/// The case at Ho = 0.5 m, dx = 0.01 m: tank [0, 5] x [0, 4] m and the obstacle, both laid by the
/// named treatment (tank body 0, obstacle body 1).
struct Layout {
  sph::Settings<2> s;
  Polygon poly = obstacle(Real(0.5));
  sph::SolidGeometry<2> solid = sph::polygon_solid(poly);
  sph::ParticleSet<2> P;
  explicit Layout(const std::string& treatment) {
    s.dx = Real(0.01);
    const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(5, 4), 3 * s.h());
    sph::make_boundary_treatment<2>(treatment)->lay_particles(tank, s, 0, P);
    sph::make_boundary_treatment<2>(treatment)->lay_particles(solid, s, 1, P);
  }
};

void check_surface_cover(const std::string& treatment) {
  const Layout L(treatment);
  const auto& P = L.P;
  const Real dx = L.s.dx;
  const Vec<2> apex = L.poly[0], toe = L.poly[3];
  const Vec<2> down_face = (toe - apex).normalized();
  auto repulsive = [&](std::size_t i) { return P.kind[i] == Kind::repulsive; };
  auto obstacle_repulsive = [&](std::size_t i) { return P.kind[i] == Kind::repulsive && P.body[i] == 1; };
  // Every particle of the obstacle's line is inside it, no deeper than the line (dx/2; the spur
  // at the apex is shallower), with its normal pointing out of the obstacle.
  std::size_t line = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!obstacle_repulsive(i)) continue;
    ++line;
    const double depth = -double(sph::polygon_distance(P.x[i], L.poly));
    INFO("line particle at (" << P.x[i].x() << ", " << P.x[i].y() << "), depth " << depth / dx << " dx");
    CHECK(depth > 0);
    CHECK(depth <= 0.5 * dx * (1 + 1e-9));
    CHECK(sph::polygon_distance(Vec<2>(P.x[i] + Real(0.1) * dx * P.normal[i]), L.poly) >
          sph::polygon_distance(P.x[i], L.poly));
  }
  REQUIRE(line > 0);
  // A particle of the line within dx/2 of the apex: the spur reaches the tip (the miter point of
  // a 45-degree vertex alone lies dx/2 / sin(22.5 deg) = 1.31 dx from it).
  const double at_apex = nearest(P, apex, obstacle_repulsive);
  INFO(treatment << ": nearest line particle to the apex " << at_apex / dx << " dx");
  CHECK(at_apex <= 0.5 * dx * (1 + 1e-9));

  // No gap wider than dx along the line at the apex or the toe. The line runs dx/2 inside the
  // surface, so a gap of width w leaves the surface point above its middle sqrt((dx/2)^2 +
  // (w/2)^2) from the nearest line particle: w <= dx exactly when every point of the wetted
  // surface is within sqrt(1/2) dx of a line particle. Sampled every dx/100 over 10 dx of each
  // surface that meets at the apex (top, face) and at the toe (face, tank floor), with the tank's
  // line counted at the toe: the fluid sees both.
  std::vector<std::pair<const char*, std::vector<Vec<2>>>> surfaces{
      {"top from the apex", along(apex, Vec<2>(apex + Vec<2>(10 * dx, 0)), dx / 100)},
      {"face from the apex", along(apex, Vec<2>(apex + 10 * dx * down_face), dx / 100)},
      {"face from the toe", along(toe, Vec<2>(toe - 10 * dx * down_face), dx / 100)},
      {"floor from the toe", along(toe, Vec<2>(toe - Vec<2>(10 * dx, 0)), dx / 100)}};
  const double bound = std::sqrt(0.5) * dx * (1 + 1e-6);
  for (const auto& [name, pts] : surfaces) {
    double worst = 0;
    Vec<2> where = pts.front();
    for (const auto& x : pts) {
      const double d = nearest(P, x, repulsive);
      if (d > worst) {
        worst = d;
        where = x;
      }
    }
    INFO(treatment << ", " << name << ": farthest surface point from the line (" << where.x() << ", " << where.y()
                   << "), " << worst / dx << " dx");
    CHECK(worst <= bound);
  }
}

TEST_CASE("sharp edge: the repulsive line covers the 45-degree apex and the toe with no gap wider than dx",
          "[boundary][layout][sharp_edge]") {
  SECTION("coupled_dynamic") { check_surface_cover("coupled_dynamic"); }
  SECTION("repulsive_lj") { check_surface_cover("repulsive_lj"); }
}

TEST_CASE("sharp edge: coupled_dynamic's ghosts fill the obstacle's wedge to the support depth",
          "[boundary][layout][sharp_edge]") {
  const Layout L("coupled_dynamic");
  const auto& P = L.P;
  const Real dx = L.s.dx, support = 2 * L.s.h();
  const Real thickness = Real(sph::support_layers(L.s)) * dx;  // ceil(2h / dx) dx, the ghosts' depth
  const Vec<2> apex = L.poly[0], toe = L.poly[3];
  auto obstacle_virtual = [&](std::size_t i) { return P.body[i] == 1; };
  std::size_t ghosts = 0;
  double closest_pair = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!obstacle_virtual(i)) continue;
    if (P.kind[i] == Kind::ghost) {
      ++ghosts;
      const double depth = -double(sph::polygon_distance(P.x[i], L.poly));
      CHECK(depth > 1.0 * dx);  // below the line's layer (0, dx]
      CHECK(depth <= double(thickness) + 1e-12);
    }
    for (std::size_t j = i + 1; j < P.size(); ++j)
      if (obstacle_virtual(j)) closest_pair = std::min(closest_pair, double((P.x[i] - P.x[j]).norm()));
  }
  REQUIRE(ghosts > 0);
  // Nothing crowds: the spur's particle at the apex stands clear of both faces' lines.
  INFO("closest two virtual particles of the obstacle: " << closest_pair / dx << " dx");
  CHECK(closest_pair >= 0.5 * dx);
  // No hole in the wedge: every point of the obstacle down to the support depth 2h, sampled every
  // dx/10 within 8 dx of the apex and of the toe, is within dx of a virtual particle (repulsive or
  // ghost). The bound is the hole one missing particle leaves: its site is dx from its lattice
  // neighbours (the lattice's own largest gaps are sqrt(1/2) dx).
  for (const auto& [name, corner] : {std::pair<const char*, Vec<2>>{"apex", apex}, {"toe", toe}}) {
    double worst = 0;
    Vec<2> where = corner;
    for (Real x = corner.x() - 8 * dx; x <= corner.x() + 8 * dx; x += dx / 10)
      for (Real y = corner.y() - 8 * dx; y <= corner.y() + 8 * dx; y += dx / 10) {
        const Vec<2> q(x, y);
        const Real depth = -sph::polygon_distance(q, L.poly);
        if (!(depth > 0) || depth > support || (q - corner).norm() > 8 * dx) continue;
        const double d = nearest(P, q, obstacle_virtual);
        if (d > worst) {
          worst = d;
          where = q;
        }
      }
    INFO("at the " << name << ": point of the obstacle farthest from its virtual particles (" << where.x() << ", "
                   << where.y() << "), " << worst / dx << " dx");
    CHECK(worst <= double(dx));
  }
}

/// The first row of a treatment that fills the solid (dynamic, generalized_wall): every particle
/// of the obstacle in the band of depth (0, dx] is dx/2 deep (the apex's spur point, on the
/// bisector dx/2 from the apex, is shallower), and along each face they stand at most dx apart.
/// The lattice alone put a row on the 45-degree face itself, 1.41 dx apart with the next row
/// 0.71 dx deep: a fluid particle slid between two of it at the P1 probe (dx = 0.01 m,
/// docs/dam_break_obstacle.md).
void check_first_row(const std::string& treatment) {
  const Layout L(treatment);
  const auto& P = L.P;
  const double dx = L.s.dx;
  const std::size_t n = L.poly.size();
  const Vec<2> apex = L.poly[0];
  std::vector<std::vector<double>> along_face(n);  // each face's row particles, by distance along it
  std::size_t row = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.body[i] != 1) continue;
    const double depth = -double(sph::polygon_distance(P.x[i], L.poly));
    REQUIRE(depth > 0);
    if (depth > dx) continue;
    ++row;
    const bool spur = (P.x[i] - apex).norm() < 0.5 * dx + 1e-9;
    INFO(treatment << ": obstacle particle at (" << P.x[i].x() << ", " << P.x[i].y() << "), " << depth / dx
                   << " dx deep");
    if (!spur) CHECK(std::abs(depth - dx / 2) < 1e-6 * dx);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec<2> a = L.poly[k], b = L.poly[(k + 1) % n];
      const Vec<2> t = (b - a).normalized();
      const double s = double((P.x[i] - a).dot(t));
      const double off = double(std::abs((P.x[i] - a).x() * t.y() - (P.x[i] - a).y() * t.x()));
      if (std::abs(off - dx / 2) < 1e-6 * dx && s > -dx && s < double((b - a).norm()) + dx) along_face[k].push_back(s);
    }
  }
  REQUIRE(row > 0);
  for (std::size_t k = 0; k < n; ++k) {
    auto& v = along_face[k];
    REQUIRE(v.size() > 2);
    std::sort(v.begin(), v.end());
    double widest = 0;
    for (std::size_t j = 1; j < v.size(); ++j) widest = std::max(widest, v[j] - v[j - 1]);
    INFO(treatment << ", face " << k << ": widest gap of its row " << widest / dx << " dx");
    CHECK(widest <= dx * (1 + 1e-9));
  }
}

TEST_CASE("sharp edge: a treatment that fills the solid lays its first row dx/2 deep and at most dx apart on every face",
          "[boundary][layout][sharp_edge]") {
  SECTION("dynamic") { check_first_row("dynamic"); }
  SECTION("generalized_wall") { check_first_row("generalized_wall"); }
}

TEST_CASE("layout: a box tank's wall particles are the lattice's points, in the lattice's order",
          "[boundary][layout]") {
  // The first row is laid along the outline; on a face that runs along the lattice it must be the
  // lattice's own row, so box tanks (every dam break, still water) keep their particles and sums.
  sph::Settings<2> s;
  s.dx = Real(0.02);
  const Real thickness = Real(sph::support_layers(s)) * s.dx;
  const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(3.22), Real(1.8)), thickness);
  sph::ParticleSet<2> P;
  sph::make_boundary_treatment<2>("dynamic")->lay_particles(tank, s, 0, P);
  const Vec<2> pad = Vec<2>::Constant(thickness + s.dx);
  const auto expected = sph::lattice_points<2>(tank.lo - pad, tank.hi + pad, s.dx, [&](const Vec<2>& p) {
    const Real d = tank.signed_distance(p);
    return d > 0 && d <= thickness;
  });
  REQUIRE(P.size() == expected.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    INFO("particle " << i);
    REQUIRE(P.x[i] == expected[i]);
  }
}

// ------------------------------------------------------------------------------------------------
// A fluid particle shot at the apex
// ------------------------------------------------------------------------------------------------

struct Shot {
  double min_outside = std::numeric_limits<double>::max();  ///< least distance outside the obstacle
  double min_y = std::numeric_limits<double>::max();        ///< lowest y (the floor is y = 0)
  std::string failure;
};

/// The obstacle at Ho = 0.1 m (apex (0.5, 0.1), toe (0.6, 0)) in a tank [0, 1] x [0, 0.4] m at
/// dx = 0.01 m, c0 = 20 m/s; one fluid particle starting at x0 with velocity v, run for 0.05 s;
/// its distance outside the obstacle (negative inside) and its height are taken after every step.
Shot shoot(const std::string& treatment, const Vec<2>& x0, const Vec<2>& v) {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  sph::Simulation<2> sim(s);
  const Polygon poly = obstacle(Real(0.1));
  sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment),
                   sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(1, Real(0.4)), 3 * s.h()));
  sim.add_boundary("obstacle", sph::make_boundary_treatment<2>(treatment), sph::polygon_solid(poly));
  sim.particles().add(x0, v, s.eos.rho0, s.eos.rho0 * s.dx * s.dx, Kind::fluid);
  sim.initialize();
  Shot out;
  auto track = [&] {
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::fluid) {
        out.min_outside = std::min(out.min_outside, double(sph::polygon_distance(P.x[i], poly)));
        out.min_y = std::min(out.min_y, double(P.x[i].y()));
      }
  };
  track();
  while (sim.time() < 0.05) {
    sim.step();
    if (sim.failure()) {
      out.failure = *sim.failure();
      break;
    }
    track();
  }
  return out;
}

void check_apex_shots(const std::string& treatment) {
  const Real dx = Real(0.01), speed = 3;
  const Polygon poly = obstacle(Real(0.1));
  const Vec<2> apex = poly[0], toe = poly[3];
  const Vec<2> up_face = (apex - toe).normalized();
  const Vec<2> into_wedge = (Vec<2>(1, 0) - up_face).normalized();  // the apex's bisector, into the obstacle
  const Vec<2> out_of_face(-std::sqrt(Real(0.5)), -std::sqrt(Real(0.5)));
  const Vec<2> toe_bisector = (Vec<2>(-1, 0) + up_face).normalized();  // into the fluid's 45-degree corner
  struct Aim {
    const char* name;
    Vec<2> x0, v;
  };
  const Aim aims[] = {
      {"along the apex's bisector", Vec<2>(apex - 5 * dx * into_wedge), Vec<2>(speed * into_wedge)},
      {"horizontally at the apex's height", Vec<2>(apex - Vec<2>(5 * dx, 0)), Vec<2>(speed, 0)},
      {"down onto the apex", Vec<2>(apex + Vec<2>(0, 5 * dx)), Vec<2>(0, -speed)},
      {"up the face, past the apex", Vec<2>(apex - 6 * dx * up_face + dx * out_of_face), Vec<2>(speed * up_face)},
      {"into the toe", Vec<2>(toe + 5 * dx * toe_bisector), Vec<2>(-speed * toe_bisector)},
  };
  for (const auto& aim : aims) {
    const Shot r = shoot(treatment, aim.x0, aim.v);
    INFO(treatment << ", shot " << aim.name << ": least distance outside the obstacle " << r.min_outside / dx
                   << " dx, lowest y " << r.min_y / dx << " dx");
    CHECK(r.failure.empty());
    CAPTURE(r.failure);
    // The obstacle's surface is the boundary: any point inside is a crossing. No tolerance.
    CHECK(r.min_outside > 0);
    CHECK(r.min_y > 0);
    // The shot reached the wall's range (it started 5-6 dx out, or 1 dx off the face).
    CHECK(std::min(r.min_outside, r.min_y) < 2 * dx);
  }
}

TEST_CASE("sharp edge: a fluid particle shot at 3 m/s at the apex or into the toe stays out of the obstacle",
          "[boundary][shot][sharp_edge]") {
  const OneThread one_thread;
  SECTION("coupled_dynamic, mls") { check_apex_shots("coupled_dynamic"); }
  SECTION("repulsive_lj") { check_apex_shots("repulsive_lj"); }
  SECTION("dynamic") { check_apex_shots("dynamic"); }
}

}  // namespace
