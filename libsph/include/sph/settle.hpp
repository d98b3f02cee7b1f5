#pragma once
/// Settling still water before a run: the simulation is stepped with the fluid's velocities
/// damped, so that the initial lattice can rearrange itself (a square lattice of SPH particles
/// under pressure is not a stable arrangement: it goes over to a close-packed one over some
/// seconds, and the energy that change releases is otherwise there for the whole run;
/// studies/still_water/results.md, *Where the fixed walls' residual energy comes from*). Then
/// the clock is set back to zero: the run starts from the settled state as if laid there (a
/// particle that entered a wall while settling still counts as having entered).
#include <sph/simulation.hpp>

namespace sph {

/// Steps `sim` (initialized, no bodies moving) for `duration` seconds of simulated time,
/// multiplying every fluid velocity by exp(-rate dt) after each step, then restores time 0 and
/// step 0. Throws std::runtime_error if a step fails.
/// Returns the number of steps taken.
template <int D>
long long settle(Simulation<D>& sim, double duration, double rate);

}  // namespace sph
