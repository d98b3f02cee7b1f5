#pragma once
// What a pair loop keeps of one particle's neighbours between its passes (the fluid's sums,
// the turbulent stress), private to libsph's sources.
#include <sph/real.hpp>

#include <cstdint>
#include <vector>

namespace sph {

/// What the pair loop keeps of i's neighbours between the kernel's pass, the correction's pass
/// and the sums' pass, so that the distance and the kernel factor are evaluated once per pair.
/// Arrays, not a record per pair: the kernel factors of all pairs then vectorise.
template <int D>
struct PairGeometry {
  std::vector<Vec<D>> xij;         ///< x_i - x_j
  std::vector<Real> r2;            ///< |x_ij|^2
  std::vector<Real> F;             ///< (dW/dr)/r of the plain kernel
  std::vector<std::uint32_t> j;
  /// Grows the arrays (to twice n) if they cannot hold n pairs.
  void hold(std::size_t n) {
    if (j.size() >= n) return;
    xij.resize(2 * n);
    r2.resize(2 * n);
    F.resize(2 * n);
    j.resize(2 * n);
  }
};

}  // namespace sph
