#pragma once
/// The SPHERIC Test 2 dam break in 3D (Kleefsman et al. 2005, J Comput Phys 206:363; the MARIN
/// experiment of SPHERIC benchmark test 2): in a closed tank 3.22 x 1.0 x 1.0 m a water column
/// 1.228 m long, the tank's full width and 0.55 m deep, held against the right wall, collapses at
/// t = 0 and runs along the floor into a box 0.161 x 0.403 x 0.161 m standing on it. Pressure
/// sensors P1-P4 on the box face that meets the water, P5-P8 on its top; water-height gauges
/// H1-H4 on the tank's centre line, H4 in the reservoir.
///
/// Frame: x along the tank (its left wall at x = 0, the water at the right), y across it, z up
/// (gravity along -z, the library's last axis as in the 3D hydrostatic test), the tank's
/// lower-left-back corner at the origin. Every length is a case key in metres.
///
/// The library lays every particle on one lattice, (k + 1/2) dx from the origin, so a wall is
/// where its particles say only when it lies on a multiple of dx (sph/geometry.hpp). The
/// benchmark's faces mostly do not (3.22 m is 80.5 dx at dx = 0.04 m; the box's 0.161 m is
/// 4.025 dx), so the case moves every face of the tank and the box to the nearest multiple of dx
/// and prints the geometry it built; the default probes follow the moved box (`derive`). The shift
/// is at most dx/2 per face, the same order as the wall's own position error on a lattice, and it
/// keeps the fluid half a spacing from every wall as in the 2D cases. The column's free faces (its
/// top and the gate's side) need no lattice: by default (`column.fill = "fitted"`) whole layers
/// are stretched to the given depth and to the length that holds the benchmark's volume across the
/// tank's built width, so that the water's volume does not move with dx.
#include "framework/runner.hpp"

#include <sph/geometry.hpp>

namespace sph::app {

CaseDefinition<3> dam_break_3d_case();

/// The geometry the case builds from its keys at the given dx: every wall face on a multiple of dx.
struct DamBreak3dGeometry {
  Vec<3> tank;                ///< inner size of the tank (its lower corner is the origin)
  Real column_x0 = 0;         ///< the column fills [column_x0, tank.x] x [0, tank.y] x [0, column_height]
  Real column_height = 0;
  bool fitted = true;         ///< column.fill = fitted: the column's free faces where its volume is right
  Vec<3> box_lo, box_hi;      ///< the box obstacle
};
DamBreak3dGeometry dam_break_3d_geometry(const ParameterSet& params);

}  // namespace sph::app
