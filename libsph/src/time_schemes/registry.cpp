// The time schemes by name: one line each.
#include "predictor_corrector.hpp"
#include "velocity_verlet.hpp"

#include <functional>
#include <stdexcept>

namespace sph {

namespace {

template <int D>
struct Registration {
  TimeSchemeInfo info;
  std::function<std::unique_ptr<TimeIntegrator<D>>()> make;
};

template <int D>
const std::vector<Registration<D>>& registry() {
  static const std::vector<Registration<D>> r = {
      {{"predictor_corrector", "two evaluations of the rates per step, at t and at the midpoint (the paper's)"},
       [] { return std::make_unique<PredictorCorrector<D>>(); }},
      {{"velocity_verlet",
        "one evaluation per step: positions by velocity Verlet, velocity and density by the trapezoidal rule, "
        "the evaluation's state predicted by Euler"},
       [] { return std::make_unique<VelocityVerlet<D>>(VelocityVerlet<D>::Predictor::euler); }},
      {{"velocity_verlet_ab2", "velocity_verlet with the evaluation's state predicted by the Adams-Bashforth slope"},
       [] { return std::make_unique<VelocityVerlet<D>>(VelocityVerlet<D>::Predictor::adams_bashforth); }},
  };
  return r;
}

}  // namespace

const std::vector<TimeSchemeInfo>& time_schemes() {
  static const std::vector<TimeSchemeInfo> all = [] {
    std::vector<TimeSchemeInfo> out;
    for (const auto& r : registry<2>()) out.push_back(r.info);
    return out;
  }();
  return all;
}

std::vector<std::string> time_scheme_names() {
  std::vector<std::string> names;
  for (const auto& s : time_schemes()) names.push_back(s.name);
  return names;
}

template <int D>
std::unique_ptr<TimeIntegrator<D>> make_time_scheme(const std::string& name) {
  for (const auto& r : registry<D>())
    if (r.info.name == name) return r.make();
  std::string known;
  for (const auto& n : time_scheme_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown time scheme '" + name + "' (known: " + known + ")");
}

template std::unique_ptr<TimeIntegrator<2>> make_time_scheme<2>(const std::string&);
template std::unique_ptr<TimeIntegrator<3>> make_time_scheme<3>(const std::string&);

}  // namespace sph
