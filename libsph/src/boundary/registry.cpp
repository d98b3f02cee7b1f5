#include <sph/boundary/coupled_dynamic_liu2012.hpp>
#include <sph/boundary/dynamic_crespo2007.hpp>
#include <sph/boundary/generalized_wall_adami2012.hpp>
#include <sph/boundary/ghost_mirror_colagrossi2003.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/boundary/repulsive_lj_monaghan1994.hpp>

#include <functional>
#include <stdexcept>
#include <utility>

namespace sph {

namespace {

std::string word(const TreatmentOptions& o, const std::string& key, const std::string& fallback) {
  const auto it = o.words.find(key);
  return it == o.words.end() ? fallback : it->second;
}
double number(const TreatmentOptions& o, const std::string& key, double fallback) {
  const auto it = o.numbers.find(key);
  return it == o.numbers.end() ? fallback : it->second;
}
bool no_slip(const TreatmentOptions& o) {
  const auto s = word(o, "slip", "no_slip");
  if (s != "no_slip" && s != "free_slip")
    throw std::invalid_argument("unknown slip condition '" + s + "' (known: no_slip, free_slip)");
  return s == "no_slip";
}
Repulsion repulsion(const TreatmentOptions& o) {
  const auto s = word(o, "repulsion", "always");
  if (s == "always") return Repulsion::always;
  if (s == "approaching") return Repulsion::approaching;
  if (s == "contact") return Repulsion::contact;
  if (s == "approaching_contact") return Repulsion::approaching_contact;
  throw std::invalid_argument("unknown repulsion '" + s + "' (known: always, approaching, contact, approaching_contact)");
}
// coupled_dynamic's virtual pressure: interpolated from the fluid (eqs 21-24) or hydrostatic.
bool hydrostatic_virtual_pressure(const TreatmentOptions& o) {
  const auto s = word(o, "pressure", "interpolated");
  if (s != "interpolated" && s != "hydrostatic")
    throw std::invalid_argument("unknown virtual pressure '" + s + "' (known: interpolated, hydrostatic)");
  return s == "hydrostatic";
}

template <int D>
using Factory = std::function<std::unique_ptr<BoundaryTreatment<D>>(const TreatmentOptions&)>;

template <int D>
const std::vector<std::pair<std::string, Factory<D>>>& registry() {
  static const std::vector<std::pair<std::string, Factory<D>>> r = {
      {"coupled_dynamic",
       [](const TreatmentOptions& o) -> std::unique_ptr<BoundaryTreatment<D>> {
         typename CoupledDynamicBoundary<D>::Options c;
         c.interpolation = parse_interpolation(word(o, "interpolation", "mls"));
         c.slip = no_slip(o) ? Slip::no_slip : Slip::free_slip;
         c.repulsion_scale = Real(number(o, "repulsion_scale", 1.0));
         c.repulsive_depth_dx = Real(number(o, "repulsive_depth", 0.5));
         c.repulsion = repulsion(o);
         c.hydrostatic_pressure = hydrostatic_virtual_pressure(o);
         return std::make_unique<CoupledDynamicBoundary<D>>(c);
       }},
      {"dynamic",
       [](const TreatmentOptions& o) {
         const auto s = word(o, "wall_diffusion", "off");
         if (s != "off" && s != "on")
           throw std::invalid_argument("unknown wall_diffusion '" + s + "' (known: off, on)");
         return std::make_unique<DynamicBoundary<D>>(s == "on");
       }},
      {"repulsive_lj",
       [](const TreatmentOptions& o) {
         return std::make_unique<RepulsiveLJBoundary<D>>(Real(number(o, "lj_strength", 30.0)));
       }},
      {"generalized_wall",
       [](const TreatmentOptions& o) {
         const auto s = word(o, "contact", "off");
         if (s != "off" && s != "on") throw std::invalid_argument("unknown contact '" + s + "' (known: off, on)");
         return std::make_unique<GeneralizedWallBoundary<D>>(no_slip(o), s == "on");
       }},
      {"ghost_mirror", [](const TreatmentOptions& o) { return std::make_unique<GhostMirrorBoundary<D>>(no_slip(o)); }},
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
