#include <sph/boundary/dynamic_crespo2007.hpp>
#include <sph/boundary/registry.hpp>

#include <functional>
#include <stdexcept>
#include <utility>

namespace sph {

namespace {
template <int D>
using Factory = std::function<std::unique_ptr<BoundaryTreatment<D>>(const TreatmentOptions&)>;

template <int D>
const std::vector<std::pair<std::string, Factory<D>>>& registry() {
  static const std::vector<std::pair<std::string, Factory<D>>> r = {
      {"dynamic", [](const TreatmentOptions&) { return std::make_unique<DynamicBoundary<D>>(); }},
  };
  return r;
}
}  // namespace

std::vector<std::string> boundary_treatment_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry<2>()) names.push_back(name);
  return names;
}

template <int D>
std::unique_ptr<BoundaryTreatment<D>> make_boundary_treatment(const std::string& name,
                                                              const TreatmentOptions& options) {
  for (const auto& [n, factory] : registry<D>())
    if (n == name) return factory(options);
  std::string known;
  for (const auto& n : boundary_treatment_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown boundary treatment '" + name + "' (known: " + known + ")");
}

template std::unique_ptr<BoundaryTreatment<2>> make_boundary_treatment<2>(const std::string&,
                                                                          const TreatmentOptions&);
template std::unique_ptr<BoundaryTreatment<3>> make_boundary_treatment<3>(const std::string&,
                                                                          const TreatmentOptions&);

}  // namespace sph
