// The wall's surface contact (boundary/detail/surface_contact.hpp, wall_contact = "surface"):
// zero at rest on a face, a push along the surface's normal that reaches round a convex corner,
// out of the solid from inside, on a rotated body, and the exact reaction in the body's load.
#include <catch2/catch.hpp>

#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <cmath>
#include <string>
#include <type_traits>

using sph::Kind;
using sph::Real;
using sph::Vec;

namespace {

constexpr Real dx = Real(0.01);

/// One lone fluid particle at rest at rho0 (p = 0) beside a square body [0.1, 0.2]^2 laid on the
/// lattice, no gravity: the only push on it is the contact's. Returns its acceleration after one
/// step and the body's load (the step moves it by about a dt^2 of a few kilometres per second
/// squared, far below dx).
struct Lone {
  Vec<2> acceleration = Vec<2>::Zero();
  Vec<2> force = Vec<2>::Zero();  // the fluid's force on the body
  Real mass = 0;
};
Lone lone_particle(const std::string& treatment, const std::string& contact, const Vec<2>& at_body,
                   Real angle = 0) {
  sph::Settings<2> s;
  s.dx = dx;
  s.gravity = Vec<2>::Zero();
  s.kernel_gradient_correction = false;
  s.adaptive_dt = false;
  s.dt = Real(1e-6);
  sph::Simulation<2> sim(s);
  sph::SolidGeometry<2> square;
  const Vec<2> lo(Real(0.1), Real(0.1)), hi(Real(0.2), Real(0.2));
  square.signed_distance = [lo, hi](const Vec<2>& x) { return -sph::box_distance<2>(x, lo, hi); };
  square.lo = lo;
  square.hi = hi;
  sph::TreatmentOptions o;
  o.words["wall_contact"] = contact;
  const std::int32_t body = sim.add_body("square", sph::make_boundary_treatment<2>(treatment, o), square, {});
  // The body turned about its centre by `angle`; the particle is placed in the body's frame.
  sph::RigidPose<2> pose;
  const Vec<2> centre(Real(0.15), Real(0.15));
  pose.rotation = sph::rotation_2d(angle);
  pose.centre = centre - pose.rotation * centre;
  sim.place_body(body, pose);
  auto& P = sim.particles();
  const Real m = s.eos.rho0 * s.particle_volume();
  P.add(pose.to_lab(at_body), Vec<2>::Zero(), s.eos.rho0, m, Kind::fluid);
  sim.initialize();
  sim.step();
  Lone out;
  out.mass = m;
  out.force = sim.load(body).force;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().kind[i] == Kind::fluid) out.acceleration = sim.acceleration()[i];
  // In the body's frame.
  out.acceleration = pose.rotation.transpose() * out.acceleration;
  out.force = pose.rotation.transpose() * out.force;
  return out;
}

/// The law on the distance d outside the surface: eq 15's contact form with the gap dx/2
/// between a particle at rest and the surface as its spacing.
Real law(Real d, Real c0, Real h) { return sph::liu2012::contact_factor(d, c0, dx / 2, h) * d; }

}  // namespace

TEST_CASE("surface contact: a particle cutting across a convex corner is pushed out along the corner's normal",
          "[boundary][surface_contact]") {
  const std::string treatment = GENERATE(as<std::string>{}, "generalized_wall", "dynamic");
  INFO("treatment " << treatment);
  // 0.2 dx out from the corner (0.2, 0.2) along its diagonal: 0.2 dx from the solid, but
  // 0.2 dx + dx / sqrt(2) = 0.91 dx from the nearest wall particle (0.195, 0.195), where the
  // particles' spring is almost spent. The surface's push is the law at d = 0.2 dx, along the
  // diagonal.
  const Vec<2> diagonal = Vec<2>(1, 1).normalized();
  const Vec<2> at = Vec<2>(Real(0.2), Real(0.2)) + Real(0.2) * dx * diagonal;
  const Lone surface = lone_particle(treatment, "surface", at);
  const Lone particles = lone_particle(treatment, "on", at);
  const Lone off = lone_particle(treatment, "off", at);
  const sph::Settings<2> s;
  const Real expected = law(Real(0.2) * dx, s.eos.c0, s.h_over_dx * dx);
  INFO("surface " << surface.acceleration.transpose() << ", particles' spring " << particles.acceleration.transpose()
                  << ", off " << off.acceleration.transpose() << " m/s^2; the law " << expected);
  CHECK(off.acceleration.norm() < 1e-6);
  // The law at d = 0.2 dx is several hundred m/s^2; the gradient of the box's distance is exact
  // off the medial axis, so the direction is the diagonal to round-off of the finite difference.
  CHECK(surface.acceleration.dot(diagonal) == Approx(expected).epsilon(1e-3));
  CHECK(std::abs(surface.acceleration.x() - surface.acceleration.y()) < 1e-3 * expected);
  // The particles' spring there is far weaker: that is how fluid got in at the 3D box's edges.
  CHECK(particles.acceleration.norm() < 0.25 * surface.acceleration.norm());
  // The body takes the exact reaction.
  CHECK((surface.force + surface.mass * surface.acceleration).norm() < 1e-6 * surface.mass * expected);
}

TEST_CASE("surface contact: nothing at rest on a face, out of the solid from inside, on a turned body",
          "[boundary][surface_contact]") {
  // At rest: dx/2 from the face x = 0.2 (one spacing from the wall particle at 0.195), between
  // two wall particles' rows, the same as without a contact: the law is continuous and zero at
  // dx/2, so the round-off of the distance leaves a push some 1e-14 of its scale 0.01 c0^2 / dx.
  const Vec<2> rest(Real(0.2) + dx / 2, Real(0.152));
  const Lone at_rest = lone_particle("generalized_wall", "surface", rest);
  const Lone off = lone_particle("generalized_wall", "off", rest);
  CHECK(off.acceleration.norm() < 1e-9);
  CHECK(at_rest.acceleration.norm() < (std::is_same_v<Real, float> ? 1e-3 : 1e-9));
  // Inside, 0.1 dx behind the face: pushed out along +x, as from a fiftieth of dx.
  const Lone inside = lone_particle("generalized_wall", "surface", Vec<2>(Real(0.2) - Real(0.1) * dx, Real(0.152)));
  const sph::Settings<2> s;
  const Real strongest = law(Real(0.02) * dx, s.eos.c0, s.h_over_dx * dx);
  INFO("inside: " << inside.acceleration.transpose() << " m/s^2; the law at dx/50 " << strongest);
  CHECK(inside.acceleration.x() > 0.99 * strongest);
  CHECK(std::abs(inside.acceleration.y()) < 1e-3 * inside.acceleration.x());
  // The body turned by 0.5 rad: the face, its normal and the push turn with it (the solid is the
  // one laid at the initial pose, Boundary::depth_of).
  const Vec<2> near_face(Real(0.2) + Real(0.25) * dx, Real(0.152));
  const Lone turned = lone_particle("generalized_wall", "surface", near_face, Real(0.5));
  const Lone straight = lone_particle("generalized_wall", "surface", near_face);
  INFO("in the body's frame: turned " << turned.acceleration.transpose() << ", straight "
                                      << straight.acceleration.transpose());
  CHECK(turned.acceleration.x() == Approx(straight.acceleration.x()).epsilon(1e-3));
  CHECK(std::abs(turned.acceleration.y()) < 1e-3 * turned.acceleration.x());
  CHECK((turned.force + turned.mass * turned.acceleration).norm() < 1e-6 * turned.mass * turned.acceleration.norm());
}
