#pragma once
/// Still water in a closed tank: the hydrostatic test of every boundary treatment. Time series
/// walls.csv: t, fluid particles inside a wall, and the near-wall pressure noise, the RMS over fluid
/// particles within 3 dx of a wall of (p - rho0 g (H - y)) / (rho0 g H); energy.csv: t, the fluid's
/// kinetic energy per metre of depth.
#include "framework/runner.hpp"

namespace sph::app {

CaseDefinition<2> still_water_case();

}  // namespace sph::app
