#pragma once
/// Structure-of-arrays particle storage.
///
/// Every particle carries the same fields whatever its kind; the solid boundary treatments decide
/// what the fields of their virtual particles mean (see boundary/boundary_treatment.hpp).
#include <sph/real.hpp>

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace sph {

/// What a particle is. Virtual (non-fluid) kinds follow the paper's vocabulary (section 3, 4).
enum class Kind : std::uint8_t {
  fluid = 0,
  repulsive = 1,  ///< on the boundary line, exerts a repulsive force (eqs 10, 15)
  ghost = 2,      ///< inside a wall or body, fields interpolated or mirrored (eqs 12, 19-24)
  dynamic = 3,    ///< fixed boundary particle whose density evolves by continuity (Crespo 2007)
};

std::string_view kind_name(Kind k);

/// Fluid particles have body == fluid_body; a virtual particle carries the index of the wall or
/// rigid body it belongs to (an index into the solver's list of boundaries).
inline constexpr std::int32_t fluid_body = -1;

/// Reorders one field: a[i] becomes a[order[i]]. The gathered copy is made in `scratch`, which
/// then holds the old field: passing the same scratch again and again reuses its memory.
template <class T>
void reorder(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  const std::size_t n = order.size();
  scratch.resize(n);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) scratch[i] = a[order[i]];
  a.swap(scratch);
}

/// The buffers ParticleSet::permute gathers into, one per field type, kept between reorders so
/// that a reorder does not allocate them anew each time.
template <int D>
struct PermuteScratch {
  std::vector<Vec<D>> vec;
  std::vector<Real> real;
  std::vector<Kind> kind;
  std::vector<std::int32_t> i32;
  std::vector<std::uint32_t> u32;
};

template <int D>
struct ParticleSet {
  std::vector<Vec<D>> x;       ///< position [m]
  std::vector<Vec<D>> v;       ///< velocity [m/s]
  std::vector<Real> rho;       ///< density [kg/m^D]
  std::vector<Real> p;         ///< pressure [Pa]
  std::vector<Real> m;         ///< mass [kg per unit depth in 2D]
  std::vector<Kind> kind;
  std::vector<std::int32_t> body;  ///< owning boundary, fluid_body for fluid
  std::vector<std::uint32_t> id;   ///< stable identity, unchanged by reordering
  /// Unit normal of the solid's surface at a virtual particle, pointing out of the solid into the
  /// fluid (zero for fluid); used by treatments that mirror across the wall.
  std::vector<Vec<D>> normal;
  /// Position in the owner's frame at creation (body coordinates for rigid bodies, lab frame for
  /// fixed walls). Treatments and the coupling move virtual particles from it.
  std::vector<Vec<D>> x_body;
  /// `normal` in the owner's frame at creation, like x_body. A rigid body's normals are
  /// R normal_body at every pose (Simulation::place_body), so they do not drift as normals turned
  /// step by step (R_new R_old^T n_old) would.
  std::vector<Vec<D>> normal_body;
  /// Velocity of the solid itself at a virtual particle (zero for fixed walls, set by the body's
  /// motion). `v` is what the particle shows the fluid, which a treatment may mirror (eq 20).
  std::vector<Vec<D>> v_wall;

  std::size_t size() const { return x.size(); }

  /// Append one particle; returns its index.
  std::size_t add(const Vec<D>& pos, const Vec<D>& vel, Real density, Real mass, Kind k,
                  std::int32_t owner = fluid_body, const Vec<D>& wall_normal = Vec<D>::Zero());

  /// Reorder every field by `order` (new index i takes old index order[i]).
  void permute(const std::vector<std::uint32_t>& order, PermuteScratch<D>& scratch);
  void permute(const std::vector<std::uint32_t>& order) {
    PermuteScratch<D> scratch;
    permute(order, scratch);
  }

  std::size_t count(Kind k) const;
};

extern template struct ParticleSet<2>;
extern template struct ParticleSet<3>;

}  // namespace sph
