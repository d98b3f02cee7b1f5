#pragma once
/// Checkpoint and restart of a whole Simulation: the particles (io/checkpoint.hpp) plus what a run
/// needs to continue bit for bit: time, step and last dt, every rigid body's pose as laid and now,
/// the per-particle crossing flags (Simulation::crossing_flags), and the state each BodyDriver
/// keeps beyond the poses (BodyDriver::state, e.g. Bullet's contact points).
///
/// A library user restarts with
///   build the Simulation as for the first run (same boundaries, bodies and drivers, in order);
///   io::read_simulation_checkpoint(file, sim);
///   sim.initialize(true);
/// and continues stepping.
#include <sph/io/checkpoint.hpp>
#include <sph/simulation.hpp>

#include <filesystem>

namespace sph::io {

/// Writes the simulation's state to `file` (atomically, as write_checkpoint). `extra` adds named
/// arrays of the caller's own (keys must not start with "body_", "driver_" or be "crossing_flags" or
/// "neighbour_reference").
template <int D>
void write_simulation_checkpoint(const std::filesystem::path& file, const Simulation<D>& sim,
                                 const std::map<std::string, std::vector<double>>& extra = {});

/// Reads `file` into `sim`, built as for the run that wrote it: particles, time and step, the
/// bodies' poses, the crossing flags and the drivers' states; then call sim.initialize(true).
/// Throws std::runtime_error naming the file (and the body) when it does not fit: unreadable, of
/// another dimension or precision, or without the state of one of sim's bodies.
template <int D>
CheckpointMeta read_simulation_checkpoint(const std::filesystem::path& file, Simulation<D>& sim);

}  // namespace sph::io
