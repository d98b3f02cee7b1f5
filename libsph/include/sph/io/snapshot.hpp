#pragma once
/// Visualisation snapshots: one HDF5 file per output time, read by ParaView through the XDMF
/// series (io/xdmf.hpp) and by the Python plot scripts through h5py.
///
/// Layout (all at the file root, N = particle count):
///   position, velocity   N x 3 float64 (z = 0 in 2D, so 2D runs show as a flat point cloud)
///   density, pressure, mass   N float64
///   kind N uint8, body N int32, id N uint32
///   one N float64 dataset per extra field
///   attributes: time (float64), step (int64), dimension (int32)
/// Snapshots are always float64 whatever Real is; exact restarts use io/checkpoint.hpp instead.
#include <sph/particles.hpp>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sph::io {

/// Named per-particle values beyond ParticleSet (e.g. a wall-distance field).
using ExtraFields = std::vector<std::pair<std::string, std::vector<double>>>;

/// Writes `file` atomically (io/atomic_file.hpp). Throws std::invalid_argument if an extra field
/// is not N long or its name is unusable, std::runtime_error naming the file and dataset if HDF5
/// fails. Instantiated for D = 2 and 3.
template <int D>
void write_snapshot(const std::filesystem::path& file, const ParticleSet<D>& particles, double time,
                    long long step, const ExtraFields& extra_fields = {});

}  // namespace sph::io
