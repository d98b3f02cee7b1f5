#pragma once
/// Dam break against a vertical wall (Liu, Shao & Chang 2012, section 5.1; Buchner 2002): a water
/// column at the left wall of a closed tank collapses and hits the right wall, where probes P1
/// and P2 read the pressure.
#include "framework/runner.hpp"

namespace sph::app {

CaseDefinition<2> dam_break_case();

}  // namespace sph::app
