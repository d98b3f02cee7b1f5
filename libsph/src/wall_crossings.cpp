/// Fluid inside a solid: the count now (fluid_inside_walls) and the distinct particles found
/// inside at any step (entered, ever_entered). A fluid particle is inside a solid when the
/// solid's signed distance at its position is positive; a body's solid is the one laid at its
/// initial pose, so the point is carried there from the body's current pose.
#include <sph/simulation.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

/// The boundary whose solid holds x (its index), or -1.
template <int D>
std::int32_t solid_holding(const std::vector<Boundary<D>>& boundaries, const Vec<D>& x) {
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    const auto& B = boundaries[b];
    if (B.solid.signed_distance && B.depth_of(x) > 0) return static_cast<std::int32_t>(b);
  }
  return -1;
}

}  // namespace

template <int D>
std::size_t Simulation<D>::fluid_inside_walls() const {
  const auto& P = particles_;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid && solid_holding<D>(boundaries_, P.x[i]) >= 0) ++count;
  return count;
}

template <int D>
void Simulation<D>::track_crossings() {
  const auto& P = particles_;
  const std::size_t n = P.size();
  // Ids are 0 .. n-1 (ParticleSet::add numbers particles in order; reordering keeps the set).
  if (inside_body_.size() < n) {
    inside_body_.resize(n, 0);
    inside_recent_.resize(n, 0);
  }
  // Each particle writes only its own id's entries: no race, any thread count gives the same.
#pragma omp parallel
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const std::int32_t b = solid_holding<D>(boundaries_, P.x[i]);
    if (b < 0) continue;
    inside_body_[P.id[i]] = b + 1;
    inside_recent_[P.id[i]] = 1;
  }
}

template <int D>
std::size_t Simulation<D>::entered(std::int32_t body) const {
  std::size_t count = 0;
  for (std::size_t k = 0; k < inside_body_.size(); ++k)
    if (inside_recent_[k] && inside_body_[k] == body + 1) ++count;
  return count;
}

template <int D>
std::size_t Simulation<D>::entered() const {
  return static_cast<std::size_t>(std::count(inside_recent_.begin(), inside_recent_.end(), std::uint8_t(1)));
}

template <int D>
void Simulation<D>::reset_entered() {
  std::fill(inside_recent_.begin(), inside_recent_.end(), std::uint8_t(0));
}

template <int D>
std::size_t Simulation<D>::ever_entered() const {
  return static_cast<std::size_t>(
      std::count_if(inside_body_.begin(), inside_body_.end(), [](std::int32_t b) { return b > 0; }));
}

template <int D>
std::vector<std::int32_t> Simulation<D>::crossing_flags() const {
  std::vector<std::int32_t> flags(inside_body_.size());
  for (std::size_t k = 0; k < flags.size(); ++k) flags[k] = 2 * inside_body_[k] + inside_recent_[k];
  return flags;
}

template <int D>
void Simulation<D>::set_crossing_flags(const std::vector<std::int32_t>& flags) {
  inside_body_.assign(flags.size(), 0);
  inside_recent_.assign(flags.size(), 0);
  for (std::size_t k = 0; k < flags.size(); ++k) {
    if (flags[k] < 0 || flags[k] / 2 > std::int32_t(boundaries_.size()))
      throw std::invalid_argument("set_crossing_flags: flag " + std::to_string(flags[k]) + " of particle id " +
                                  std::to_string(k) + " names no boundary");
    inside_body_[k] = flags[k] / 2;
    inside_recent_[k] = std::uint8_t(flags[k] % 2);
  }
}

#define SPH_INSTANTIATE(D)                                                         \
  template std::size_t Simulation<D>::fluid_inside_walls() const;                  \
  template void Simulation<D>::track_crossings();                                  \
  template std::size_t Simulation<D>::entered(std::int32_t) const;                 \
  template std::size_t Simulation<D>::entered() const;                             \
  template void Simulation<D>::reset_entered();                                    \
  template std::size_t Simulation<D>::ever_entered() const;                        \
  template std::vector<std::int32_t> Simulation<D>::crossing_flags() const;        \
  template void Simulation<D>::set_crossing_flags(const std::vector<std::int32_t>&);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)
#undef SPH_INSTANTIATE

}  // namespace sph
