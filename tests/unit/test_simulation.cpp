// Whole-step properties of Simulation on small tanks with dynamic boundary particles: mass is
// conserved exactly, the result does not depend on the number of OpenMP threads (bit for bit),
// and a fluid particle leaving the domain is reported.
#include <catch2/catch.hpp>

#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/io/simulation_checkpoint.hpp>
#include <sph/settle.hpp>
#include <sph/simulation.hpp>

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace {

using sph::Real;
using sph::Simulation;
using sph::Vec;

struct ThreadCountGuard {
  int saved = omp_get_max_threads();
  ~ThreadCountGuard() { omp_set_num_threads(saved); }
};

template <int D>
struct Case {
  Vec<D> tank_hi;   // tank [0, tank_hi]
  Vec<D> water_hi;  // water [0, water_hi], surface at water_hi[D - 1]
};

Case<2> small_2d() { return {Vec<2>(Real(0.3), Real(0.2)), Vec<2>(Real(0.2), Real(0.1))}; }
// 4 x 3 x 3 = 36 fluid particles in a 0.06 x 0.05 x 0.06 tank (about 1300 wall particles).
Case<3> tiny_3d() { return {Vec<3>(Real(0.06), Real(0.05), Real(0.06)), Vec<3>(Real(0.04), Real(0.03), Real(0.03))}; }

template <int D>
sph::Settings<D> base_settings() {
  sph::Settings<D> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  return s;
}

template <int D>
std::unique_ptr<Simulation<D>> make_tank(const sph::Settings<D>& s, const Case<D>& c,
                                         const std::string& treatment = "dynamic",
                                         const sph::TreatmentOptions& options = {}) {
  auto sim = std::make_unique<Simulation<D>>(s);
  const Real layers = std::ceil(2 * s.h() / s.dx);
  const auto tank = sph::box_tank<D>(Vec<D>::Zero(), c.tank_hi, layers * s.dx);
  sim->add_boundary("tank", sph::make_boundary_treatment<D>(treatment, options), tank);
  sph::fill_box<D>(sim->particles(), s, Vec<D>::Zero(), c.water_hi, {&tank});
  sph::set_hydrostatic<D>(sim->particles(), s, c.water_hi[D - 1]);
  sim->initialize();
  return sim;
}

// State indexed by particle id (the particle order is permuted by cell every step).
template <int D>
struct State {
  std::vector<Vec<D>> x, v;
  std::vector<Real> rho, m;
  std::vector<sph::Kind> kind;
};

template <int D>
State<D> by_id(const sph::ParticleSet<D>& P) {
  State<D> s;
  const std::size_t n = P.size();
  s.x.resize(n);
  s.v.resize(n);
  s.rho.resize(n);
  s.m.resize(n);
  s.kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = P.id[i];
    REQUIRE(k < n);
    s.x[k] = P.x[i];
    s.v[k] = P.v[i];
    s.rho[k] = P.rho[i];
    s.m[k] = P.m[i];
    s.kind[k] = P.kind[i];
  }
  return s;
}

template <int D>
State<D> run(const sph::Settings<D>& s, const Case<D>& c, int threads, int steps, double* time = nullptr,
             const std::string& treatment = "dynamic", const sph::TreatmentOptions& options = {}) {
  ThreadCountGuard guard;
  omp_set_num_threads(threads);
  auto sim = make_tank<D>(s, c, treatment, options);
  for (int k = 0; k < steps; ++k) {
    sim->step();
    REQUIRE_FALSE(sim->failure().has_value());
  }
  if (time) *time = sim->time();
  return by_id<D>(sim->particles());
}

// Number of (particle, component) entries that differ in their bits (== on doubles; NaN differs).
template <int D>
std::size_t differences(const State<D>& a, const State<D>& b) {
  std::size_t diff = 0;
  REQUIRE(a.x.size() == b.x.size());
  for (std::size_t k = 0; k < a.x.size(); ++k) {
    for (int d = 0; d < D; ++d) {
      diff += a.x[k][d] != b.x[k][d];
      diff += a.v[k][d] != b.v[k][d];
    }
    diff += a.rho[k] != b.rho[k];
    diff += a.kind[k] != b.kind[k];
  }
  return diff;
}

template <int D>
void check_thread_independence(const sph::Settings<D>& s, const Case<D>& c, int steps,
                               const std::string& treatment = "dynamic", const sph::TreatmentOptions& options = {}) {
  double t1 = 0, t2 = 0;
  const auto one = run<D>(s, c, 1, steps, &t1, treatment, options);
  const auto two = run<D>(s, c, 2, steps, &t2, treatment, options);
  CHECK(t1 == t2);  // adaptive dt from identical states is identical
  CHECK(differences<D>(one, two) == 0);
  // The run did something: the fluid moved off the lattice and its density changed.
  const auto start = run<D>(s, c, 1, 0, nullptr, treatment, options);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < one.x.size(); ++k)
    if (one.kind[k] == sph::Kind::fluid && one.x[k] != start.x[k]) ++moved;
  CHECK(moved > 0);
  CHECK(differences<D>(one, start) > 0);
}

}  // namespace

TEST_CASE("simulation: total fluid mass is exactly conserved over 50 steps, walls stay put", "[simulation]") {
  const auto s = base_settings<2>();
  auto sim = make_tank<2>(s, small_2d());
  const auto before = by_id<2>(sim->particles());
  const std::size_t n = sim->particles().size();
  const std::size_t n_fluid = sim->particles().count(sph::Kind::fluid);
  REQUIRE(n_fluid == 200);  // 20 x 10 lattice points of water
  auto fluid_mass = [](const State<2>& st) {
    Real m = 0;  // summed in id order, so the sum is the same expression before and after
    for (std::size_t k = 0; k < st.m.size(); ++k)
      if (st.kind[k] == sph::Kind::fluid) m += st.m[k];
    return m;
  };
  const Real m0 = fluid_mass(before);
  for (int k = 0; k < 50; ++k) sim->step();
  CHECK(sim->step_count() == 50);
  CHECK(sim->time() > 0);
  CHECK_FALSE(sim->failure().has_value());
  REQUIRE(sim->particles().size() == n);
  CHECK(sim->particles().count(sph::Kind::fluid) == n_fluid);
  const auto after = by_id<2>(sim->particles());
  CHECK(fluid_mass(after) == m0);  // masses never change: exact
  std::size_t changed_mass = 0, moved_wall = 0;
  for (std::size_t k = 0; k < n; ++k) {
    changed_mass += after.m[k] != before.m[k];
    if (after.kind[k] != sph::Kind::fluid) moved_wall += after.x[k] != before.x[k];
  }
  CHECK(changed_mass == 0);
  CHECK(moved_wall == 0);  // fixed walls: dynamic particles are never moved
  // A hydrostatic start in a closed tank stays calm: no fluid particle has left the tank.
  for (std::size_t k = 0; k < n; ++k)
    if (after.kind[k] == sph::Kind::fluid) {
      INFO("fluid id " << k << " at (" << after.x[k].x() << ", " << after.x[k].y() << ")");
      REQUIRE(after.x[k].x() > 0);
      REQUIRE(after.x[k].x() < Real(0.3));
      REQUIRE(after.x[k].y() > 0);
    }
}

TEST_CASE("simulation: 1 and 2 threads give bit-identical results in 2D", "[simulation]") {
  ThreadCountGuard guard;
  check_thread_independence<2>(base_settings<2>(), small_2d(), 50);
}

TEST_CASE("simulation: 1 and 2 threads give bit-identical results in 2D with KGC, diffusion, Shepard", "[simulation]") {
  ThreadCountGuard guard;
  auto s = base_settings<2>();
  s.kernel = sph::KernelType::wendland_c2;
  s.kernel_gradient_correction = true;
  s.diffusion = sph::DensityDiffusion::fourtakas;
  s.shepard_interval = 10;
  s.eos.type = sph::EosType::tait;
  check_thread_independence<2>(s, small_2d(), 50);
}

TEST_CASE("simulation: 1 and 2 threads give bit-identical results in 3D", "[simulation]") {
  ThreadCountGuard guard;
  check_thread_independence<3>(base_settings<3>(), tiny_3d(), 50);
}

namespace {

// Velocity Verlet with the Wendland kernel and Fourtakas' density diffusion (the dam break's).
sph::Settings<2> verlet_settings_2d() {
  auto s = base_settings<2>();
  s.time_scheme = "velocity_verlet";
  s.kernel = sph::KernelType::wendland_c2;
  s.diffusion = sph::DensityDiffusion::fourtakas;
  return s;
}

}  // namespace

TEST_CASE("simulation: velocity Verlet, 1 and 2 threads give bit-identical results in 2D and 3D", "[simulation]") {
  ThreadCountGuard guard;
  auto s = verlet_settings_2d();
  s.shepard_interval = 10;
  check_thread_independence<2>(s, small_2d(), 50);
  auto s3 = base_settings<3>();
  s3.time_scheme = "velocity_verlet";
  check_thread_independence<3>(s3, tiny_3d(), 50);
}

TEST_CASE("simulation: 1 and 2 threads give bit-identical results with every boundary treatment", "[simulation]") {
  // The treatments' own parallel loops (virtual particles, contact and repulsive forces, wall
  // densities) split their members and the fluid among the threads: each sum must still take
  // its terms in one order.
  ThreadCountGuard guard;
  const auto s = verlet_settings_2d();
  sph::TreatmentOptions contact;
  contact.words["wall_contact"] = "on";
  for (const std::string treatment : {"dynamic", "generalized_wall", "coupled_dynamic", "repulsive_lj", "ghost_mirror"}) {
    INFO(treatment);
    check_thread_independence<2>(s, small_2d(), 40, treatment);
  }
  for (const std::string treatment : {"dynamic", "generalized_wall"}) {
    INFO(treatment << " with wall_contact = on");
    check_thread_independence<2>(s, small_2d(), 40, treatment, contact);
  }
}

TEST_CASE("simulation: velocity Verlet evaluates the rates once per step, the predictor-corrector twice",
          "[simulation]") {
  // What the scheme is for: the fluid's sums run once per step (the phase counter of
  // fluid_sums counts its calls), from the rates the previous step left.
  for (const std::string scheme : {"predictor_corrector", "velocity_verlet"}) {
    auto s = base_settings<2>();
    s.time_scheme = scheme;
    auto sim = make_tank<2>(s, small_2d());
    sim->reset_phase_times();
    for (int k = 0; k < 10; ++k) sim->step();
    const long long evaluations = sim->phase_times().calls(sph::Phase::fluid_sums);
    CHECK(evaluations == (scheme == "velocity_verlet" ? 10 : 20));
  }
}

TEST_CASE("simulation: velocity Verlet moves a particle in free fall on the exact parabola", "[simulation]") {
  // One fluid particle alone under gravity: x^{n+1} = x^n + dt v^n + dt^2/2 g and v^{n+1} =
  // v^n + dt g are exact for a constant acceleration, so after 200 steps it is at y0 - g t^2 / 2
  // to round-off (a first-order scheme would be g t dt / 2 = 9.8e-6 m off here).
  auto s = base_settings<2>();
  s.time_scheme = "velocity_verlet";
  s.adaptive_dt = false;
  s.dt = 1e-4;
  Simulation<2> sim(s);
  sim.particles().add(Vec<2>(0.5, 1.0), Vec<2>(0.1, 0), 1000, Real(0.1), sph::Kind::fluid, -1, Vec<2>::Zero());
  sim.initialize();
  for (int k = 0; k < 200; ++k) sim.step();
  const double t = sim.time();
  const auto& P = sim.particles();
  CHECK(std::abs(double(P.x[0].y()) - (1.0 - 9.81 * t * t / 2)) < 1e-12);
  CHECK(std::abs(double(P.x[0].x()) - (0.5 + 0.1 * t)) < 1e-12);
  CHECK(std::abs(double(P.v[0].y()) + 9.81 * t) < 1e-12);
}

TEST_CASE("simulation: a fluid particle outside the domain is reported by failure()", "[simulation]") {
  auto s = base_settings<2>();
  const Real limit = Real(0.05);  // below the water surface at 0.1
  s.domain_hi = Vec<2>(Real(1), limit);
  auto sim = make_tank<2>(s, small_2d());
  CHECK_FALSE(sim->failure().has_value());  // checked after a step only
  sim->step();
  REQUIRE(sim->failure().has_value());
  const std::string& msg = *sim->failure();
  INFO(msg);
  CHECK(msg.find("left the domain") != std::string::npos);
  const std::string tag = "fluid particle id ";
  const auto at = msg.find(tag);
  REQUIRE(at != std::string::npos);
  // The id named is a fluid particle that really is above the limit.
  const unsigned long id = std::stoul(msg.substr(at + tag.size()));
  const auto st = by_id<2>(sim->particles());
  REQUIRE(id < st.x.size());
  CHECK(st.kind[id] == sph::Kind::fluid);
  CHECK(st.x[id].y() > limit);
  // The same case inside a generous domain reports nothing.
  auto ok = base_settings<2>();
  ok.domain_lo = Vec<2>(Real(-0.1), Real(-0.1));
  ok.domain_hi = Vec<2>(Real(0.4), Real(0.3));
  auto fine = make_tank<2>(ok, small_2d());
  fine->step();
  CHECK_FALSE(fine->failure().has_value());
}

TEST_CASE("simulation: a non-finite state is reported by failure(), naming a particle that has it", "[simulation]") {
  auto s = base_settings<2>();
  s.domain_lo = Vec<2>(Real(-0.1), Real(-0.1));
  s.domain_hi = Vec<2>(Real(0.4), Real(0.3));
  auto sim = make_tank<2>(s, small_2d());
  // An infinite density in one fluid particle: its pressure is infinite, p / rho^2 NaN, and the
  // step's rates carry the NaN into it and its neighbours.
  auto& P = sim->particles();
  std::size_t f = 0;
  while (P.kind[f] != sph::Kind::fluid) ++f;
  P.rho[f] = std::numeric_limits<Real>::infinity();
  sim->step();
  REQUIRE(sim->failure().has_value());
  const std::string& msg = *sim->failure();
  INFO(msg);
  CHECK(msg.find("non-finite state") != std::string::npos);
  const std::string tag = " particle id ";
  const auto at = msg.find(tag);
  REQUIRE(at != std::string::npos);
  const unsigned long id = std::stoul(msg.substr(at + tag.size()));
  const auto& Q = sim->particles();
  std::size_t i = 0;
  while (i < Q.size() && Q.id[i] != id) ++i;
  REQUIRE(i < Q.size());
  CHECK_FALSE((Q.x[i].allFinite() && Q.v[i].allFinite() && std::isfinite(Q.rho[i]) && std::isfinite(Q.p[i])));
  // It is the first such particle in the current order.
  for (std::size_t k = 0; k < i; ++k)
    CHECK((Q.x[k].allFinite() && Q.v[k].allFinite() && std::isfinite(Q.rho[k]) && std::isfinite(Q.p[k])));
}

TEST_CASE("simulation: a wall pushes a fluid particle in tension away unless wall_tension is on", "[simulation]") {
  // One fluid particle dx/2 above the floor, alone, with p = c0^2 (990 - 1000) = -4000 Pa and no
  // gravity: every treatment keeps its wall pressure >= 0, so with wall_tension off the pair terms
  // of the floor push it up (or not at all); with it on, its own tension pulls it into the floor.
  // ghost_mirror keeps the tension out of its pairs either way (its image would pull the particle
  // through the wall: BoundaryTreatment::fluid_tension_enters).
  for (const std::string treatment : {"dynamic", "coupled_dynamic", "generalized_wall", "ghost_mirror"}) {
    CAPTURE(treatment);
    for (const bool tension : {false, true}) {
      CAPTURE(tension);
      auto s = base_settings<2>();
      s.gravity = Vec<2>::Zero();
      s.kernel_gradient_correction = false;  // a lone particle has no full neighbourhood to correct
      s.wall_tension = tension;
      Simulation<2> sim(s);
      const Real layers = std::ceil(2 * s.h() / s.dx);
      const auto tank = sph::box_tank<2>(Vec<2>::Zero(), Vec<2>(Real(0.3), Real(0.2)), layers * s.dx);
      sim.add_boundary("tank", sph::make_boundary_treatment<2>(treatment), tank);
      REQUIRE(sph::fill_box<2>(sim.particles(), s, Vec<2>(Real(0.15), 0), Vec<2>(Real(0.16), Real(0.01)), {&tank}) == 1);
      auto& P = sim.particles();
      for (std::size_t i = 0; i < P.size(); ++i)
        if (P.kind[i] == sph::Kind::fluid) P.rho[i] = 990;
      sim.initialize();
      sim.step();
      const auto& Q = sim.particles();
      const auto& a = sim.acceleration();
      Real ay = 0;
      for (std::size_t i = 0; i < Q.size(); ++i)
        if (Q.kind[i] == sph::Kind::fluid) ay = a[i].y();
      INFO("vertical acceleration " << ay << " m/s^2");
      if (tension && treatment != "ghost_mirror") CHECK(ay < -1);  // drawn into the floor: -p/rho^2 terms of order 4000/(1000 dx)
      else CHECK(ay >= 0);
    }
  }
}

TEST_CASE("simulation: a particle shot through a thin plate between two samples is counted as entered",
          "[simulation][crossings]") {
  // A plate 1 cm thick with no force on the fluid (repulsive_lj of strength 0): a particle at
  // 20 m/s is inside it for 5 of 50 steps of 0.1 ms. A count taken only at the two ends (as
  // walls.csv once was) sees nothing; the per-step flags see it once.
  auto s = base_settings<2>();
  s.gravity = Vec<2>::Zero();
  s.kernel_gradient_correction = false;
  s.adaptive_dt = false;
  s.dt = 1e-4;
  Simulation<2> sim(s);
  const sph::Polygon plate{{Real(0.10), Real(-0.1)}, {Real(0.11), Real(-0.1)}, {Real(0.11), Real(0.1)}, {Real(0.10), Real(0.1)}};
  sph::TreatmentOptions none;
  none.numbers["lj_strength"] = 0;
  sim.add_boundary("plate", sph::make_boundary_treatment<2>("repulsive_lj", none), sph::polygon_solid(plate));
  sim.particles().add(Vec<2>(Real(0.05), 0), Vec<2>(Real(20), 0), s.eos.rho0, s.eos.rho0 * s.particle_volume(),
                      sph::Kind::fluid);
  sim.initialize();
  CHECK(sim.fluid_inside_walls() == 0);
  for (int k = 0; k < 50; ++k) sim.step();
  REQUIRE_FALSE(sim.failure().has_value());
  const auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == sph::Kind::fluid) REQUIRE(P.x[i].x() > Real(0.14));  // through and out
  CHECK(sim.fluid_inside_walls() == 0);
  CHECK(sim.entered() == 1);
  CHECK(sim.entered(0) == 1);
  CHECK(sim.ever_entered() == 1);
  sim.reset_entered();
  CHECK(sim.entered() == 0);
  CHECK(sim.ever_entered() == 1);
  // The flags survive a checkpoint round trip.
  Simulation<2> other(s);
  other.add_boundary("plate", sph::make_boundary_treatment<2>("repulsive_lj", none), sph::polygon_solid(plate));
  other.set_crossing_flags(sim.crossing_flags());
  CHECK(other.ever_entered() == 1);
  CHECK(other.entered() == 0);
}

TEST_CASE("simulation: a library user restarts from write_simulation_checkpoint bit for bit", "[simulation][io]") {
  // No case runner: a Simulation written after 20 steps and read into a fresh one built the same
  // way continues exactly as the uninterrupted run (io/simulation_checkpoint.hpp). With velocity
  // Verlet the checkpoint also carries the last rates (Simulation::carries_rates).
  auto s = base_settings<2>();
  s.time_scheme = GENERATE(as<std::string>{}, "predictor_corrector", "velocity_verlet");
  INFO("time scheme " << s.time_scheme);
  const auto file = std::filesystem::temp_directory_path() / "sph_test_simulation_checkpoint.h5";
  auto straight = make_tank<2>(s, small_2d());
  for (int k = 0; k < 20; ++k) straight->step();
  sph::io::write_simulation_checkpoint<2>(file, *straight);
  for (int k = 0; k < 20; ++k) straight->step();

  auto resumed = std::make_unique<Simulation<2>>(s);
  const Real layers = std::ceil(2 * s.h() / s.dx);
  resumed->add_boundary("tank", sph::make_boundary_treatment<2>("dynamic"),
                        sph::box_tank<2>(Vec<2>::Zero(), small_2d().tank_hi, layers * s.dx));
  const auto meta = sph::io::read_simulation_checkpoint<2>(file, *resumed);
  resumed->initialize(true);
  CHECK(meta.step == 20);
  for (int k = 0; k < 20; ++k) resumed->step();
  std::filesystem::remove(file);
  CHECK(resumed->time() == straight->time());
  const auto a = by_id<2>(straight->particles()), b = by_id<2>(resumed->particles());
  REQUIRE(a.x.size() == b.x.size());
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    CHECK(a.x[i] == b.x[i]);
    CHECK(a.v[i] == b.v[i]);
    CHECK(a.rho[i] == b.rho[i]);
  }
}

TEST_CASE("simulation: phase times account for the steps' wall time without a gap or an overlap", "[simulation]") {
  // The phases are consecutive, so their sum can neither exceed the wall time of the steps (an
  // overlap would count a stretch twice) nor fall far below it (a gap would leave a phase untimed).
  // Not a speed test: only the bookkeeping is checked.
  const auto s = base_settings<2>();
  auto sim = make_tank<2>(s, small_2d());
  sim->reset_phase_times();
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 20; ++k) sim->step();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& times = sim->phase_times();
  for (double v : times.seconds) CHECK(v >= 0);
  CHECK(times[sph::Phase::fluid_sums] > 0);
  CHECK(times[sph::Phase::neighbours] > 0);
  CHECK(times.total() <= wall);
  // What is left between the timers (the work arrays' resize, loop overhead) is a few percent of
  // a step on this 2-core machine; half the wall time leaves room for a busy machine.
  CHECK(times.total() >= 0.5 * wall);
  sim->reset_phase_times();
  CHECK(sim->phase_times().total() == 0);
}

namespace {

// A 0.1 m column in a 0.3 m tank: it collapses, so the particles move and the list with a skin is
// rebuilt now and then.
Case<2> collapsing_2d() { return {Vec<2>(Real(0.3), Real(0.2)), Vec<2>(Real(0.1), Real(0.1))}; }

}  // namespace

TEST_CASE("simulation: a neighbour list with a skin holds every pair in the support while it is used",
          "[simulation][neighbours]") {
  auto s = base_settings<2>();
  s.neighbour_skin = Real(0.1);
  auto sim = make_tank<2>(s, collapsing_2d());
  const Real support = sim->kernel().support_radius();
  std::size_t checked_steps = 0, missing = 0;
  for (int k = 0; k < 300; ++k) {
    // The list and positions now; the next step uses this list if it does not build a new one.
    const auto& P = sim->particles();
    const std::size_t n = P.size();
    std::vector<std::vector<std::uint32_t>> list(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto nb = sim->neighbours().neighbours(i);
      list[i].assign(nb.begin(), nb.end());
      std::sort(list[i].begin(), list[i].end());
    }
    const std::vector<Vec<2>> x = P.x, v = P.v;
    std::vector<sph::Kind> kind = P.kind;
    const long long builds = sim->neighbour_builds();
    sim->step();
    REQUIRE_FALSE(sim->failure().has_value());
    if (sim->neighbour_builds() != builds) continue;
    ++checked_steps;
    // Both stages' positions: x^n, and the fluid's midpoint x^n + dt/2 v^n.
    const Real half = Real(0.5 * sim->last_dt());
    for (int stage = 0; stage < 2; ++stage)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
          // A wall particle lists its fluid neighbours alone (BoundaryTreatment::lists_every_neighbour).
          if (i == j || (kind[i] != sph::Kind::fluid && kind[j] != sph::Kind::fluid)) continue;
          auto at = [&](std::size_t q) { return kind[q] == sph::Kind::fluid && stage == 1 ? Vec<2>(x[q] + half * v[q]) : x[q]; };
          if ((at(i) - at(j)).norm() >= support) continue;
          missing += !std::binary_search(list[i].begin(), list[i].end(), static_cast<std::uint32_t>(j));
        }
  }
  // The column fell for 300 steps: the list was kept over most of them and rebuilt at some
  // (9 builds in this set-up; at least 4, so the test checks lists built from moving particles).
  INFO(checked_steps << " steps on a kept list, " << sim->neighbour_builds() << " builds");
  CHECK(checked_steps > 150);
  CHECK(sim->neighbour_builds() > 3);
  CHECK(missing == 0);
}

TEST_CASE("simulation: velocity Verlet's neighbour list holds every pair where its rates are evaluated",
          "[simulation][neighbours]") {
  // The one evaluation of a step is at x^{n+1}, and positions are not corrected after it: the
  // list a step leaves is the one its evaluation used, and must hold every pair of the positions
  // it leaves.
  auto s = base_settings<2>();
  s.neighbour_skin = Real(0.1);
  s.time_scheme = "velocity_verlet";
  auto sim = make_tank<2>(s, collapsing_2d());
  const Real support = sim->kernel().support_radius();
  std::size_t missing = 0, kept = 0;
  for (int k = 0; k < 300; ++k) {
    const long long builds = sim->neighbour_builds();
    sim->step();
    REQUIRE_FALSE(sim->failure().has_value());
    kept += sim->neighbour_builds() == builds;
    const auto& P = sim->particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto nb = sim->neighbours().neighbours(i);
      std::vector<std::uint32_t> list(nb.begin(), nb.end());
      std::sort(list.begin(), list.end());
      for (std::size_t j = 0; j < P.size(); ++j)
        if (i != j && (P.kind[i] == sph::Kind::fluid || P.kind[j] == sph::Kind::fluid) &&
            (P.x[i] - P.x[j]).norm() < support)
          missing += !std::binary_search(list.begin(), list.end(), static_cast<std::uint32_t>(j));
    }
  }
  INFO(kept << " steps on a kept list, " << sim->neighbour_builds() << " builds");
  CHECK(kept > 150);
  CHECK(sim->neighbour_builds() > 3);
  CHECK(missing == 0);
}

TEST_CASE("simulation: a skin changes the result only at round-off", "[simulation][neighbours]") {
  // The sums skip the skin's pairs (the kernel is zero there). What differs: the order of the
  // terms (the list is permuted at other steps), and at the midpoint stage the pairs that came
  // within 2h during the half step, which a list rebuilt every step from x^n misses (at the
  // support's edge, where W is nearly zero). Over 300 steps of a collapsing column this stays far
  // below dx.
  auto s = base_settings<2>();
  s.neighbour_skin = 0;
  const auto plain = run<2>(s, collapsing_2d(), 1, 300);
  s.neighbour_skin = Real(0.1);
  const auto skin = run<2>(s, collapsing_2d(), 1, 300);
  Real worst = 0;
  for (std::size_t k = 0; k < plain.x.size(); ++k) worst = std::max(worst, (plain.x[k] - skin.x[k]).norm());
  INFO("largest position difference " << worst << " m");
  CHECK(worst < Real(1e-9));
  // And it moved: the comparison is of a flow, not of particles at rest.
  const auto start = run<2>(s, collapsing_2d(), 1, 0);
  Real moved = 0;
  for (std::size_t k = 0; k < plain.x.size(); ++k) moved = std::max(moved, (plain.x[k] - start.x[k]).norm());
  CHECK(moved > Real(0.005));
}

TEST_CASE("simulation: settle damps the fluid and starts the clock again at zero", "[simulation]") {
  // A column collapsing in the small tank: settled with its velocities damped at 200 1/s for
  // 0.05 s it moves far less than left alone, and the run then starts at t = 0, step 0.
  auto s = base_settings<2>();
  auto free = make_tank<2>(s, collapsing_2d());
  while (free->time() < 0.05) free->step();
  auto settled = make_tank<2>(s, collapsing_2d());
  const long long steps = sph::settle<2>(*settled, 0.05, 200.0);
  CHECK(steps > 10);
  CHECK(settled->time() == 0);
  CHECK(settled->step_count() == 0);
  auto ke = [](const Simulation<2>& sim) {
    double e = 0;
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == sph::Kind::fluid) e += 0.5 * double(P.m[i]) * double(P.v[i].squaredNorm());
    return e;
  };
  INFO("kinetic energy after 0.05 s: " << ke(*free) << " J/m free, " << ke(*settled) << " J/m settled");
  CHECK(ke(*settled) < 0.1 * ke(*free));
  settled->step();  // and it runs on from there
  CHECK_FALSE(settled->failure().has_value());
  CHECK(settled->time() > 0);
}

TEST_CASE("simulation: the first build puts the laid particles in cell order, however little they are out of it",
          "[simulation][neighbours]") {
  // A kept list's builds reorder only once 1/32 of the particles are out of cell order. A case's
  // lay order (the water entry's: walls and body first, then the fluid row by row) may stay under
  // that for the whole run, and then every wall particle sits in the first thread's range. The
  // first build reorders anyway.
  auto s = base_settings<2>();
  s.neighbour_skin = Real(0.1);  // a kept list: the 1/32 rule applies
  const auto c = small_2d();
  const Real radius = make_tank<2>(s, c)->neighbours().radius();
  Simulation<2> sim(s);
  const Real layers = std::ceil(2 * s.h() / s.dx);
  const auto tank = sph::box_tank<2>(Vec<2>::Zero(), c.tank_hi, layers * s.dx);
  sim.add_boundary("tank", sph::make_boundary_treatment<2>("dynamic", {}), tank);
  sph::fill_box<2>(sim.particles(), s, Vec<2>::Zero(), c.water_hi, {&tank});
  sph::set_hydrostatic<2>(sim.particles(), s, c.water_hi[1]);
  auto& P = sim.particles();
  const std::size_t n = P.size();
  const std::vector<Vec<2>> laid = P.x;  // by id: ids are the lay order
  // Laid in cell order but for one wall particle and one fluid particle swapped.
  sph::NeighbourGrid<2> grid;
  std::vector<std::uint32_t> order = grid.cell_order(P.x, radius);
  std::size_t wall = n, fluid = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (P.kind[order[k]] == sph::Kind::fluid) fluid = std::min(fluid, k);
    else wall = std::min(wall, k);
  }
  REQUIRE(wall < n);
  REQUIRE(fluid < n);
  std::swap(order[wall], order[fluid + (n - fluid) / 2]);  // a wall particle among the fluid's
  sph::PermuteScratch<2> scratch;
  P.permute(order, scratch);
  sph::NeighbourGrid<2> before;
  before.bin(P.x, radius);
  INFO(n << " particles, " << before.out_of_cell_order() << " out of cell order before the first build");
  REQUIRE(before.out_of_cell_order() > 0);        // not in cell order ...
  REQUIRE(before.out_of_cell_order() * 32 <= n);  // ... but too close to it for the 1/32 rule
  sim.initialize();
  sph::NeighbourGrid<2> after;
  after.bin(P.x, radius);
  CHECK(after.out_of_cell_order() == 0);
  // The same particles, permuted: the particle with id k is where it was laid.
  std::size_t moved = 0;
  for (std::size_t i = 0; i < n; ++i) moved += P.x[i] != laid[P.id[i]];
  CHECK(moved == 0);
}
