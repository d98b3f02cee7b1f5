// Two-way coupling with Bullet (coupling::CoupledBodies): a body alone falls as g t^2 / 2, the
// fluid's load on bodies is the exact reaction of what their particles exert on the fluid, and in
// 2D a body never leaves the x-y plane nor turns about x or y.
#include <catch2/catch.hpp>

#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace {

using sph::Real;
using sph::Simulation;
using sph::Vec;

sph::Settings<2> settings_2d() {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  return s;
}

// The same with a fixed dt of 1e-4 s, for the tests without fluid.
sph::Settings<2> settings_fixed_dt() {
  auto s = settings_2d();
  s.adaptive_dt = false;
  s.dt = 1e-4;
  return s;
}

btTransform at(double x, double y, double angle = 0) {
  btTransform T;
  T.setIdentity();
  T.setOrigin(btVector3(x, y, 0));
  T.setRotation(btQuaternion(btVector3(0, 0, 1), angle));
  return T;
}

}  // namespace

TEST_CASE("a coupled body alone falls as g t^2 / 2 and carries its particles", "[coupling]") {
  auto s = settings_fixed_dt();
  // Both time schemes: velocity Verlet calls the driver once per step and then corrected(),
  // which must leave a body under gravity alone on the same exact parabola.
  s.time_scheme = GENERATE(as<std::string>{}, "predictor_corrector", "velocity_verlet");
  INFO("time scheme " << s.time_scheme);
  Simulation<2> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(0, -9.81, 0, 2);
  const double r = 0.05;
  btRigidBody& body = world->create_body(coupling::circle_shape(r), 1000 * M_PI * r * r, at(0.5, 1.0));
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  const auto index = bodies->attach(sim, body, "disc", sph::make_boundary_treatment<2>("coupled_dynamic"),
                                    sph::circle_solid(Vec<2>(0.5, 1.0), Real(r), s.dx));
  sim.initialize();
  const auto& P = sim.particles();
  REQUIRE(P.size() > 0);
  // A particle's offset from the centre, by id, before and after.
  const std::uint32_t probe_id = P.id[0];
  const Vec<2> offset0 = P.x[0] - Vec<2>(0.5, 1.0);
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) sim.step();
  const double t = sim.time();
  REQUIRE(t == Approx(steps * s.dt));
  const auto pose = coupling::pose_of<2>(body);
  // Without contacts the pose follows the mean of the old and new velocities (trapezoidal
  // rule), exact for a constant acceleration: y0 - g t^2 / 2 to round-off. Bullet's
  // semi-implicit Euler alone, y_n = y0 - g t^2 / 2 - g t dt / 2, is 4.9e-5 m off here.
  const double exact = 1.0 - 9.81 * t * t / 2;
  INFO("y - (y0 - g t^2 / 2) = " << pose.centre.y() - exact << " m");
  CHECK(std::abs(pose.centre.y() - exact) < 2e-12);
  CHECK(pose.velocity.y() == Approx(-9.81 * t).epsilon(1e-9));
  CHECK(pose.centre.x() == 0.5);
  CHECK(sim.boundaries()[index].pose.centre.y() == pose.centre.y());
  // The pose the treatments see carries the body's acceleration: gravity alone, no fluid.
  CHECK((sim.boundaries()[index].pose.acceleration - Vec<2>(0, Real(-9.81))).norm() < 1e-12);
  // The particle moved rigidly with the body, and its wall velocity is the body's.
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.id[i] != probe_id) continue;
    CHECK((P.x[i] - pose.centre - offset0).norm() < 1e-12);
    CHECK((P.v_wall[i] - pose.velocity).norm() < 1e-12);
  }
}

namespace {

// Water in a box tank whose walls are a rigid body held still (no driver moves it), with a
// floating disc and a box dropped into it: every virtual particle belongs to a body whose load
// the simulation evaluates.
struct FluidWithBodies {
  std::unique_ptr<Simulation<2>> sim;
  std::shared_ptr<coupling::RigidWorld> world;
  std::shared_ptr<coupling::CoupledBodies<2>> bodies;
  btRigidBody* disc = nullptr;
  btRigidBody* box = nullptr;
  std::int32_t tank = -1;
};

// With driven = false the disc and the box are bodies that no driver moves (held still).
FluidWithBodies fluid_with_bodies(const std::string& treatment, bool kgc, bool driven = true,
                                  sph::Turbulence turbulence = sph::Turbulence::off) {
  auto s = settings_2d();
  s.kernel_gradient_correction = kgc;
  s.turbulence = turbulence;
  FluidWithBodies f;
  f.sim = std::make_unique<Simulation<2>>(s);
  const Real layers = std::ceil(2 * s.h() / s.dx);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(0.4, 0.3), layers * s.dx);
  f.tank = f.sim->add_body("tank", sph::make_boundary_treatment<2>(treatment), tank, sph::RigidPose<2>{});
  f.world = std::make_shared<coupling::RigidWorld>(0, -9.81, 0, 2);
  f.bodies = std::make_shared<coupling::CoupledBodies<2>>(f.world);
  const double r = 0.04;
  f.disc = &f.world->create_body(coupling::circle_shape(r), 500 * M_PI * r * r, at(0.12, 0.16));
  f.disc->setLinearVelocity(btVector3(0.3, -1.0, 0));
  const auto disc_solid = sph::circle_solid(Vec<2>(0.12, 0.16), Real(r), s.dx);
  if (driven) f.bodies->attach(*f.sim, *f.disc, "disc", sph::make_boundary_treatment<2>(treatment), disc_solid);
  else f.sim->add_body("disc", sph::make_boundary_treatment<2>(treatment), disc_solid, coupling::pose_of<2>(*f.disc));
  // A box tilted by 0.3 rad, off-centre in the water so the fluid turns it.
  const sph::Polygon square{Vec<2>(-0.03, -0.03), Vec<2>(0.03, -0.03), Vec<2>(0.03, 0.03), Vec<2>(-0.03, 0.03)};
  f.box = &f.world->create_body(coupling::polygon_shape(square), 800 * 0.06 * 0.06, at(0.28, 0.12, 0.3));
  f.box->setAngularVelocity(btVector3(0, 0, 2.0));
  sph::Polygon placed;
  const Eigen::Matrix2d R = sph::rotation_2d(0.3).cast<double>();
  for (const auto& v : square) placed.push_back((Vec<2>(0.28, 0.12) + (R * v.cast<double>()).cast<Real>()));
  const auto box_solid = sph::polygon_solid(placed);
  if (driven) f.bodies->attach(*f.sim, *f.box, "box", sph::make_boundary_treatment<2>(treatment), box_solid);
  else f.sim->add_body("box", sph::make_boundary_treatment<2>(treatment), box_solid, coupling::pose_of<2>(*f.box));
  sph::fill_box<2>(f.sim->particles(), s, Vec<2>::Zero(), Vec<2>(0.4, 0.2), {&tank, &disc_solid, &box_solid});
  sph::set_hydrostatic<2>(f.sim->particles(), s, Real(0.2));
  f.sim->initialize();
  return f;
}

}  // namespace

namespace {

/// The fluid's momentum balance after 20 steps: |sum_i m_i (a_i - g) over the fluid + the loads
/// on all bodies| and sum_i |m_i (a_i - g)| (its scale), and the disc's load.
struct MomentumBalance {
  double residual = 0, scale = 0, disc_load = 0;
};
MomentumBalance momentum_balance(const std::string& treatment, bool kgc,
                                 sph::Turbulence turbulence = sph::Turbulence::off) {
  auto f = fluid_with_bodies(treatment, kgc, true, turbulence);
  for (int k = 0; k < 20; ++k) f.sim->step();  // the bodies move, the fluid hits them
  const auto& P = f.sim->particles();
  const auto& a = f.sim->acceleration();
  const Vec<2> g = f.sim->settings().gravity;
  Vec<2> sum = Vec<2>::Zero();
  MomentumBalance out;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != sph::Kind::fluid) continue;
    sum += P.m[i] * (a[i] - g);
    out.scale += P.m[i] * (a[i] - g).norm();
  }
  for (std::int32_t b = 0; b < 3; ++b) sum += f.sim->load(b).force;
  out.residual = sum.norm();
  out.disc_load = f.sim->load(1).force.norm();
  return out;
}

}  // namespace

TEST_CASE("the loads on the bodies are the exact reaction of what their particles exert on the fluid",
          "[coupling]") {
  // Without the kernel gradient correction every fluid-fluid pair term of eq (6) is antisymmetric,
  // so the fluid's momentum changes only through the walls and bodies: sum_i m_i (a_i - g) over
  // the fluid plus the loads on all bodies (the tank included) must vanish to round-off.
  // With KGC on, L_i grad W_ij is not antisymmetric in i and j, so the fluid-fluid pairs no longer
  // cancel: the balance then holds only to the size of the correction, printed here, not asserted.
  for (const std::string treatment : {"coupled_dynamic", "dynamic", "generalized_wall", "ghost_mirror", "repulsive_lj"}) {
    CAPTURE(treatment);
    const MomentumBalance with_kgc = momentum_balance(treatment, true);
    WARN(treatment << " with KGC on: momentum residual |sum m a + loads| / sum |m a| = "
                   << with_kgc.residual / with_kgc.scale);
    const MomentumBalance m = momentum_balance(treatment, false);
    REQUIRE(m.scale > 0);
    CHECK(m.disc_load > 1e-3 * m.scale / 100);  // the disc does feel the fluid
    CHECK(m.residual < 1e-11 * m.scale);
  }
}

TEST_CASE("the loads stay the exact reaction with an eddy-viscosity model on", "[coupling][turbulence]") {
  // The eddy stress's pair term is antisymmetric between fluid particles and taken into the bodies'
  // reactions as the fluid's sums take it (sph/turbulence.hpp), so the balance above still holds
  // to round-off without KGC.
  for (const auto model : {sph::Turbulence::sps, sph::Turbulence::mixing_length})
    for (const std::string treatment : {"coupled_dynamic", "dynamic", "generalized_wall"}) {
      CAPTURE(treatment);
      const MomentumBalance m = momentum_balance(treatment, false, model);
      REQUIRE(m.scale > 0);
      CHECK(m.residual < 1e-11 * m.scale);
    }
}

TEST_CASE("the load and its torque are the sums of the body's particle forces", "[coupling]") {
  // Bodies held still, so that the particles are where the last stage saw them.
  auto f = fluid_with_bodies("coupled_dynamic", true, false);
  for (int k = 0; k < 10; ++k) f.sim->step();
  const auto& P = f.sim->particles();
  const auto& wf = f.sim->wall_force();
  for (std::int32_t b : {1, 2}) {
    const auto& B = f.sim->boundaries()[static_cast<std::size_t>(b)];
    Vec<2> force = Vec<2>::Zero();
    Real torque = 0;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] == sph::Kind::fluid || P.body[i] != b) continue;
      force += wf[i];
      const Vec<2> r = P.x[i] - B.pose.centre;
      torque += r.x() * wf[i].y() - r.y() * wf[i].x();
    }
    CHECK((force - B.load.force).norm() <= 1e-12 * (force.norm() + 1));
    CHECK(std::abs(torque - B.load.torque[0]) <= 1e-12 * (std::abs(torque) + 1));
  }
}

TEST_CASE("in 2D a coupled body stays in the x-y plane and turns about z only", "[coupling]") {
  auto f = fluid_with_bodies("coupled_dynamic", true);
  for (int k = 0; k < 40; ++k) f.sim->step();
  for (btRigidBody* b : {f.disc, f.box}) {
    const btTransform& T = b->getCenterOfMassTransform();
    CHECK(T.getOrigin().z() == 0.0);
    CHECK(b->getLinearVelocity().z() == 0.0);
    CHECK(b->getAngularVelocity().x() == 0.0);
    CHECK(b->getAngularVelocity().y() == 0.0);
    const btMatrix3x3& R = T.getBasis();
    CHECK(R[0][2] == 0.0);
    CHECK(R[1][2] == 0.0);
    CHECK(R[2][0] == 0.0);
    CHECK(R[2][1] == 0.0);
    CHECK(R[2][2] == 1.0);
  }
  // The box did turn and move (the test would be empty otherwise).
  const auto box = coupling::pose_of<2>(*f.box);
  CHECK(std::abs(std::atan2(box.rotation(1, 0), box.rotation(0, 0)) - 0.3) > 1e-3);
}

TEST_CASE("polygon mass properties", "[coupling]") {
  // A 0.2 x 0.1 rectangle with a corner at (1, 1): centroid (1.1, 1.05), J = A (a^2 + b^2) / 12.
  const sph::Polygon rect{Vec<2>(1, 1), Vec<2>(1.2, 1), Vec<2>(1.2, 1.1), Vec<2>(1, 1.1)};
  const auto m = coupling::polygon_mass(rect);
  CHECK(m.area == Approx(0.02));
  CHECK(m.centroid.x() == Approx(1.1));
  CHECK(m.centroid.y() == Approx(1.05));
  CHECK(m.polar_moment == Approx(0.02 * (0.04 + 0.01) / 12));
  const sph::Polygon l_shape{Vec<2>(0, 0), Vec<2>(2, 0), Vec<2>(2, 1), Vec<2>(1, 1), Vec<2>(1, 2), Vec<2>(0, 2)};
  CHECK_THROWS_AS(coupling::polygon_shape(l_shape), std::invalid_argument);
}

TEST_CASE("a kinematic body follows its prescribed motion and pushes a dynamic one", "[coupling]") {
  auto s = settings_fixed_dt();
  Simulation<2> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(0, 0, 0, 2);  // no gravity: only the push
  const double r = 0.05;
  btRigidBody& pusher = world->create_body(coupling::circle_shape(r), 0, at(0.2, 0.5));
  btRigidBody& ball = world->create_body(coupling::circle_shape(r), 1.0, at(0.35, 0.5));
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  // The pusher moves right at 1 m/s and reaches the ball (gap 0.05 m) after 0.05 s.
  auto motion = [](double t) {
    sph::RigidPose<2> p;
    p.centre = Vec<2>(Real(0.2 + 1.0 * t), Real(0.5));
    p.velocity = Vec<2>(1, 0);
    return p;
  };
  const auto k = bodies->attach(sim, pusher, "pusher", sph::make_boundary_treatment<2>("dynamic"),
                                sph::circle_solid(Vec<2>(0.2, 0.5), Real(r), s.dx), motion);
  bodies->attach(sim, ball, "ball", sph::make_boundary_treatment<2>("dynamic"),
                 sph::circle_solid(Vec<2>(0.35, 0.5), Real(r), s.dx));
  sim.initialize();
  for (int n = 0; n < 1000; ++n) sim.step();  // to t = 0.1 s
  const double t = sim.time();
  // The particles of the kinematic body are where its motion says, moving with it.
  const auto& P = sim.particles();
  const auto& B = sim.boundaries()[static_cast<std::size_t>(k)];
  CHECK(B.pose.centre.x() == Approx(0.2 + t).epsilon(1e-12));
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.body[i] != k) continue;
    CHECK((P.x[i] - (B.pose.centre + P.x_body[i])).norm() < 1e-12);
    CHECK((P.v_wall[i] - Vec<2>(1, 0)).norm() < 1e-12);
  }
  // Bullet's contact made the ball move away in +x, ahead of the pusher.
  const auto ball_pose = coupling::pose_of<2>(ball);
  CHECK(ball_pose.velocity.x() > 0.5);
  CHECK(ball_pose.centre.x() > 0.35);
  CHECK(ball_pose.centre.x() - B.pose.centre.x() > 2 * r - 0.01);
}

TEST_CASE("a body dropped on a static wall comes to rest on it through Bullet's contact", "[coupling]") {
  auto s = settings_fixed_dt();
  Simulation<2> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(0, -9.81, 0, 2);
  world->add_static_box({0, -0.1, 0}, {1, 0, 0});  // a floor whose top is y = 0
  const double r = 0.05;
  btRigidBody& disc = world->create_body(coupling::circle_shape(r), 1.0, at(0.5, 0.1));
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  bodies->attach(sim, disc, "disc", sph::make_boundary_treatment<2>("dynamic"),
                 sph::circle_solid(Vec<2>(0.5, 0.1), Real(r), s.dx));
  sim.initialize();
  for (int n = 0; n < 5000; ++n) sim.step();  // 0.5 s: it falls 0.05 m in 0.1 s, then rests
  const auto pose = coupling::pose_of<2>(disc);
  // Resting on the floor: centre one radius up, within Bullet's contact tolerance (a few mm).
  CHECK(std::abs(pose.centre.y() - r) < 0.005);
  CHECK(std::abs(pose.velocity.y()) < 0.05);
}

TEST_CASE("a body attached from your own particle set behaves as the one laid from its solid", "[coupling]") {
  // Lay a disc from its solid, copy its particles, attach the copy as a particle set: the two
  // runs must agree bit for bit.
  auto run = [](bool own) {
    auto s = settings_2d();
    auto sim = std::make_unique<Simulation<2>>(s);
    const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(0.3, 0.3), 3 * s.h());
    sim->add_boundary("tank", sph::make_boundary_treatment<2>("dynamic"), tank);
    auto world = std::make_shared<coupling::RigidWorld>(0, -9.81, 0, 2);
    const double r = 0.04;
    btRigidBody& disc = world->create_body(coupling::circle_shape(r), 500 * M_PI * r * r, at(0.15, 0.2));
    auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
    const auto solid = sph::circle_solid(Vec<2>(0.15, 0.2), Real(r), s.dx);
    if (own) {
      sph::ParticleSet<2> laid;
      sph::make_boundary_treatment<2>("coupled_dynamic")->lay_particles(solid, s, 0, laid);
      std::vector<sph::VirtualParticle<2>> set;
      for (std::size_t i = 0; i < laid.size(); ++i) set.push_back({laid.x[i], laid.kind[i], laid.normal[i]});
      bodies->attach(*sim, disc, "disc", sph::make_boundary_treatment<2>("coupled_dynamic"), set);
    } else {
      bodies->attach(*sim, disc, "disc", sph::make_boundary_treatment<2>("coupled_dynamic"), solid);
    }
    sph::fill_box<2>(sim->particles(), s, Vec<2>::Zero(), Vec<2>(0.3, 0.2), {&tank, &solid});
    sph::set_hydrostatic<2>(sim->particles(), s, Real(0.2));
    sim->initialize();
    for (int k = 0; k < 30; ++k) sim->step();
    return std::make_pair(coupling::pose_of<2>(disc).centre, sim->load(1).force);
  };
  const auto a = run(false), b = run(true);
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  CHECK(a.first.y() != Real(0.2));  // it moved
}

TEST_CASE("a prescribed motion's pose carries its acceleration, and acceleration_at is the rigid one",
          "[coupling]") {
  auto s = settings_fixed_dt();
  Simulation<2> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(0, 0, 0, 2);
  const double r = 0.05;
  btRigidBody& wheel = world->create_body(coupling::circle_shape(r), 0, at(0.5, 0.5));
  auto bodies = std::make_shared<coupling::CoupledBodies<2>>(world);
  // Centre accelerating at (2, -1) m/s^2 from rest, turning at omega = 3 + 4 t rad/s.
  auto motion = [](double t) {
    sph::RigidPose<2> p;
    p.centre = Vec<2>(Real(0.5 + t * t), Real(0.5 - 0.5 * t * t));
    p.velocity = Vec<2>(Real(2 * t), Real(-t));
    p.rotation = sph::rotation_2d(Real(3 * t + 2 * t * t));
    p.omega[0] = Real(3 + 4 * t);
    return p;
  };
  const auto k = bodies->attach(sim, wheel, "wheel", sph::make_boundary_treatment<2>("dynamic"),
                                sph::circle_solid(Vec<2>(0.5, 0.5), Real(r), s.dx), motion);
  sim.initialize();
  for (int n = 0; n < 100; ++n) sim.step();
  const auto& pose = sim.boundaries()[static_cast<std::size_t>(k)].pose;
  const double t = sim.time();
  // Central differences of a velocity linear in t: exact up to round-off over 2e-6 s.
  CHECK((pose.acceleration - Vec<2>(2, -1)).norm() < 1e-6);
  CHECK(pose.alpha[0] == Approx(4).margin(1e-6));
  // a + alpha x r - omega^2 r at a point of the rim.
  const Vec<2> x = pose.centre + Vec<2>(Real(r), 0);
  const double w = 3 + 4 * t;
  const Vec<2> expected = Vec<2>(2, -1) + Vec<2>(0, Real(4 * r)) - Vec<2>(Real(w * w * r), 0);
  CHECK((pose.acceleration_at(x) - expected).norm() < 1e-5);
}


TEST_CASE("a body's normals are R n_body at every pose, not turned step by step", "[coupling]") {
  auto s = settings_fixed_dt();
  Simulation<2> sim(s);
  const sph::Polygon square{Vec<2>(0.45, 0.45), Vec<2>(0.55, 0.45), Vec<2>(0.55, 0.55), Vec<2>(0.45, 0.55)};
  sph::RigidPose<2> pose;
  pose.centre = Vec<2>(0.5, 0.5);
  const auto b = sim.add_body("square", sph::make_boundary_treatment<2>("coupled_dynamic"), sph::polygon_solid(square),
                              pose);
  const auto& P = sim.particles();
  const std::vector<Vec<2>> n0 = P.normal;  // as laid, the body at rest (not initialized: no reordering)
  // 10^5 small turns summing to 1 rad.
  const int steps = 100000;
  const double total = 1.0;
  // The step-by-step rule on the first particle with a normal, for comparison.
  std::size_t probe = 0;
  while (P.body[probe] != b || n0[probe].norm() == 0) ++probe;
  Vec<2> turned = n0[probe];
  sph::Mat<2> previous = pose.rotation;
  for (int k = 1; k <= steps; ++k) {
    pose.rotation = sph::rotation_2d(Real(total * k / steps));
    sim.place_body(b, pose);
    turned = pose.rotation * previous.transpose() * turned;
    turned /= turned.norm();
    previous = pose.rotation;
  }
  const sph::Mat<2> R = sph::rotation_2d(Real(total));
  double worst = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.body[i] != b || n0[i].norm() == 0) continue;
    worst = std::max(worst, double((P.normal[i] - R * n0[i]).norm()));
    ++count;
  }
  REQUIRE(count > 10);
  INFO("largest |n - R n0| over " << count << " normals: " << worst << "; turned step by step: "
                                  << (turned - R * n0[probe]).norm());
  CHECK(worst <= 4 * std::numeric_limits<Real>::epsilon());
}

namespace {

// A disc and a box dropped on a floor from 1 cm and 5 mm, no fluid: both rest on it through
// Bullet's contact, the box on its face with four contact points (two corners at either end of
// the unit depth), whose impulses the solver shares out iteratively from the cached ones.
struct Resting {
  std::unique_ptr<Simulation<2>> sim;
  std::shared_ptr<coupling::RigidWorld> world;
  std::shared_ptr<coupling::CoupledBodies<2>> bodies;
  btRigidBody* disc = nullptr;
  btRigidBody* box = nullptr;
};

Resting resting_bodies() {
  const auto s = settings_fixed_dt();
  Resting r;
  r.sim = std::make_unique<Simulation<2>>(s);
  r.world = std::make_shared<coupling::RigidWorld>(s.gravity);
  r.world->add_static_box({0, -0.1, 0}, {1, 0, 0});  // top at y = 0
  r.bodies = std::make_shared<coupling::CoupledBodies<2>>(r.world);
  const double radius = 0.05;
  r.disc = &r.world->create_body(coupling::circle_shape(radius), 1.0, at(0.3, 0.06));
  r.bodies->attach(*r.sim, *r.disc, "disc", sph::make_boundary_treatment<2>("dynamic"),
                   sph::circle_solid(Vec<2>(0.3, 0.06), Real(radius), s.dx));
  const sph::Polygon square{Vec<2>(-0.04, -0.04), Vec<2>(0.04, -0.04), Vec<2>(0.04, 0.04), Vec<2>(-0.04, 0.04)};
  r.box = &r.world->create_body(coupling::polygon_shape(square), 1.0, at(0.7, 0.045));
  sph::Polygon placed;
  for (const auto& v : square) placed.push_back(Vec<2>(0.7, 0.045) + v);
  r.bodies->attach(*r.sim, *r.box, "box", sph::make_boundary_treatment<2>("dynamic"), sph::polygon_solid(placed));
  r.sim->initialize();
  return r;
}

}  // namespace

TEST_CASE("a restart in Bullet's contact continues bit for bit: the contact points go through the checkpoint",
          "[coupling]") {
  constexpr int before = 1500, after = 500;  // restarted at 0.15 s, compared at 0.2 s
  auto whole = resting_bodies();
  for (int n = 0; n < before + after; ++n) whole.sim->step();
  auto first = resting_bodies();
  for (int n = 0; n < before; ++n) first.sim->step();
  REQUIRE(first.world->in_contact(*first.disc));
  REQUIRE(first.world->in_contact(*first.box));
  // The box rests on its face: several points share its weight.
  int box_points = 0;
  auto& dispatcher = *first.world->world().getDispatcher();
  for (int i = 0; i < dispatcher.getNumManifolds(); ++i) {
    const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
    if (m->getBody0() == first.box || m->getBody1() == first.box) box_points += m->getNumContacts();
  }
  CHECK(box_points == 4);
  // What the runner's checkpoint keeps (tests/unit/test_io: its round trip is bit-exact): the
  // particles, the clock, the bodies' poses and the driver's state, into the case built afresh.
  auto restart = [&](bool with_contacts) {
    auto second = resting_bodies();
    second.sim->particles() = first.sim->particles();
    second.sim->restore(first.sim->time(), first.sim->step_count());
    for (std::int32_t b : {0, 1}) {
      const auto& B = first.sim->boundaries()[static_cast<std::size_t>(b)];
      second.sim->restore_body(b, B.initial_pose, B.pose);
    }
    if (with_contacts) second.bodies->restore_state(first.bodies->state());
    second.sim->initialize(true);
    for (int n = 0; n < after; ++n) second.sim->step();
    return second;
  };
  auto same = [](const btRigidBody& a, const btRigidBody& b) {
    const auto p = coupling::pose_of<2>(a), q = coupling::pose_of<2>(b);
    return p.centre == q.centre && p.rotation == q.rotation && p.velocity == q.velocity && p.omega == q.omega;
  };
  auto off = [](const btRigidBody& a, const btRigidBody& b) {
    return double((coupling::pose_of<2>(a).centre - coupling::pose_of<2>(b).centre).norm());
  };
  const auto split = restart(true);
  CHECK(same(*split.disc, *whole.disc));
  CHECK(same(*split.box, *whole.box));
  CHECK(split.sim->particles().x == whole.sim->particles().x);
  // The poses alone do not (the manifolds rebuilt fresh: one point, no cached impulse, at the
  // first step; measured 1.5e-8 m off after one step, 5.4e-11 m after 500): the test sees it.
  const auto poses_only = restart(false);
  INFO("restarted from the poses alone, 0.05 s later: disc " << off(*poses_only.disc, *whole.disc) << " m, box "
                                                             << off(*poses_only.box, *whole.box) << " m off");
  CHECK_FALSE((same(*poses_only.disc, *whole.disc) && same(*poses_only.box, *whole.box)));
  // Both rest on the floor (centre about one radius, half a side up) and touch it.
  CHECK(std::abs(coupling::pose_of<2>(*whole.disc).centre.y() - 0.05) < 0.005);
  CHECK(std::abs(coupling::pose_of<2>(*whole.box).centre.y() - 0.04) < 0.005);
  CHECK(whole.world->in_contact(*whole.box));
}

// 3D: the same CoupledBodies with Bullet free in six degrees of freedom.
namespace {

sph::Settings<3> settings_3d(bool gravity) {
  sph::Settings<3> s;
  s.dx = Real(0.02);
  s.eos.c0 = 20;
  s.adaptive_dt = false;
  s.dt = 1e-4;
  if (!gravity) s.gravity = Vec<3>::Zero();
  return s;
}

btTransform at_3d(const btVector3& centre, const btQuaternion& rotation = btQuaternion::getIdentity()) {
  btTransform T;
  T.setIdentity();
  T.setOrigin(centre);
  T.setRotation(rotation);
  return T;
}

}  // namespace

TEST_CASE("in 3D a body at rest in still water without gravity stays put", "[coupling]") {
  // A cube 0.1 m across, its faces on the lattice's cell faces, in the middle of a block of water
  // at rest at rho0, with no gravity: the fluid's pressure is zero everywhere and stays so (the
  // continuity equation changes the density only where the fluid moves), the hydrostatic
  // virtual pressure is zero with g - a_body = 0 and the contact repulsion is zero on fluid one
  // spacing away. So the load is zero to round-off and nothing may move: a sign or an axis mixed
  // up between libsph and Bullet in 3D (gravity, the pose, the angular velocity) would.
  // Not approaching_contact (body_treatment_options' default): it switches between the contact
  // form and the full eq (15) on the sign of (v_i - v_wall) . x_ij, so a round-off velocity
  // (1e-21 m/s after the first stage) turns on 33 m/s^2 on the fluid one spacing from a face
  // (0.01 c0^2 chi f / dx) and kicks the cube (measured: 1.7e-5 m and 2 mm/s after 50 steps).
  const auto s = settings_3d(false);
  Simulation<3> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
  REQUIRE(world->dimension() == 3);
  const btVector3 c(0.15, 0.15, 0.15), half(0.05, 0.05, 0.05);
  btRigidBody& cube = world->create_body(std::make_unique<btBoxShape>(half), 500 * 0.1 * 0.1 * 0.1, at_3d(c));
  auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
  const auto solid = coupling::box_solid(coupling::pose_of<3>(cube), Vec<3>::Constant(Real(0.05)));
  sph::TreatmentOptions options = coupling::body_treatment_options();
  options.words["repulsion"] = "contact";
  const auto index =
      bodies->attach(sim, cube, "cube", sph::make_boundary_treatment<3>("coupled_dynamic", options), solid);
  sph::fill_box<3>(sim.particles(), s, Vec<3>::Zero(), Vec<3>::Constant(Real(0.3)), {&solid});
  REQUIRE(sim.particles().count(sph::Kind::fluid) == 15 * 15 * 15 - 5 * 5 * 5);
  sim.initialize();
  for (int n = 0; n < 50; ++n) sim.step();
  const auto pose = coupling::pose_of<3>(cube);
  INFO("centre moved " << (pose.centre - Vec<3>(0.15, 0.15, 0.15)).norm() << " m; load "
                       << sim.load(index).force.transpose() << " N, torque " << sim.load(index).torque.transpose());
  CHECK((pose.centre - Vec<3>(0.15, 0.15, 0.15)).norm() < 1e-12);
  CHECK((pose.rotation - sph::Mat<3>::Identity()).norm() < 1e-12);
  CHECK(pose.velocity.norm() < 1e-12);
  CHECK(pose.omega.norm() < 1e-12);
}

TEST_CASE("in 3D a coupled body falls along -z and turns about a horizontal axis", "[coupling]") {
  // No fluid: a box spinning about its x axis (a principal axis, so omega stays along it) falls
  // under gravity along -z. In 2D RigidWorld would hold it in the x-y plane and stop any turn
  // about x (the 2D test above); in 3D it must fall as z0 - g t^2 / 2 (the trapezoidal
  // rule, exact for a constant acceleration) and turn by omega t about x, carrying its particles.
  const auto s = settings_3d(true);
  Simulation<3> sim(s);
  auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
  const btVector3 c(0.2, 0.3, 1.0), half(0.05, 0.03, 0.02);
  const double mass = 800 * 0.1 * 0.06 * 0.04, omega = 2.0;
  btRigidBody& box = world->create_body(std::make_unique<btBoxShape>(half), mass, at_3d(c));
  box.setAngularVelocity(btVector3(omega, 0, 0));
  auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
  const auto index = bodies->attach(sim, box, "box", sph::make_boundary_treatment<3>("coupled_dynamic"),
                                    coupling::box_solid(coupling::pose_of<3>(box), Vec<3>(0.05, 0.03, 0.02)));
  sim.initialize();
  const auto& P = sim.particles();
  REQUIRE(P.size() > 0);
  // A particle off the x axis, by id, and its offset from the centre before.
  std::size_t k0 = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (std::abs(P.x[i].z() - c.z()) > std::abs(P.x[k0].z() - c.z())) k0 = i;
  const std::uint32_t probe_id = P.id[k0];
  const Vec<3> offset0 = P.x[k0] - Vec<3>(0.2, 0.3, 1.0);
  const int steps = 1000;
  for (int k = 0; k < steps; ++k) sim.step();
  const double t = sim.time();
  REQUIRE(t == Approx(steps * s.dt));
  const auto pose = coupling::pose_of<3>(box);
  const double exact = 1.0 - 9.81 * t * t / 2;
  INFO("z - (z0 - g t^2 / 2) = " << pose.centre.z() - exact << " m; omega " << pose.omega.transpose());
  CHECK(std::abs(pose.centre.z() - exact) < 2e-12);
  CHECK(pose.centre.x() == Approx(0.2).margin(1e-12));
  CHECK(pose.centre.y() == Approx(0.3).margin(1e-12));
  // Turned by omega t = 0.2 rad about x: R = Rx(omega t), to round-off of Bullet's exponential map.
  const sph::Mat<3> Rx = Eigen::AngleAxis<Real>(Real(omega * t), Vec<3>::UnitX()).toRotationMatrix();
  INFO("|R - Rx(omega t)| = " << (pose.rotation - Rx).norm());
  CHECK((pose.rotation - Rx).norm() < 1e-9);
  CHECK((pose.omega - Vec<3>(omega, 0, 0)).norm() < 1e-9);
  CHECK(sim.boundaries()[index].pose.rotation == pose.rotation);
  // The particle turned with the body: x - c = Rx r, and its wall velocity is v_c + omega x r.
  bool found = false;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.id[i] != probe_id) continue;
    found = true;
    CHECK((P.x[i] - pose.centre - Rx * offset0).norm() < 1e-9);
    CHECK((P.v_wall[i] - pose.velocity - pose.omega.cross(P.x[i] - pose.centre)).norm() < 1e-9);
    CHECK(std::abs(P.x[i].y() - 0.3 - offset0.y()) > 1e-3);  // it did move across y: a turn about x
  }
  CHECK(found);
}
