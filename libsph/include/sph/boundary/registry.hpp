#pragma once
/// The boundary treatments by name. Adding a treatment is one file plus one registration line in
/// src/boundary/registry.cpp; the solver never branches on the treatment.
#include <sph/boundary/boundary_treatment.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sph {

/// Options a treatment may read (each documents which); unused ones are ignored.
struct TreatmentOptions {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
};

/// Names of the registered treatments, in registration order.
std::vector<std::string> boundary_treatment_names();
/// Creates the named treatment; throws std::invalid_argument naming the known ones otherwise.
template <int D>
std::unique_ptr<BoundaryTreatment<D>> make_boundary_treatment(const std::string& name,
                                                              const TreatmentOptions& options = {});

}  // namespace sph
