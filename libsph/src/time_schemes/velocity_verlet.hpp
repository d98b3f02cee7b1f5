#pragma once
/// One evaluation of the rates per step: velocity Verlet for the positions, x^{n+1} = x^n + dt v^n
/// + dt^2/2 a^n, and the trapezoidal rule for velocity and density, v^{n+1} = v^n + dt/2 (a^n +
/// a^{n+1}); the rates at t^{n+1} are taken at x^{n+1} with v and rho predicted by the
/// Adams-Bashforth slope of the last two evaluations, f^n + dt/(2 dt') (f^n - f^{n-1}) (Euler's at
/// the first step). Second order; exact velocity Verlet where the rates depend on the positions
/// alone. The predictor's slope damps the acoustic mode that a rate evaluated at a predicted state
/// and carried into the next step otherwise amplifies (docs/time_schemes.md).
/// Drivers: advance() once per step, final = true, with the loads at t^n, once the fluid is at
/// t^{n+1}; corrected() after the rates at t^{n+1} were evaluated.
#include <sph/time_scheme.hpp>
#include <sph/real.hpp>

namespace sph {

template <int D>
class VelocityVerlet final : public TimeIntegrator<D> {
 public:
  std::string_view name() const override { return "velocity_verlet"; }
  void step(Simulation<D>& sim) override;
  /// The one evaluation is where the list is tested.
  double list_lookahead() const override { return 0; }
  bool carries_rates() const override { return true; }
  void reorder(const std::vector<std::uint32_t>& order, PermuteScratch<D>& scratch) override;
  void save(std::map<std::string, std::vector<double>>& arrays) const override;
  void restore(const std::map<std::string, std::vector<double>>& arrays, std::size_t particles) override;
  void forget() override { dt_prev_ = 0; }

 private:
  // v^n + dt/2 a^n and rho^n + dt/2 drho^n, while the rates at t^{n+1} are made.
  std::vector<Vec<D>> v_half_;
  std::vector<Real> rho_half_;
  // The rates of the evaluation before the last one and the step between the two, for the
  // predictor's slope (dt_prev_ = 0: none).
  std::vector<Vec<D>> accel_prev_;
  std::vector<Real> drho_prev_;
  double dt_prev_ = 0;
  struct alignas(64) ThreadMaxima {  // one cache line per thread: all write theirs at once
    Real v2 = 0, a2 = 0, d2 = 0;
  };
  // Each thread's fluid max |v|^2 and |a|^2 (for dt), and its particles' max |x - x_ref|^2 (for
  // the kept list's test).
  std::vector<ThreadMaxima> thread_maxima_;
};

}  // namespace sph
