#pragma once
/// Where an app finds what ships beside it: the per-run figure scripts (apps/scripts) and the
/// reference data (data/: experiments, cases). Installed (`cmake --install`), they are under
/// PREFIX/share/sph next to PREFIX/bin; in a build tree they are read from the source tree the
/// build was configured from.
#include <filesystem>

namespace sph::app {

struct Resources {
  std::filesystem::path scripts;  ///< the figure scripts (plot_*.py, sph_data.py)
  std::filesystem::path data;     ///< data/: experiments/, cases/
};

/// The resources of the running program: $SPH_SHARE_DIR when set and holding the scripts (the
/// installed Python module sets it to its PREFIX/share/sph), else BIN/../share/sph when that holds
/// the scripts (an installed app), else the source tree's apps/scripts and data.
const Resources& resources();

}  // namespace sph::app
