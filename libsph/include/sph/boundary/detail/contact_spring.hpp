#pragma once
/// The wall contact spring (our addition, treatment option `wall_contact`): every virtual particle
/// of the boundary pushes each fluid particle closer to it than the lattice spacing dx with the
/// contact form of Liu, Shao & Chang's soft repulsive force (their eq 15 less its value at dx,
/// liu2012::contact_factor): zero at dx and beyond, continuous there, growing like 1/r below.
///
/// Why: a wall that pushes only through the pressure term of the momentum equation pushes with the
/// kernel's gradient, which vanishes as r -> 0, so the push fades just where a fluid particle
/// comes closest: a particle squeezed by the fluid above it (the dam break's floor beside the
/// right wall, generalized_wall), or a lone splash particle thrown at the wall (the obstacle case's
/// left wall, dynamic, docs/dam_break_obstacle.md) can reach the wall's surface. A fluid particle
/// at rest on the wall stands one spacing dx from the nearest wall particle, where the spring is
/// zero, so still water keeps the treatment's own pressure.
#include <sph/boundary/boundary_treatment.hpp>

namespace sph {

/// Adds the spring's acceleration to ctx.acceleration of the fluid and its reaction to
/// ctx.wall_force of the boundary's members, in the members' order whatever the thread count
/// (detail::add_member_forces).
template <int D>
void add_contact_spring(StageContext<D>& ctx);

}  // namespace sph
