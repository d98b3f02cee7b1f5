#include <sph/settle.hpp>

#include <cmath>
#include <stdexcept>

namespace sph {

template <int D>
long long settle(Simulation<D>& sim, double duration, double rate) {
  long long steps = 0;
  while (sim.time() < duration) {
    sim.step();
    ++steps;
    if (sim.failure()) throw std::runtime_error("settling: " + *sim.failure());
    // An exponential decay at `rate` whatever dt the step took.
    const Real keep = Real(std::exp(-rate * sim.last_dt()));
    auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::fluid) P.v[i] *= keep;
  }
  // The crossing flags are kept: a particle that went into a wall while settling counts for the
  // run.
  sim.restore(0.0, 0);
  sim.reset_phase_times();
  return steps;
}

template long long settle<2>(Simulation<2>&, double, double);
template long long settle<3>(Simulation<3>&, double, double);

}  // namespace sph
