#pragma once
// What the boundary-treatment test files share: names, the precision switch, one OpenMP thread.
#include <sph/boundary/detail/interpolation.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/boundary/registry.hpp>
#include <sph/geometry.hpp>
#include <sph/kernel.hpp>
#include <sph/particles.hpp>
#include <sph/settings.hpp>
#include <sph/simulation.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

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

using boundary_tests::OneThread;
using boundary_tests::real_is_float;
using sph::Interpolation;
using sph::Kind;
using sph::Real;
using sph::Vec;
