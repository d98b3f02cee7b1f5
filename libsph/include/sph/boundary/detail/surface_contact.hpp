#pragma once
/// The wall's surface contact (our addition, treatment option `wall_contact = "surface"`): the
/// contact form of Liu, Shao & Chang's soft repulsive force (their eq 15 less its value at dx,
/// liu2012::contact_factor) taken on the distance to the solid's own surface, along its normal,
/// instead of on the distance to each wall particle.
///
/// Why: the spring of each wall particle (contact_spring.hpp) is zero from dx on, and a fluid
/// particle at rest on a flat face stands dx from the wall particle below it, dx/2 from the face.
/// At a convex edge the nearest wall particle lies dx/sqrt(2) from the edge (dx sqrt(3)/2 from a
/// corner in 3D), so a particle that cuts across the edge enters the solid while still far from
/// every wall particle: the flow round the 3D dam break's box, drawn round its edges by the
/// fluid's tension, got in that way. Taken on the distance d outside the surface, with the gap
/// dx/2 between a particle at rest and the surface as the law's spacing, it is
///   a = contact_factor(r, c0, dx/2, h) r n,   r = max(d, dx/50),
/// zero for d >= dx/2 (a particle at rest on any face, edge or corner), unbounded as the particle
/// comes to the surface, and pushing out from inside; n is the surface's outward normal at the
/// particle (minus the signed distance's gradient), which turns smoothly round a convex edge, so
/// a particle sliding along a face feels nothing along it. On a flat face it is the spring of the
/// wall particle straight below.
///
/// The reaction -m_i a goes to the member nearest to the fluid particle, so a body's load stays
/// the exact reaction of what its solid does to the fluid.
#include <sph/boundary/boundary_treatment.hpp>

namespace sph {

/// Adds the contact's acceleration to ctx.acceleration of each fluid particle within dx/2 of the
/// solid's surface or inside it, and its reaction to ctx.wall_force of the nearest member, in the
/// fluid's order whatever the thread count. Needs ctx.solid->signed_distance; does nothing
/// without it.
template <int D>
void add_surface_contact(StageContext<D>& ctx);

/// The contact a treatment was given: the particles' spring, the surface contact, or none; the
/// surface contact falls back to the particles' spring for a solid without a signed distance.
template <int D>
void add_wall_contact(StageContext<D>& ctx, WallContact contact);

}  // namespace sph
