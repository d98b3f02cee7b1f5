#pragma once
// What the boundary-treatment test files share: names, the precision switch, one OpenMP thread.
#include <sph/real.hpp>

#include <omp.h>

#include <type_traits>

namespace boundary_tests {

using sph::Real;
using sph::Vec;

constexpr bool real_is_float = std::is_same_v<Real, float>;

/// The simulations of these tests hold one to a few hundred particles: one OpenMP thread (as under
/// ctest). With more threads than free cores every parallel loop waits for a time slice and the
/// shot test took 10-35 s instead of 0.3 s on a shared two-core machine.
struct OneThread {
  int saved = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(saved); }
};

}  // namespace boundary_tests
