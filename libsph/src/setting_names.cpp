// Names of the enumerated settings, as they appear in case files.
#include <sph/boundary/detail/interpolation.hpp>
#include <sph/eos.hpp>
#include <sph/kernel.hpp>
#include <sph/settings.hpp>

#include <stdexcept>
#include <string>

namespace sph {

std::string_view kernel_name(KernelType t) {
  return t == KernelType::cubic_spline ? "cubic_spline" : "wendland_c2";
}
KernelType parse_kernel(std::string_view name) {
  if (name == "cubic_spline") return KernelType::cubic_spline;
  if (name == "wendland_c2") return KernelType::wendland_c2;
  throw std::invalid_argument("unknown kernel '" + std::string(name) + "' (known: cubic_spline, wendland_c2)");
}

std::string_view eos_name(EosType t) { return t == EosType::linear ? "linear" : "tait"; }
EosType parse_eos(std::string_view name) {
  if (name == "linear") return EosType::linear;
  if (name == "tait") return EosType::tait;
  throw std::invalid_argument("unknown equation of state '" + std::string(name) + "' (known: linear, tait)");
}

std::string_view diffusion_name(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::none: return "none";
    case DensityDiffusion::molteni: return "molteni";
    case DensityDiffusion::fourtakas: return "fourtakas";
  }
  return "none";
}
DensityDiffusion parse_diffusion(std::string_view name) {
  if (name == "none") return DensityDiffusion::none;
  if (name == "molteni") return DensityDiffusion::molteni;
  if (name == "fourtakas") return DensityDiffusion::fourtakas;
  throw std::invalid_argument("unknown density diffusion '" + std::string(name) +
                              "' (known: none, molteni, fourtakas)");
}

std::string_view turbulence_name(Turbulence t) {
  switch (t) {
    case Turbulence::off: return "off";
    case Turbulence::mixing_length: return "mixing_length";
    case Turbulence::sps: return "sps";
  }
  return "off";
}
Turbulence parse_turbulence(std::string_view name) {
  if (name == "off") return Turbulence::off;
  if (name == "mixing_length") return Turbulence::mixing_length;
  if (name == "sps") return Turbulence::sps;
  throw std::invalid_argument("unknown turbulence model '" + std::string(name) + "' (known: off, mixing_length, sps)");
}

std::string_view interpolation_name(Interpolation m) { return m == Interpolation::shepard ? "shepard" : "mls"; }
Interpolation parse_interpolation(std::string_view name) {
  if (name == "shepard") return Interpolation::shepard;
  if (name == "mls") return Interpolation::mls;
  throw std::invalid_argument("unknown interpolation '" + std::string(name) + "' (known: shepard, mls)");
}

}  // namespace sph
