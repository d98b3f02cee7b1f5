#pragma once
/// Dam break against a sharp-edged obstacle (Liu, Shao & Chang 2012, section 5.2; the geometry of
/// Colicchio 2004 as reconstructed from Marrone et al. 2011, ../shared/data/README.md): a water
/// column in the upstream corner of a closed tank collapses and runs under the 45-degree face of
/// an obstacle that leans over the oncoming flow; the water climbs the face and shoots off its
/// sharp apex as a strip. Probes P1 and P2 on the face, a quarter and half of the way up from its
/// toe O.
///
/// Every length is a case key in units of the obstacle height Ho (`obstacle.height`, metres):
/// tank 10 Ho x 8 Ho, column 3 Ho x 2.4 Ho, obstacle polygon (5Ho, Ho) - (7Ho, Ho) - (7Ho, 0) -
/// (6Ho, 0), whose apex is (5Ho, Ho) and toe O = (6Ho, 0).
#include "framework/runner.hpp"

#include <sph/geometry.hpp>

namespace sph::app {

CaseDefinition<2> dam_break_obstacle_case();

/// The obstacle polygon of the parameters, in metres (`obstacle.polygon` times `obstacle.height`).
Polygon obstacle_polygon(const ParameterSet& params);

}  // namespace sph::app
