/// Fluid inside a solid: the count now (fluid_inside_walls) and the distinct particles found
/// inside at any step (entered, ever_entered; flagged after each step in check_state's pass,
/// simulation_step.cpp). A fluid particle is inside a solid when the
/// solid's signed distance at its position is positive; a body's solid is the one laid at its
/// initial pose, so the point is carried there from the body's current pose.
#include "wall_crossings.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace sph {

using detail::solid_holding;

namespace {

/// A count over every rank of a distributed run (each particle's flags live on the rank that
/// owns it, so the ranks' counts add up).
std::size_t over_ranks(Collective* ranks, std::size_t count) {
  if (!ranks) return count;
  std::vector<double> c = {double(count)};
  ranks->sum(c);
  return static_cast<std::size_t>(c[0]);
}

}  // namespace

template <int D>
std::size_t Simulation<D>::fluid_inside_walls() const {
  const auto& P = particles_;
  std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid && !is_halo(i) && solid_holding<D>(boundaries_, P.x[i]) >= 0) ++count;
  return over_ranks(ranks_.get(), count);
}

template <int D>
std::size_t Simulation<D>::entered(std::int32_t body) const {
  std::size_t count = 0;
  for (std::size_t k = 0; k < inside_body_.size(); ++k)
    if (inside_recent_[k] && inside_body_[k] == body + 1) ++count;
  return over_ranks(ranks_.get(), count);
}

template <int D>
std::size_t Simulation<D>::entered() const {
  return over_ranks(ranks_.get(),
                    static_cast<std::size_t>(std::count(inside_recent_.begin(), inside_recent_.end(), std::uint8_t(1))));
}

template <int D>
void Simulation<D>::reset_entered() {
  std::fill(inside_recent_.begin(), inside_recent_.end(), std::uint8_t(0));
}

template <int D>
std::size_t Simulation<D>::ever_entered() const {
  return over_ranks(ranks_.get(), static_cast<std::size_t>(std::count_if(inside_body_.begin(), inside_body_.end(),
                                                                          [](std::int32_t b) { return b > 0; })));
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
