#pragma once
/// Floating point type and small vectors used throughout libsph.
///
/// `Real` is double unless the library is built with SPH_USE_FLOAT (CMake option), which halves
/// memory traffic as DualSPHysics does; time itself is always kept in double.
#include <Eigen/Core>
#include <cstdint>

namespace sph {

#ifdef SPH_USE_FLOAT
using Real = float;
#else
using Real = double;
#endif

/// Position, velocity, acceleration of a particle in D dimensions (D = 2 or 3).
template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

/// D x D matrix (kernel gradient correction, MLS).
template <int D>
using Mat = Eigen::Matrix<Real, D, D>;

}  // namespace sph
