#pragma once
/// Restart files: an exact copy of a ParticleSet plus the solver state needed to continue a run.
///
/// Unlike snapshots (io/snapshot.hpp) every field is stored at the native precision of Real
/// (vectors as N x D), so a restarted run continues bit for bit. The file carries `dimension`
/// and `real_bytes` so a checkpoint cannot be loaded into a build it does not fit.
#include <sph/particles.hpp>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sph::io {

struct CheckpointMeta {
  double time = 0;
  long long step = 0;
  double dt = 0;
  /// Named solver state (e.g. body angles, controller integrals). Keys must be non-empty and
  /// contain no '/'.
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> arrays;
};

/// Writes `file` atomically (io/atomic_file.hpp). Throws std::invalid_argument for inconsistent
/// particle fields or a bad meta key, std::runtime_error naming the file and dataset if HDF5
/// fails. Instantiated for D = 2 and 3.
template <int D>
void write_checkpoint(const std::filesystem::path& file, const ParticleSet<D>& particles,
                      const CheckpointMeta& meta);

/// Replaces `particles` and `meta` with the file's contents; on failure (missing or corrupt file,
/// other dimension or Real size) throws std::runtime_error and leaves both untouched.
template <int D>
void read_checkpoint(const std::filesystem::path& file, ParticleSet<D>& particles,
                     CheckpointMeta& meta);

}  // namespace sph::io
