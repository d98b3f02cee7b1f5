#pragma once
/// The boundary treatments by name, each with the options it reads, declared once beside its
/// registration line in src/boundary/registry.cpp. Adding a treatment is one file plus one
/// registration; the case keys, their --help text, the errors for bad values and the presets are
/// generated from these declarations (apps/framework/solver_keys.cpp), and the solver never
/// branches on the treatment.
#include <sph/boundary/boundary_treatment.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

/// Option values given to a treatment, by key (the case key of the same name). A key the
/// treatment does not declare is ignored; a value it declares is checked (make_boundary_treatment).
struct TreatmentOptions {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
};

/// One option: a word among `choices`, or (choices empty) a number in [min, max].
struct TreatmentOption {
  std::string key;
  std::vector<std::string> choices;
  std::string default_word;
  double default_number = 0;
  double min = 0, max = 0;
  std::string unit;
  std::string description;
  /// The treatments that read it, in registration order.
  std::vector<std::string> treatments;
  bool is_word() const { return !choices.empty(); }
};

/// Names of the registered treatments that exist in `dimension` (2 or 3; 0: all of them), in
/// registration order.
std::vector<std::string> boundary_treatment_names(int dimension = 0);
/// Every option of every treatment, once per key (an option shared by several treatments, e.g.
/// slip, is one entry listing them), in order of first declaration.
const std::vector<TreatmentOption>& boundary_treatment_options();
/// Creates the named treatment. Throws std::invalid_argument naming the known treatments for an
/// unknown name or one that does not exist in D dimensions, and naming the key, the value and the choices (or range) for a bad option value.
template <int D>
std::unique_ptr<BoundaryTreatment<D>> make_boundary_treatment(const std::string& name,
                                                              const TreatmentOptions& options = {});

}  // namespace sph
