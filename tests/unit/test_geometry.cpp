// Geometry helpers: the case lattice, fluid filling, signed distances, polygon outlines, box tanks
// and the wall shell laid by the dynamic boundary treatment.
#include <catch2/catch.hpp>

#include <sph/boundary/dynamic_crespo2007.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <tuple>
#include <type_traits>
#include <vector>

namespace {

using sph::Polygon;
using sph::Real;
using sph::Vec;

constexpr bool real_is_float = std::is_same_v<Real, float>;
// Values computed from a few exactly representable inputs: rounding only.
constexpr double geo_tol = real_is_float ? 1e-5 : 1e-12;
// A product of a few Reals evaluated in another order: a few ulps.
constexpr double product_tol = real_is_float ? 1e-6 : 1e-12;

bool keep_all2(const Vec<2>&) { return true; }

// Lattice index k of a coordinate (k + 1/2) dx.
long lattice_index(Real c, Real dx) { return std::lround(double(c) / double(dx) - 0.5); }

template <int D>
std::vector<long> lattice_key(const Vec<D>& p, Real dx) {
  std::vector<long> k(D);
  for (int d = 0; d < D; ++d) k[static_cast<std::size_t>(d)] = lattice_index(p[d], dx);
  return k;
}

Polygon square(bool ccw) {
  Polygon p{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(1, 1), Vec<2>(0, 1)};
  if (!ccw) std::reverse(p.begin(), p.end());
  return p;
}

// Isosceles triangle with a sharp 30-degree apex at the top.
Polygon sharp_triangle(bool ccw) {
  const double half = std::tan(15.0 * std::numbers::pi / 180.0);  // half base / height
  Polygon p{Vec<2>(Real(-half), 0), Vec<2>(Real(half), 0), Vec<2>(0, 1)};
  if (!ccw) std::reverse(p.begin(), p.end());
  return p;
}

void check_outline(const Polygon& poly, Real spacing) {
  const auto pts = sph::outline_points(poly, spacing);
  REQUIRE(pts.size() >= poly.size());
  // Every vertex present.
  for (const auto& v : poly) {
    const bool found = std::any_of(pts.begin(), pts.end(), [&](const sph::OutlinePoint& o) { return o.x == v; });
    CHECK(found);
  }
  // Each edge divided into ceil(length / spacing) parts.
  std::size_t expected = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
    expected += static_cast<std::size_t>(std::ceil(double((poly[(i + 1) % poly.size()] - poly[i]).norm() / spacing) - 1e-9));
  CHECK(pts.size() == expected);
  const Real eps = Real(1e-3) * spacing;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const auto& o = pts[i];
    const auto& next = pts[(i + 1) % pts.size()];
    INFO("point " << i << " at (" << o.x.x() << ", " << o.x.y() << ")");
    // On the outline.
    CHECK(std::abs(sph::polygon_distance(o.x, poly)) < geo_tol);
    // No gap wider than the spacing, across vertices and the closing edge too. Equal parts of an
    // edge are length/ceil(length/spacing) <= spacing up to rounding of the division.
    CHECK(double((next.x - o.x).norm()) <= double(spacing) * (1 + 1e-9) + geo_tol);
    CHECK((next.x - o.x).norm() > 0);
    // Unit normal pointing out: a small step along it leaves the polygon, a step against it enters.
    CHECK(std::abs(o.outward_normal.norm() - 1) < geo_tol);
    CHECK_FALSE(sph::polygon_contains(poly, Vec<2>(o.x + eps * o.outward_normal)));
    CHECK(sph::polygon_contains(poly, Vec<2>(o.x - eps * o.outward_normal)));
  }
}

}  // namespace

TEST_CASE("geometry: lattice_points spacing, count and order", "[geometry]") {
  const Real dx = Real(0.01);
  const auto pts = sph::lattice_points<2>(Vec<2>(0, 0), Vec<2>(Real(1.2), Real(0.6)), dx, keep_all2);
  REQUIRE(pts.size() == 7200);  // 120 x 60
  // (k + 1/2) dx, x fastest.
  CHECK(std::abs(pts[0].x() - dx / 2) < geo_tol);
  CHECK(std::abs(pts[0].y() - dx / 2) < geo_tol);
  CHECK(std::abs(pts[1].x() - Real(1.5) * dx) < geo_tol);
  CHECK(std::abs(pts[1].y() - dx / 2) < geo_tol);
  CHECK(std::abs(pts[120].x() - dx / 2) < geo_tol);
  CHECK(std::abs(pts[120].y() - Real(1.5) * dx) < geo_tol);
  CHECK(std::abs(pts.back().x() - Real(1.195)) < geo_tol);
  CHECK(std::abs(pts.back().y() - Real(0.595)) < geo_tol);
  std::set<std::vector<long>> keys;
  for (const auto& p : pts) {
    // Every point on the global lattice (rounding of (k + 1/2) * dx only).
    for (int d = 0; d < 2; ++d)
      REQUIRE(std::abs(double(p[d]) - (double(lattice_index(p[d], dx)) + 0.5) * double(dx)) < geo_tol);
    keys.insert(lattice_key<2>(p, dx));
  }
  CHECK(keys.size() == pts.size());  // no duplicates
  // Points on the box edge are kept; the lattice is global, not relative to lo.
  const auto edge = sph::lattice_points<2>(Vec<2>(Real(0.005), Real(0.005)), Vec<2>(Real(0.025), Real(0.005)), dx, keep_all2);
  CHECK(edge.size() == 3);
  const auto shifted = sph::lattice_points<2>(Vec<2>(Real(0.003), 0), Vec<2>(Real(0.03), Real(0.01)), dx, keep_all2);
  REQUIRE(shifted.size() == 3);
  CHECK(std::abs(shifted[0].x() - Real(0.005)) < geo_tol);
  // 3D count and the filter.
  const auto pts3 = sph::lattice_points<3>(Vec<3>(0, 0, 0), Vec<3>(Real(0.1), Real(0.05), Real(0.03)), dx,
                                           [](const Vec<3>&) { return true; });
  CHECK(pts3.size() == 150);
  const auto half = sph::lattice_points<2>(Vec<2>(0, 0), Vec<2>(Real(1.2), Real(0.6)), dx,
                                           [](const Vec<2>& p) { return p.x() < Real(0.6); });
  CHECK(half.size() == 3600);
  // Empty box.
  CHECK(sph::lattice_points<2>(Vec<2>(0, 0), Vec<2>(Real(0.004), 1), dx, keep_all2).empty());
}

TEST_CASE("geometry: fill_box adds the lattice as resting fluid, outside solids", "[geometry]") {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  sph::ParticleSet<2> P;
  const std::size_t n = sph::fill_box<2>(P, s, Vec<2>(0, 0), Vec<2>(Real(1.2), Real(0.6)));
  REQUIRE(n == 7200);
  REQUIRE(P.size() == 7200);
  CHECK(P.count(sph::Kind::fluid) == 7200);
  const Real mass = s.eos.rho0 * s.particle_volume();  // documented: rho0 dx^D
  CHECK(mass == Approx(s.eos.rho0 * s.dx * s.dx).epsilon(product_tol));  // product order: rounding only
  for (std::size_t i = 0; i < P.size(); ++i) {
    REQUIRE(P.m[i] == mass);
    REQUIRE(P.rho[i] == s.eos.rho0);
    REQUIRE(P.v[i].isZero(0));
    REQUIRE(P.body[i] == sph::fluid_body);
    REQUIRE(P.id[i] == i);
  }
  // A solid block [0.2, 0.4] x [0, 0.3] removes its 20 x 30 lattice points.
  const Polygon block{Vec<2>(Real(0.2), 0), Vec<2>(Real(0.4), 0), Vec<2>(Real(0.4), Real(0.3)), Vec<2>(Real(0.2), Real(0.3))};
  const auto solid = sph::polygon_solid(block);
  sph::ParticleSet<2> Q;
  CHECK(sph::fill_box<2>(Q, s, Vec<2>(0, 0), Vec<2>(Real(1.2), Real(0.6)), {&solid}) == 7200 - 600);
  for (const auto& p : Q.x) REQUIRE(solid.signed_distance(p) <= 0);
  // 3D.
  sph::Settings<3> s3;
  s3.dx = Real(0.01);
  sph::ParticleSet<3> P3;
  CHECK(sph::fill_box<3>(P3, s3, Vec<3>(0, 0, 0), Vec<3>(Real(0.1), Real(0.05), Real(0.03))) == 150);
  CHECK(P3.m[0] == Approx(s3.eos.rho0 * s3.dx * s3.dx * s3.dx).epsilon(product_tol));  // product order: rounding
  CHECK(P3.m[0] == s3.eos.rho0 * s3.particle_volume());                               // the same expression
}

TEST_CASE("geometry: fill_box_fitted fills the box's volume with whole stretched layers", "[geometry]") {
  // The 3D dam break's column at dx = 0.04 m: 1.228 x 1.0 x 0.55 m is 30.7 x 25 x 13.75 dx, so the
  // lattice would hold 31 x 25 x 14 cells (+2.9% of the volume); fitted, 31 x 25 x 14 layers
  // stretched to the box.
  sph::Settings<3> s;
  s.dx = Real(0.04);
  const Vec<3> lo(Real(2.012), 0, 0), hi(Real(3.24), 1, Real(0.55));
  sph::ParticleSet<3> P;
  const std::size_t n = sph::fill_box_fitted<3>(P, s, lo, hi);
  REQUIRE(n == 31 * 25 * 14);
  double volume = 0;
  Vec<3> first = Vec<3>::Constant(1e9), last = Vec<3>::Constant(-1e9);
  for (std::size_t i = 0; i < P.size(); ++i) {
    REQUIRE(P.rho[i] == s.eos.rho0);
    REQUIRE(P.kind[i] == sph::Kind::fluid);
    volume += double(P.m[i]) / double(s.eos.rho0);
    first = first.cwiseMin(P.x[i]);
    last = last.cwiseMax(P.x[i]);
  }
  // The cells tile the box: its volume to round-off.
  CHECK(volume == Approx(double((hi - lo).prod())).epsilon(1e-9));
  // Half a spacing from each face, the spacing within dx / (2 n) of dx.
  const Vec<3> spacing((hi.x() - lo.x()) / 31, (hi.y() - lo.y()) / 25, (hi.z() - lo.z()) / 14);
  for (int d = 0; d < 3; ++d) {
    CHECK(double(first[d] - lo[d]) == Approx(double(spacing[d]) / 2).epsilon(1e-5));
    CHECK(double(hi[d] - last[d]) == Approx(double(spacing[d]) / 2).epsilon(1e-5));
  }
  CHECK(double(spacing.y()) == Approx(0.04).epsilon(1e-6));  // 1.0 m is 25 dx: no stretch
  CHECK(std::abs(double(spacing.x()) - 0.04) < 0.04 / (2 * 31));
  CHECK(std::abs(double(spacing.z()) - 0.04) < 0.04 / (2 * 14));
  // A solid removes the particles inside it and nothing else.
  sph::SolidGeometry<3> solid;
  solid.signed_distance = [](const Vec<3>& x) { return Real(0.2) - x.z(); };
  sph::ParticleSet<3> Q;
  CHECK(sph::fill_box_fitted<3>(Q, s, lo, hi, {&solid}) == 31 * 25 * 9);  // layers 0-4 lie below z = 0.2
  for (const auto& p : Q.x) REQUIRE(solid.signed_distance(p) <= 0);
  // An empty box adds nothing.
  sph::ParticleSet<3> E;
  CHECK(sph::fill_box_fitted<3>(E, s, lo, lo) == 0);
}

TEST_CASE("geometry: fill_box_hexagonal lays the close packing of the square lattice's density", "[geometry]") {
  sph::Settings<2> s;
  s.dx = Real(0.02);
  sph::ParticleSet<2> P;
  // The still-water pool: 0.6 m x 0.3 m. Rows 0.3 / (0.931 dx) = 16.1 -> 16, columns
  // 0.6 / (1.075 dx) = 27.9 -> 28.
  const Real L = Real(0.6), H = Real(0.3);
  const std::size_t n = sph::fill_box_hexagonal(P, s, Vec<2>(0, 0), Vec<2>(L, H));
  REQUIRE(n == 16 * 28);
  REQUIRE(P.size() == n);
  CHECK(P.count(sph::Kind::fluid) == n);
  // The mass is the box's: every particle carries rho0 times its cell, and the cells tile it.
  double mass = 0;
  for (std::size_t i = 0; i < n; ++i) mass += double(P.m[i]);
  CHECK(mass == Approx(double(s.eos.rho0 * L * H)).epsilon(1e-12));
  // Each particle's six nearest neighbours at the close packing's spacing (1.075 dx, stretched
  // here by 0.3% along rows and 0.7% across), none nearer; the nearest side is a quarter
  // column away.
  const double a = 0.6 / 28, row = 0.3 / 16, diagonal = std::hypot(a / 2, row);
  double nearest = 1, side = 1;
  for (std::size_t i = 0; i < n; ++i) {
    REQUIRE(P.rho[i] == s.eos.rho0);
    REQUIRE(P.v[i].isZero(0));
    side = std::min({side, double(P.x[i].x()), double(L - P.x[i].x()), double(P.x[i].y()), double(H - P.x[i].y())});
    for (std::size_t j = 0; j < n; ++j)
      if (j != i) nearest = std::min(nearest, double((P.x[i] - P.x[j]).norm()));
  }
  CHECK(nearest == Approx(std::min(a, diagonal)).epsilon(1e-9));
  CHECK(a / 0.02 == Approx(1.0746).epsilon(0.005));
  CHECK(diagonal / 0.02 == Approx(1.0746).epsilon(0.01));
  CHECK(side == Approx(a / 4).epsilon(1e-9));
  // Rows alternate a quarter and three quarters of a column from the left side.
  CHECK(double(P.x[0].x()) == Approx(a / 4).epsilon(1e-9));
  CHECK(double(P.x[28].x()) == Approx(3 * a / 4).epsilon(1e-9));
  // An empty box adds nothing.
  sph::ParticleSet<2> Q;
  CHECK(sph::fill_box_hexagonal(Q, s, Vec<2>(0, 0), Vec<2>(0, H)) == 0);
}

TEST_CASE("geometry: box_distance signs and values", "[geometry]") {
  const Vec<2> lo(0, 0), hi(1, 2);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(Real(0.5), 1), lo, hi) - Real(-0.5)) < geo_tol);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(Real(0.2), Real(1.0)), lo, hi) - Real(-0.2)) < geo_tol);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(Real(0.9), Real(1.95)), lo, hi) - Real(-0.05)) < geo_tol);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(2, 1), lo, hi) - 1) < geo_tol);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(Real(0.5), Real(-0.25)), lo, hi) - Real(0.25)) < geo_tol);
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(2, 3), lo, hi) - std::sqrt(Real(2))) < geo_tol);  // corner: Euclidean
  CHECK(std::abs(sph::box_distance<2>(Vec<2>(1, Real(0.7)), lo, hi)) < geo_tol);             // on a face
  const Vec<3> lo3(0, 0, 0), hi3(1, 1, 1);
  CHECK(std::abs(sph::box_distance<3>(Vec<3>(2, 2, 2), lo3, hi3) - std::sqrt(Real(3))) < geo_tol);
  CHECK(std::abs(sph::box_distance<3>(Vec<3>(Real(0.5), Real(0.5), Real(0.1)), lo3, hi3) - Real(-0.1)) < geo_tol);
  CHECK(std::abs(sph::box_distance<3>(Vec<3>(Real(0.5), 3, Real(0.5)), lo3, hi3) - 2) < geo_tol);
}

TEST_CASE("geometry: polygon_distance and polygon_contains, both orientations", "[geometry]") {
  for (const bool ccw : {true, false}) {
    INFO((ccw ? "counter-clockwise" : "clockwise"));
    const Polygon sq = square(ccw);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(0.5), Real(0.5)), sq) - Real(-0.5)) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(0.5), Real(0.1)), sq) - Real(-0.1)) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(2, Real(0.5)), sq) - 1) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(2, 2), sq) - std::sqrt(Real(2))) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(-0.3), Real(-0.4)), sq) - Real(0.5)) < geo_tol);
    CHECK(sph::polygon_contains(sq, Vec<2>(Real(0.5), Real(0.5))));
    CHECK(sph::polygon_contains(sq, Vec<2>(Real(0.99), Real(0.01))));
    CHECK_FALSE(sph::polygon_contains(sq, Vec<2>(Real(1.01), Real(0.5))));
    CHECK_FALSE(sph::polygon_contains(sq, Vec<2>(Real(0.5), Real(-0.01))));
    // Triangle: distance to the slanted side.
    const Polygon tri = ccw ? Polygon{Vec<2>(0, 0), Vec<2>(1, 0), Vec<2>(0, 1)}
                            : Polygon{Vec<2>(0, 1), Vec<2>(1, 0), Vec<2>(0, 0)};
    CHECK(std::abs(sph::polygon_distance(Vec<2>(1, 1), tri) - std::sqrt(Real(0.5))) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(0.25), Real(0.25)), tri) + Real(0.25)) < geo_tol);
    CHECK(sph::polygon_contains(tri, Vec<2>(Real(0.2), Real(0.2))));
    CHECK_FALSE(sph::polygon_contains(tri, Vec<2>(Real(0.6), Real(0.6))));
    // Concave L-shape: the notch is outside.
    Polygon L{Vec<2>(0, 0), Vec<2>(2, 0), Vec<2>(2, 1), Vec<2>(1, 1), Vec<2>(1, 2), Vec<2>(0, 2)};
    if (!ccw) std::reverse(L.begin(), L.end());
    CHECK(sph::polygon_contains(L, Vec<2>(Real(0.5), Real(1.5))));
    CHECK(sph::polygon_contains(L, Vec<2>(Real(1.5), Real(0.5))));
    CHECK_FALSE(sph::polygon_contains(L, Vec<2>(Real(1.5), Real(1.5))));
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(1.5), Real(1.5)), L) - Real(0.5)) < geo_tol);
    // Inside, nearest to the reentrant corner (1, 1).
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(0.9), Real(0.9)), L) + std::sqrt(Real(0.02))) < geo_tol);
    CHECK(std::abs(sph::polygon_distance(Vec<2>(Real(0.5), Real(1.9)), L) + Real(0.1)) < geo_tol);
  }
}

TEST_CASE("geometry: outline_points cover the outline with outward unit normals", "[geometry]") {
  for (const bool ccw : {true, false}) {
    INFO((ccw ? "counter-clockwise" : "clockwise"));
    {
      INFO("square, spacing 0.3");
      check_outline(square(ccw), Real(0.3));
    }
    {
      INFO("square, spacing 0.25 (edges exact multiples: 4 parts, not 5)");
      check_outline(square(ccw), Real(0.25));
      CHECK(sph::outline_points(square(ccw), Real(0.25)).size() == 16);
    }
    {
      INFO("triangle with a 30-degree apex, spacing 0.07");
      check_outline(sharp_triangle(ccw), Real(0.07));
    }
    // Normals of straight edges are perpendicular to the edge: on the bottom of the square, (0, -1).
    const auto pts = sph::outline_points(square(ccw), Real(0.3));
    for (const auto& o : pts) {
      if (o.x.y() == 0 && o.x.x() > 0 && o.x.x() < 1) {
        CHECK(std::abs(o.outward_normal.x()) < geo_tol);
        CHECK(std::abs(o.outward_normal.y() + 1) < geo_tol);
      }
      // The vertex normal at the corner (0, 0) is the diagonal.
      if (o.x == Vec<2>(0, 0)) {
        CHECK(std::abs(o.outward_normal.x() + std::sqrt(Real(0.5))) < geo_tol);
        CHECK(std::abs(o.outward_normal.y() + std::sqrt(Real(0.5))) < geo_tol);
      }
    }
    // The apex normal of the sharp triangle points straight up (its bisector).
    const auto tri = sph::outline_points(sharp_triangle(ccw), Real(0.07));
    const auto apex = std::find_if(tri.begin(), tri.end(), [](const sph::OutlinePoint& o) { return o.x == Vec<2>(0, 1); });
    REQUIRE(apex != tri.end());
    CHECK(std::abs(apex->outward_normal.x()) < geo_tol);
    CHECK(std::abs(apex->outward_normal.y() - 1) < geo_tol);
  }
}

TEST_CASE("geometry: box_tank's signed distance is positive in the wall shell, negative inside", "[geometry]") {
  const Real t = Real(0.03);
  const auto tank = sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(0.3), Real(0.2)), t);
  CHECK(std::abs(tank.signed_distance(Vec<2>(Real(0.15), Real(0.1))) + Real(0.1)) < geo_tol);
  CHECK(std::abs(tank.signed_distance(Vec<2>(Real(0.01), Real(0.1))) + Real(0.01)) < geo_tol);
  CHECK(std::abs(tank.signed_distance(Vec<2>(Real(-0.01), Real(0.1))) - Real(0.01)) < geo_tol);
  CHECK(std::abs(tank.signed_distance(Vec<2>(Real(0.15), Real(0.215))) - Real(0.015)) < geo_tol);
  CHECK(std::abs(tank.signed_distance(Vec<2>(Real(0.15), Real(-0.025))) - Real(0.025)) < geo_tol);
  CHECK(tank.signed_distance(Vec<2>(Real(0.305), Real(0.1))) > 0);
  CHECK(tank.signed_distance(Vec<2>(Real(0.295), Real(0.1))) < 0);
  // The box in which the wall is laid encloses the shell.
  CHECK((tank.lo - Vec<2>(-t, -t)).norm() < geo_tol);
  CHECK((tank.hi - Vec<2>(Real(0.3) + t, Real(0.2) + t)).norm() < geo_tol);
  // The outline is the tank's inside boundary.
  REQUIRE(tank.outlines.size() == 1);
  CHECK(tank.outlines[0].size() == 4);
  // Surface normal in the wall points into the fluid.
  const Vec<2> n = sph::surface_normal<2>(tank, Vec<2>(Real(-0.015), Real(0.1)), Real(1e-4));
  CHECK(std::abs(n.x() - 1) < 1e-6);  // central difference of a linear distance: rounding only
  CHECK(std::abs(n.y()) < 1e-6);
  // 3D.
  const auto tank3 = sph::box_tank<3>(Vec<3>(0, 0, 0), Vec<3>(Real(0.1), Real(0.1), Real(0.1)), t);
  CHECK(tank3.signed_distance(Vec<3>(Real(0.05), Real(0.05), Real(0.05))) < 0);
  CHECK(std::abs(tank3.signed_distance(Vec<3>(Real(0.05), Real(0.05), Real(-0.02))) - Real(0.02)) < geo_tol);
  CHECK(tank3.outlines.empty());
}

namespace {

template <int D>
void check_dynamic_shell(const Vec<D>& lo, const Vec<D>& hi) {
  sph::Settings<D> s;
  s.dx = Real(0.01);
  s.h_over_dx = Real(1.33);
  const Real dx = s.dx;
  const Real layers = std::ceil(2 * s.h() / dx);  // 2.66 -> 3
  REQUIRE(layers == 3);
  const Real thickness = layers * dx;
  const auto tank = sph::box_tank<D>(lo, hi, thickness);
  auto treatment = sph::make_boundary_treatment<D>("dynamic");
  REQUIRE(treatment->name() == "dynamic");
  sph::ParticleSet<D> P;
  const std::int32_t body = 2;
  treatment->lay_particles(tank, s, body, P);
  REQUIRE(P.size() > 0);
  REQUIRE(P.count(sph::Kind::dynamic) == P.size());

  std::set<std::vector<long>> laid;
  Real mass = dx * dx * s.eos.rho0;
  if constexpr (D == 3) mass *= dx;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Real d = tank.signed_distance(P.x[i]);
    INFO("particle " << i << " signed distance " << d);
    REQUIRE(d > 0);               // never inside the tank
    REQUIRE(d <= thickness);      // within the shell
    REQUIRE(P.body[i] == body);
    REQUIRE(P.m[i] == Approx(mass).epsilon(product_tol));  // rho0 dx^D, product order differs: rounding
    REQUIRE(P.rho[i] == s.eos.rho0);
    REQUIRE(std::abs(P.normal[i].norm() - 1) < 1e-6);  // normalised central difference: rounding
    // The normal points out of the wall, towards the tank: stepping along it lowers the distance.
    REQUIRE(tank.signed_distance(Vec<D>(P.x[i] + Real(0.1) * dx * P.normal[i])) < d);
    laid.insert(lattice_key<D>(P.x[i], dx));
  }
  CHECK(laid.size() == P.size());  // no duplicates

  // No gap: every lattice point of the shell 0 < d <= thickness is present.
  const Vec<D> margin = Vec<D>::Constant(thickness + 2 * dx);
  std::size_t shell = 0, missing = 0;
  const auto all = sph::lattice_points<D>(Vec<D>(lo - margin), Vec<D>(hi + margin), dx, [](const Vec<D>&) { return true; });
  for (const auto& p : all) {
    const Real d = tank.signed_distance(p);
    if (d > 0 && d <= thickness) {
      ++shell;
      if (!laid.count(lattice_key<D>(p, dx))) ++missing;
    }
  }
  CHECK(missing == 0);
  CHECK(shell == P.size());
  // Full support: every lattice point outside the tank within 2h of a fluid lattice point inside
  // the tank is a wall particle (the property the shell's thickness exists for).
  const auto fluid = sph::lattice_points<D>(lo, hi, dx, [](const Vec<D>&) { return true; });
  std::size_t uncovered = 0;
  for (const auto& p : all) {
    if (tank.signed_distance(p) <= 0 || laid.count(lattice_key<D>(p, dx))) continue;
    for (const auto& f : fluid)
      if ((p - f).norm() < 2 * s.h()) {
        ++uncovered;
        break;
      }
  }
  CHECK(uncovered == 0);
}

}  // namespace

TEST_CASE("geometry: dynamic boundary lays a gap-free shell ceil(2h/dx) dx thick outside the tank", "[geometry]") {
  check_dynamic_shell<2>(Vec<2>(0, 0), Vec<2>(Real(0.3), Real(0.2)));
  // Count for the 2D tank: 36 x 26 lattice points in [-0.03, 0.33] x [-0.03, 0.23] minus the
  // 30 x 20 inside, minus the outermost corner point of each corner (distance 0.025 sqrt 2 > 0.03).
  sph::Settings<2> s;
  sph::ParticleSet<2> P;
  sph::DynamicBoundary<2>{}.lay_particles(sph::box_tank<2>(Vec<2>(0, 0), Vec<2>(Real(0.3), Real(0.2)), Real(0.03)), s, 0, P);
  CHECK(P.size() == 36 * 26 - 30 * 20 - 4);
  check_dynamic_shell<3>(Vec<3>(0, 0, 0), Vec<3>(Real(0.06), Real(0.05), Real(0.04)));
}
