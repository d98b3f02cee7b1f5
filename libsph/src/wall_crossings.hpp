#pragma once
/// The test behind the wall-crossing counts (wall_crossings.cpp), shared with the pass after each
/// step that makes them (Simulation::check_state, simulation_step.cpp).
#include <sph/simulation.hpp>

#include <cstdint>
#include <vector>

namespace sph::detail {

/// The boundary whose solid holds x (its index), or -1.
template <int D>
inline std::int32_t solid_holding(const std::vector<Boundary<D>>& boundaries, const Vec<D>& x) {
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    const auto& B = boundaries[b];
    if (B.solid.signed_distance && B.depth_of(x) > 0) return static_cast<std::int32_t>(b);
  }
  return -1;
}

}  // namespace sph::detail
