#pragma once
/// Wall time spent in each phase of Simulation::step, summed over the run: what a profile of a real
/// case needs to say where its time goes (apps/bench, the apps' --profile). Timing a phase costs two
/// clock reads per step and phase, nothing per particle.
#include <array>
#include <chrono>
#include <cstddef>
#include <string_view>

namespace sph {

enum class Phase : std::size_t {
  neighbours,       ///< binning, reordering by cell, the neighbour lists, virtual particles that follow the fluid
  virtual_update,   ///< the fluid's pressure and the treatments' virtual particles (update_virtual)
  fluid_sums,       ///< KGC matrices and the fluid's continuity and momentum sums
  boundary_forces,  ///< the treatments' own forces and wall densities, the bodies' reactions and loads
  integration,      ///< dt, the stages' updates, the Shepard filter
  bodies,           ///< the body drivers (rigid-body solver, Bullet) between the stages
  crossings,        ///< after each step, in one pass: fluid inside the solids, and the state check
  exchange,         ///< a distributed run's particles sent to their owners and its halo made afresh
  count
};

inline constexpr std::array<std::string_view, static_cast<std::size_t>(Phase::count)> phase_names = {
    "neighbours", "virtual_update", "fluid_sums", "boundary_forces", "integration", "bodies", "crossings", "exchange"};

struct PhaseTimes {
  std::array<double, static_cast<std::size_t>(Phase::count)> seconds{};
  std::array<long long, static_cast<std::size_t>(Phase::count)> timed{};  ///< times each phase was entered
  double& operator[](Phase p) { return seconds[static_cast<std::size_t>(p)]; }
  double operator[](Phase p) const { return seconds[static_cast<std::size_t>(p)]; }
  long long calls(Phase p) const { return timed[static_cast<std::size_t>(p)]; }
  double total() const {
    double s = 0;
    for (double v : seconds) s += v;
    return s;
  }
};

/// Adds the wall time from its construction to its destruction to one phase.
class PhaseTimer {
 public:
  PhaseTimer(PhaseTimes& times, Phase phase) : times_(times), phase_(phase), start_(std::chrono::steady_clock::now()) {}
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;
  ~PhaseTimer() {
    times_[phase_] += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    ++times_.timed[static_cast<std::size_t>(phase_)];
  }

 private:
  PhaseTimes& times_;
  Phase phase_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace sph
