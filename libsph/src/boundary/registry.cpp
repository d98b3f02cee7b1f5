#include <sph/boundary/coupled_dynamic_liu2012.hpp>
#include <sph/boundary/dynamic_crespo2007.hpp>
#include <sph/boundary/generalized_wall_adami2012.hpp>
#include <sph/boundary/ghost_mirror_colagrossi2003.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/boundary/repulsive_lj_monaghan1994.hpp>

#include <functional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sph {

namespace {

TreatmentOption word_option(std::string key, std::vector<std::string> choices, std::string def, std::string description) {
  TreatmentOption o;
  o.key = std::move(key);
  o.choices = std::move(choices);
  o.default_word = std::move(def);
  o.description = std::move(description);
  return o;
}
TreatmentOption number_option(std::string key, double def, double min, double max, std::string unit,
                              std::string description) {
  TreatmentOption o;
  o.key = std::move(key);
  o.default_number = def;
  o.min = min;
  o.max = max;
  o.unit = std::move(unit);
  o.description = std::move(description);
  return o;
}

// Options more than one treatment reads.
const TreatmentOption slip_option = word_option("slip", {"no_slip", "free_slip"}, "no_slip", "wall condition on the velocity");
const TreatmentOption continuity_velocity_option =
    word_option("continuity_velocity", {"no_slip", "wall"}, "no_slip",
                "velocity of the virtual (dummy) particles in the fluid's continuity sum: the one they carry for the "
                "viscous terms (no_slip: with no slip, the no-slip extrapolation) or the wall's own (the extrapolation "
                "then in the viscous terms only; generalized_wall's free slip carries the wall's own anyway)");

const TreatmentOption wall_contact_option =
    word_option("wall_contact", {"off", "on", "surface"}, "off",
                "a contact push besides the pressure's, zero for fluid at rest on the wall: on, each wall particle "
                "pushes fluid closer to it than dx with the contact form of the soft repulsive force (eq 15 less its "
                "value at dx); surface, the same law on the distance to the solid's surface with dx/2 as its "
                "spacing, along the surface's normal, so that it reaches round convex edges and corners (needs the solid's signed "
                "distance; a body laid from your own particles keeps the particles' spring)");
WallContact parse_wall_contact(const std::string& word) {
  return word == "on" ? WallContact::particles : word == "surface" ? WallContact::surface : WallContact::off;
}

/// The values a factory reads: the given ones, checked against the declarations, or the defaults.
class Values {
 public:
  Values(const std::string& treatment, const std::vector<TreatmentOption>& declared, const TreatmentOptions& given)
      : declared_(declared), given_(given) {
    for (const auto& d : declared) {
      if (d.is_word()) {
        const auto it = given.words.find(d.key);
        if (it == given.words.end()) continue;
        bool known = false;
        for (const auto& c : d.choices) known = known || c == it->second;
        if (known) continue;
        std::string list;
        for (const auto& c : d.choices) list += (list.empty() ? "" : ", ") + c;
        throw std::invalid_argument(treatment + ": unknown " + d.key + " '" + it->second + "' (known: " + list + ")");
      } else {
        const auto it = given.numbers.find(d.key);
        if (it == given.numbers.end()) continue;
        if (!(it->second >= d.min && it->second <= d.max)) {
          std::ostringstream m;
          m << treatment << ": " << d.key << " = " << it->second << " is outside [" << d.min << ", " << d.max << "]";
          throw std::invalid_argument(m.str());
        }
      }
    }
  }
  const std::string& word(const std::string& key) const {
    const auto& d = find(key);
    const auto it = given_.words.find(key);
    return it == given_.words.end() ? d.default_word : it->second;
  }
  Real number(const std::string& key) const {
    const auto& d = find(key);
    const auto it = given_.numbers.find(key);
    return Real(it == given_.numbers.end() ? d.default_number : it->second);
  }

 private:
  const TreatmentOption& find(const std::string& key) const {
    for (const auto& d : declared_)
      if (d.key == key) return d;
    throw std::logic_error("treatment option '" + key + "' read but not declared");
  }
  const std::vector<TreatmentOption>& declared_;
  const TreatmentOptions& given_;
};

template <int D>
struct Registration {
  std::string name;
  std::vector<TreatmentOption> options;
  std::function<std::unique_ptr<BoundaryTreatment<D>>(const Values&)> make;
  /// Whether the treatment exists in 2D only (ghost_mirror mirrors across 2D outlines' edges).
  bool planar_only = false;
};

template <int D>
const std::vector<Registration<D>>& registry() {
  static const std::vector<Registration<D>> r = {
      {"coupled_dynamic",
       {word_option("interpolation", {"mls", "shepard"}, "mls",
                    "how virtual particles take density and velocity from the fluid (eqs 21-24)"),
        slip_option,
        word_option("repulsion", {"always", "approaching", "contact", "approaching_contact"}, "always",
                    "soft repulsive force (eq 15) on every fluid neighbour (always), only on approaching ones, less "
                    "its value at the spacing dx on those closer than dx (contact), or eq 15 on approaching ones and "
                    "the contact force on the rest (approaching_contact)"),
        word_option("virtual_pressure", {"interpolated", "hydrostatic"}, "interpolated",
                    "virtual particles' pressure from their interpolated density (eq 19), or the fluid's pressure "
                    "carried to them with g minus the wall's acceleration (Adami 2012, eq 27)"),
        number_option("repulsion_scale", 1, 0, 100, "", "factor on the soft repulsive force (1 = the paper, 0 = off)"),
        number_option("repulsive_depth", 0.5, 0, 10, "dx", "depth of the line of repulsive particles below the surface"),
        continuity_velocity_option},
       [](const Values& v) -> std::unique_ptr<BoundaryTreatment<D>> {
         typename CoupledDynamicBoundary<D>::Options c;
         c.interpolation = parse_interpolation(v.word("interpolation"));
         c.slip = v.word("slip") == "no_slip" ? Slip::no_slip : Slip::free_slip;
         c.repulsion_scale = v.number("repulsion_scale");
         c.repulsive_depth_dx = v.number("repulsive_depth");
         const auto& r = v.word("repulsion");
         c.repulsion = r == "always" ? Repulsion::always
                       : r == "approaching" ? Repulsion::approaching
                       : r == "contact" ? Repulsion::contact
                                        : Repulsion::approaching_contact;
         c.hydrostatic_pressure = v.word("virtual_pressure") == "hydrostatic";
         c.continuity_wall = v.word("continuity_velocity") == "wall";
         return std::make_unique<CoupledDynamicBoundary<D>>(c);
       }},
      {"dynamic",
       {word_option("wall_diffusion", {"off", "on"}, "off",
                    "the fluid's density diffusion (density_diffusion, delta) also acts on the wall particles' density, "
                    "which then relaxes toward the water above them instead of keeping an impact's compression"),
        wall_contact_option},
       [](const Values& v) -> std::unique_ptr<BoundaryTreatment<D>> {
         return std::make_unique<DynamicBoundary<D>>(v.word("wall_diffusion") == "on",
                                                 parse_wall_contact(v.word("wall_contact")));
       }},
      {"repulsive_lj",
       {number_option("lj_strength", 30, 0, 1e9, "m^2/s^2", "D of eq (10), of the order of the largest velocity squared")},
       [](const Values& v) -> std::unique_ptr<BoundaryTreatment<D>> {
         return std::make_unique<RepulsiveLJBoundary<D>>(v.number("lj_strength"));
       }},
      {"generalized_wall",
       {slip_option,
        wall_contact_option,
        continuity_velocity_option},
       [](const Values& v) -> std::unique_ptr<BoundaryTreatment<D>> {
         return std::make_unique<GeneralizedWallBoundary<D>>(v.word("slip") == "no_slip",
                                                              parse_wall_contact(v.word("wall_contact")),
                                                              v.word("continuity_velocity") == "wall");
       }},
      {"ghost_mirror",
       {slip_option,
        word_option("image_contact", {"off", "on"}, "off",
                    "each fluid particle closer to a wall than dx/2 is also pushed off it by the contact form of the "
                    "soft repulsive force from its own image (eq 15 less its value at dx; zero for fluid at rest)")},
       [](const Values& v) -> std::unique_ptr<BoundaryTreatment<D>> {
         return std::make_unique<GhostMirrorBoundary<D>>(v.word("slip") == "no_slip", v.word("image_contact") == "on");
       },
       true},
  };
  return r;
}

}  // namespace

std::vector<std::string> boundary_treatment_names(int dimension) {
  std::vector<std::string> names;
  for (const auto& r : registry<2>())
    if (dimension != 3 || !r.planar_only) names.push_back(r.name);
  return names;
}

const std::vector<TreatmentOption>& boundary_treatment_options() {
  static const std::vector<TreatmentOption> all = [] {
    std::vector<TreatmentOption> out;
    for (const auto& r : registry<2>()) {
      for (const auto& o : r.options) {
        TreatmentOption* same = nullptr;
        for (auto& e : out)
          if (e.key == o.key) same = &e;
        if (!same) {
          out.push_back(o);
          same = &out.back();
        } else if (same->choices != o.choices || same->default_word != o.default_word ||
                   same->default_number != o.default_number || same->min != o.min || same->max != o.max) {
          throw std::logic_error("treatment option '" + o.key + "' declared differently by " + r.name);
        }
        same->treatments.push_back(r.name);
      }
    }
    return out;
  }();
  return all;
}

template <int D>
std::unique_ptr<BoundaryTreatment<D>> make_boundary_treatment(const std::string& name,
                                                              const TreatmentOptions& options) {
  std::string known;
  for (const auto& n : boundary_treatment_names(D)) known += (known.empty() ? "" : ", ") + n;
  for (const auto& r : registry<D>()) {
    if (r.name != name) continue;
    if (D == 3 && r.planar_only)
      throw std::invalid_argument("boundary treatment '" + name + "' exists in 2D only (in 3D: " + known + ")");
    return r.make(Values(name, r.options, options));
  }
  throw std::invalid_argument("unknown boundary treatment '" + name + "' (known: " + known + ")");
}

template std::unique_ptr<BoundaryTreatment<2>> make_boundary_treatment<2>(const std::string&,
                                                                          const TreatmentOptions&);
template std::unique_ptr<BoundaryTreatment<3>> make_boundary_treatment<3>(const std::string&,
                                                                          const TreatmentOptions&);

}  // namespace sph
