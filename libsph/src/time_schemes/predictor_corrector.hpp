#pragma once
/// The two-stage predictor-corrector (paper, section 2): the rates at t^n, a half step to the
/// midpoint, the rates there, the full step from t^n with them. Drivers: advance() with final =
/// false once the particles are at t^n + dt/2 (the loads of the stage at t^n), with final = true
/// once they are at t^n + dt (the loads of the midpoint); corrected() is not called (no
/// evaluation follows the last advance).
#include <sph/time_scheme.hpp>
#include <sph/real.hpp>

namespace sph {

template <int D>
class PredictorCorrector final : public TimeIntegrator<D> {
 public:
  std::string_view name() const override { return "predictor_corrector"; }
  void step(Simulation<D>& sim) override;
  /// The second evaluation is at the midpoint, half a step past the list's test.
  double list_lookahead() const override { return 0.5; }
  int evaluations_per_step() const override { return 2; }
  bool carries_rates() const override { return false; }

 private:
  std::vector<Vec<D>> x0_, v0_;  // the step's start, kept through its stages
  std::vector<Real> rho0_;
};

}  // namespace sph
