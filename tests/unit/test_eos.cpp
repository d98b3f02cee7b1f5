// Equations of state: inverse, slope at rho0, local sound speed, Morris's estimate, names.
#include <catch2/catch.hpp>

#include <sph/eos.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <type_traits>

namespace {

using sph::EosType;
using sph::EquationOfState;
using sph::Real;

constexpr bool real_is_float = std::is_same_v<Real, float>;
// Round trip density(pressure(rho)): a few rounding errors of Real (pow in Tait loses a few ulps).
constexpr double round_trip_tol = real_is_float ? 1e-5 : 1e-12;

EquationOfState make(EosType type, Real rho0, Real c0) {
  EquationOfState e;
  e.type = type;
  e.rho0 = rho0;
  e.c0 = c0;
  return e;
}

}  // namespace

TEST_CASE("eos: density(pressure(rho)) returns rho for linear and Tait", "[eos]") {
  for (const auto type : {EosType::linear, EosType::tait}) {
    for (const Real c0 : {Real(10), Real(20), Real(40), Real(120)}) {
      const auto e = make(type, Real(1000), c0);
      INFO(sph::eos_name(type) << " c0 = " << c0);
      for (int s = 0; s <= 200; ++s) {
        const Real rho = Real(900) + Real(s);  // 900 .. 1100: expansion and compression
        const Real back = e.density(e.pressure(rho));
        INFO("rho = " << rho << " back = " << back);
        REQUIRE(std::abs(double(back) - double(rho)) <= round_trip_tol * double(rho));
      }
      // The other way round: pressure(density(p)) = p, relative to the pressure scale c0^2 rho0.
      const double scale = double(c0) * c0 * 1000;
      for (const double frac : {-0.05, -0.001, 0.0, 0.002, 0.1, 0.5}) {
        const Real p = Real(frac * scale);
        REQUIRE(std::abs(double(e.pressure(e.density(p))) - double(p)) <= round_trip_tol * 10 * scale);
      }
      CHECK(e.pressure(Real(1000)) == 0);  // gauge pressure vanishes at rho0 (both forms exactly)
      CHECK(e.density(0) == Real(1000));
    }
  }
}

TEST_CASE("eos: dp/drho at rho0 equals c0^2 for linear and Tait", "[eos]") {
  for (const auto type : {EosType::linear, EosType::tait}) {
    for (const Real c0 : {Real(20), Real(40)}) {
      const auto e = make(type, Real(1000), c0);
      INFO(sph::eos_name(type) << " c0 = " << c0);
      // Central difference with step de: truncation p''' de^2 / 6 ~ 5e-6 (de/rho0)^2 rho0^2 relative
      // for Tait; rounding eps c0^2 rho0 / de. de = 1e-2 (double) and 1 (float) keep both < 1e-7
      // and < 1e-5 respectively.
      const Real de = real_is_float ? Real(1) : Real(1e-2);
      const double slope = (double(e.pressure(1000 + de)) - double(e.pressure(1000 - de))) / (2 * double(de));
      const double c2 = double(c0) * double(c0);
      CHECK(std::abs(slope - c2) <= (real_is_float ? 1e-4 : 1e-7) * c2);
      CHECK(e.sound_speed(1000) == Approx(c0).epsilon(1e-12));  // c(rho0) = c0 exactly up to pow rounding
      // Local sound speed: c(rho)^2 = dp/drho at rho != rho0 as well (Tait stiffens under compression).
      for (const Real rho : {Real(980), Real(1030)}) {
        const double s = (double(e.pressure(rho + de)) - double(e.pressure(rho - de))) / (2 * double(de));
        const double c = e.sound_speed(rho);
        CHECK(std::abs(s - c * c) <= (real_is_float ? 1e-4 : 1e-7) * c * c);  // same FD error budget
      }
    }
  }
  // Tait is stiffer than linear under compression, softer under expansion.
  const auto lin = make(EosType::linear, 1000, 30), tait = make(EosType::tait, 1000, 30);
  CHECK(tait.pressure(1050) > lin.pressure(1050));
  CHECK(tait.pressure(950) > lin.pressure(950));
  CHECK(tait.pressure(950) < 0);
}

TEST_CASE("eos: sound_speed_morris takes the largest of its three terms", "[eos]") {
  const Real delta = Real(0.01);
  // Velocity term V^2 / delta dominates.
  {
    const Real V = 2, nu = Real(1e-6), F = Real(9.81), L = Real(0.01);
    const Real expect = std::sqrt(V * V / delta);
    CHECK(V * V / delta > F * L / delta);
    CHECK(sph::sound_speed_morris(V, nu, F, L) == Approx(expect).epsilon(1e-6));  // rounding of sqrt
  }
  // Viscous term nu V / (delta L) dominates (very viscous, small length).
  {
    const Real V = Real(0.1), nu = Real(1), F = Real(1), L = Real(0.01);
    const Real expect = std::sqrt(nu * V / (delta * L));
    CHECK(nu * V / (delta * L) > V * V / delta);
    CHECK(sph::sound_speed_morris(V, nu, F, L) == Approx(expect).epsilon(1e-6));  // rounding of sqrt
  }
  // Body force term F L / delta dominates (a still tank under gravity).
  {
    const Real V = Real(0.1), nu = Real(1e-6), F = Real(9.81), L = Real(0.6);
    const Real expect = std::sqrt(F * L / delta);
    CHECK(sph::sound_speed_morris(V, nu, F, L) == Approx(expect).epsilon(1e-6));  // rounding of sqrt
    // Default delta is 0.01; a larger delta lowers the estimate as 1/sqrt(delta).
    CHECK(sph::sound_speed_morris(V, nu, F, L, Real(0.04)) == Approx(expect / 2).epsilon(1e-6));
  }
}

TEST_CASE("eos: eos_name and parse_eos round trip, unknown names throw", "[eos]") {
  for (const auto t : {EosType::linear, EosType::tait}) CHECK(sph::parse_eos(sph::eos_name(t)) == t);
  CHECK(sph::eos_name(EosType::linear) == "linear");
  CHECK(sph::eos_name(EosType::tait) == "tait");
  CHECK_THROWS_AS(sph::parse_eos("bogus"), std::invalid_argument);
}
