#pragma once
/// One evaluation of the rates per step: velocity Verlet for the positions, x^{n+1} = x^n + dt v^n
/// + dt^2/2 a^n, and the trapezoidal rule for velocity and density, v^{n+1} = v^n + dt/2 (a^n +
/// a^{n+1}); the rates at t^{n+1} are taken at x^{n+1} with v and rho predicted, and carried into
/// the next step. Second order; exact velocity Verlet where the rates depend on the positions
/// alone. The predictor:
///  - euler (`velocity_verlet`): v* = v^n + dt a^n. The rate carried over is that of a predicted
///    state, which amplifies the acoustic mode a little more than the predictor-corrector does.
///  - adams_bashforth (`velocity_verlet_ab2`): v* = v^n + dt (a^n + dt/(2 dt') (a^n - a^{n-1}))
///    (Euler's at the first step). It damps that mode, but extrapolates a rate that jumps (an
///    impact, a wall's switch) by half the jump again (docs/time_schemes.md, the measurements).
/// Drivers: advance() once per step, final = true, with the loads at t^n, once the fluid is at
/// t^{n+1}; corrected() after the rates at t^{n+1} were evaluated.
#include <sph/time_scheme.hpp>
#include <sph/real.hpp>

namespace sph {

template <int D>
class VelocityVerlet final : public TimeIntegrator<D> {
 public:
  enum class Predictor { euler, adams_bashforth };
  explicit VelocityVerlet(Predictor predictor) : predictor_(predictor) {}
  std::string_view name() const override {
    return predictor_ == Predictor::euler ? "velocity_verlet" : "velocity_verlet_ab2";
  }
  void step(Simulation<D>& sim) override;
  /// The one evaluation is where the list is tested.
  double list_lookahead() const override { return 0; }
  int evaluations_per_step() const override { return 1; }
  bool carries_rates() const override { return true; }
  void reorder(const std::vector<std::uint32_t>& order, PermuteScratch<D>& scratch) override;
  void save(std::map<std::string, std::vector<double>>& arrays) const override;
  void restore(const std::map<std::string, std::vector<double>>& arrays, std::size_t particles) override;
  void forget() override { dt_prev_ = 0; }

 private:
  Predictor predictor_;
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
  ThreadMaxima global_{};  // over every rank, in a distributed run
};

}  // namespace sph
