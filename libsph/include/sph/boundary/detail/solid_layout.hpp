#pragma once
/// How treatments lay their virtual particles in a solid (wall or body), on the case's lattice
/// (points at (k + 1/2) dx) or on the solid's surface.
#include <sph/geometry.hpp>

namespace sph {

/// Number of lattice layers that give a fluid particle at the wall a full kernel support:
/// ceil(2h / dx).
template <int D>
int support_layers(const Settings<D>& settings);

/// Adds particles of the solid whose depth (signed distance) lies in (min_depth, max_depth], as
/// particles of the given kind (density rho0, mass rho0 dx^D, at rest, normal from the signed
/// distance), in the lattice's order. They are lattice points, except that in 2D, when the layer
/// includes depth dx/2 and the solid has outlines, the band (0, dx] is one row laid along the
/// outline at depth dx/2, spaced at most dx (lay_surface_line's row), so that a face at an angle
/// to the lattice gets the row a lattice-aligned face has. Returns the number added.
template <int D>
std::size_t lay_lattice_layer(const SolidGeometry<D>& solid, const Settings<D>& settings, Real min_depth,
                              Real max_depth, Kind kind, std::int32_t body, ParticleSet<D>& particles);

/// Adds particles on the solid's surface moved `depth` into the solid, spaced at most dx along
/// it, every corner included: in 2D on the solid's outlines (miter offset, so straight faces stay
/// straight and sharp edges stay sharp; at an acute corner of the solid, whose miter point lies
/// far from the corner, a spur of particles along the bisector reaches to `depth` from the
/// corner); in 3D, or without outlines, the lattice layer (depth - dx/2, depth + dx/2]. Returns
/// the number added.
template <int D>
std::size_t lay_surface_line(const SolidGeometry<D>& solid, const Settings<D>& settings, Real depth, Kind kind,
                             std::int32_t body, ParticleSet<D>& particles);

}  // namespace sph
