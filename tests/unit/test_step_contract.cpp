// The step's contract with the code around it: a body driver must say how it corrects its
// bodies, and particles changed between steps (their number, or their state) are stepped as they
// are now, with every time scheme, not with rates carried over from before the change.
#include <catch2/catch.hpp>

#include <sph/geometry.hpp>
#include <sph/simulation.hpp>
#include <sph/time_scheme.hpp>

#include <omp.h>

#include <string>
#include <type_traits>
#include <vector>

namespace {

using sph::Real;
using sph::Vec;

// A driver that moves its bodies in advance() and says nothing of corrected(): with velocity
// Verlet its bodies' velocities would stay first order in dt without a word, so it must not
// compile as a driver.
struct AdvanceOnly : sph::BodyDriver<2> {
  void advance(sph::Simulation<2>&, double, double, bool) override {}
};

sph::Settings<2> free_settings(const std::string& scheme) {
  sph::Settings<2> s;
  s.dx = Real(0.01);
  s.eos.c0 = 20;
  s.gravity.setZero();
  s.time_scheme = scheme;
  return s;
}

/// Two fluid particles closer than dx, approaching each other: their density rates and the
/// artificial viscosity between them depend on their velocities.
void lay_pair(sph::ParticleSet<2>& P, const sph::Settings<2>& s, Real speed) {
  const Real m = s.eos.rho0 * s.dx * s.dx;
  P.add(Vec<2>(0, 0), Vec<2>(speed, 0), s.eos.rho0, m, sph::Kind::fluid);
  P.add(Vec<2>(Real(0.8) * s.dx, 0), Vec<2>(-speed, 0), s.eos.rho0, m, sph::Kind::fluid);
}

struct Snapshot {
  std::vector<Vec<2>> x, v;
  std::vector<Real> rho;
};

Snapshot by_id(const sph::ParticleSet<2>& P) {
  Snapshot s{std::vector<Vec<2>>(P.size()), std::vector<Vec<2>>(P.size()), std::vector<Real>(P.size())};
  for (std::size_t i = 0; i < P.size(); ++i) {
    s.x[P.id[i]] = P.x[i];
    s.v[P.id[i]] = P.v[i];
    s.rho[P.id[i]] = P.rho[i];
  }
  return s;
}

}  // namespace

TEST_CASE("step contract: a body driver must implement corrected()", "[step][driver]") {
  STATIC_REQUIRE(std::is_abstract_v<AdvanceOnly>);
}

TEST_CASE("step contract: a state edited between steps is stepped as the state it now is", "[step][edit]") {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto scheme = GENERATE(from_range(sph::time_scheme_names()));
  INFO("time scheme " << scheme);
  const auto s = free_settings(scheme);
  sph::Simulation<2> edited(s);
  lay_pair(edited.particles(), s, Real(1));
  edited.initialize();
  for (int k = 0; k < 3; ++k) edited.step();
  // The edit (settle's kind): the velocities stopped.
  for (auto& v : edited.particles().v) v.setZero();
  const Snapshot before = by_id(edited.particles());

  // The same state laid afresh and initialized: what the next step must do with it.
  sph::Simulation<2> fresh(s);
  auto& F = fresh.particles();
  for (std::size_t id = 0; id < before.x.size(); ++id)
    F.add(before.x[id], before.v[id], before.rho[id], edited.particles().m[0], sph::Kind::fluid);
  fresh.initialize();

  edited.step();
  fresh.step();
  REQUIRE_FALSE(edited.failure());
  const Snapshot a = by_id(edited.particles()), b = by_id(fresh.particles());
  for (std::size_t id = 0; id < a.x.size(); ++id) {
    CAPTURE(id);
    // Two particles, the same pair: the same sums in the same order, so the same bits.
    CHECK(a.v[id] == b.v[id]);
    CHECK(a.x[id] == b.x[id]);
    CHECK(a.rho[id] == b.rho[id]);
  }
  CHECK(edited.last_dt() == fresh.last_dt());
  omp_set_num_threads(saved);
}

TEST_CASE("step contract: particles added between steps are stepped with rates of their own", "[step][resize]") {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto scheme = GENERATE(from_range(sph::time_scheme_names()));
  INFO("time scheme " << scheme);
  auto s = free_settings(scheme);
  s.gravity = Vec<2>(0, Real(-9.81));
  sph::Simulation<2> sim(s);
  lay_pair(sim.particles(), s, Real(0.5));
  sim.initialize();
  for (int k = 0; k < 3; ++k) sim.step();
  // A particle dropped far from the others, at rest: it has no neighbour, so its acceleration
  // over the next step is gravity's alone, whatever the scheme.
  auto& P = sim.particles();
  const Real m = P.m[0];
  P.add(Vec<2>(1, 1), Vec<2>::Zero(), s.eos.rho0, m, sph::Kind::fluid);
  const auto added = P.id.back();
  sim.step();
  REQUIRE_FALSE(sim.failure());
  REQUIRE(sim.acceleration().size() == P.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.id[i] != added) continue;
    const double dt = sim.last_dt();
    // v = g dt and y = 1 + g dt^2 / 2, exactly for a constant acceleration in both schemes (to
    // round-off).
    CHECK(P.v[i].x() == 0);
    CHECK(P.v[i].y() == Approx(-9.81 * dt).epsilon(1e-12));
    CHECK(P.x[i].y() == Approx(1 - 0.5 * 9.81 * dt * dt).epsilon(1e-12));
    CHECK(sim.acceleration()[i].y() == Approx(-9.81).epsilon(1e-12));
  }
  omp_set_num_threads(saved);
}
