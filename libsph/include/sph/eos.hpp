#pragma once
/// Equations of state of weakly compressible SPH.
///
/// The paper's eq (7), p = c^2 rho, is read as p = c0^2 (rho - rho0): the background pressure
/// c0^2 rho0 would hold a free surface together by tension (docs/design.md). Tait (gamma = 7) is
/// p = B ((rho/rho0)^gamma - 1) with B = c0^2 rho0 / gamma, which has the same slope at rho0.
#include <sph/real.hpp>

#include <cmath>
#include <string_view>

namespace sph {

enum class EosType { linear, tait };

struct EquationOfState {
  EosType type = EosType::linear;
  Real rho0 = 1000;   ///< reference density [kg/m^3]
  Real c0 = 40;       ///< numerical sound speed [m/s]
  Real gamma = 7;     ///< Tait exponent

  Real pressure(Real rho) const {
    if (type == EosType::linear) return c0 * c0 * (rho - rho0);
    const Real B = c0 * c0 * rho0 / gamma;
    return B * (std::pow(rho / rho0, gamma) - 1);
  }
  /// Inverse of pressure(): the density that gives pressure p.
  Real density(Real p) const {
    if (type == EosType::linear) return rho0 + p / (c0 * c0);
    const Real B = c0 * c0 * rho0 / gamma;
    return rho0 * std::pow(1 + p / B, 1 / gamma);
  }
  /// Local sound speed sqrt(dp/drho).
  Real sound_speed(Real rho) const {
    if (type == EosType::linear) return c0;
    return c0 * std::pow(rho / rho0, (gamma - 1) / 2);
  }
};

/// Morris et al. (1997) estimate of the sound speed, the paper's eq (9): the square of c must
/// exceed V^2/delta, nu V/(delta L) and F L/delta for a relative density variation delta.
inline Real sound_speed_morris(Real bulk_velocity, Real kinematic_viscosity, Real body_force,
                               Real length, Real delta = Real(0.01)) {
  using std::max;
  const Real c2 = max(max(bulk_velocity * bulk_velocity / delta,
                          kinematic_viscosity * bulk_velocity / (delta * length)),
                      body_force * length / delta);
  return std::sqrt(c2);
}

std::string_view eos_name(EosType t);
EosType parse_eos(std::string_view name);

}  // namespace sph
