#pragma once
/// Geometry helpers: one lattice for the whole case (points at (k + 1/2) dx from the origin, so a
/// wall on a multiple of dx lies midway between fluid and wall particles), signed distances of
/// boxes and polygons, fluid filling, and particles laid exactly on a polygon's outline.
#include <sph/particles.hpp>
#include <sph/settings.hpp>

#include <functional>
#include <vector>

namespace sph {

using Polygon = std::vector<Vec<2>>;  ///< closed polygon, vertices in order (either orientation)

/// A solid (wall or body): the signed distance to its surface, positive inside the solid, and the
/// box in which its particles are laid. `outlines` are the solid's surface as closed 2D polygons
/// (2D only; used by treatments that put particles exactly on the surface).
template <int D>
struct SolidGeometry {
  std::function<Real(const Vec<D>&)> signed_distance;
  Vec<D> lo, hi;
  std::vector<Polygon> outlines;
};

/// Signed distance to the box [lo, hi]: negative inside.
template <int D>
Real box_distance(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi);

/// Signed distance to a closed polygon: negative inside.
Real polygon_distance(const Vec<2>& p, const Polygon& poly);
bool polygon_contains(const Polygon& poly, const Vec<2>& p);

/// A closed box tank [lo, hi]: the solid is the shell of the given thickness around it.
template <int D>
SolidGeometry<D> box_tank(const Vec<D>& lo, const Vec<D>& hi, Real thickness);
/// A tank whose inside is the polygon: the solid is a shell of the given thickness outside it.
SolidGeometry<2> polygon_tank(const Polygon& poly, Real thickness);
/// A solid obstacle or body filling the polygon.
SolidGeometry<2> polygon_solid(const Polygon& poly);

/// A solid disc (a cylinder in 2D) of the given centre and radius: exact signed distance, and an
/// outline polygon of about one vertex per `spacing` of circumference (at least 16) for the
/// treatments that lay particles on the surface.
SolidGeometry<2> circle_solid(const Vec<2>& centre, Real radius, Real spacing);

/// Lattice points (k + 1/2) dx inside [lo, hi] for which keep(point) is true, x fastest.
template <int D>
std::vector<Vec<D>> lattice_points(const Vec<D>& lo, const Vec<D>& hi, Real dx,
                                   const std::function<bool(const Vec<D>&)>& keep);

/// Unit normal of the solid's surface near p, pointing out of the solid (into the fluid): minus
/// the gradient of the signed distance (central differences of step eps).
template <int D>
Vec<D> surface_normal(const SolidGeometry<D>& solid, const Vec<D>& p, Real eps);

/// Adds fluid particles on the lattice inside the box [lo, hi] (at rest, density rho0, mass
/// rho0 dx^D) that lie outside every solid. Each particle stands for the cell of side dx around
/// it, so only points whose whole cell lies in the box are kept: when hi - lo is not a whole
/// number of dx, no particle is laid on the box's face (where a wall or the free surface is).
/// Returns the number added.
template <int D>
std::size_t fill_box(ParticleSet<D>& particles, const Settings<D>& settings, const Vec<D>& lo,
                     const Vec<D>& hi, const std::vector<const SolidGeometry<D>*>& solids = {});
/// Fluid particles filling the box [lo, hi] with whole layers along every axis: n_d =
/// max(1, round((hi_d - lo_d) / dx)) layers at spacing s_d = (hi_d - lo_d) / n_d, the first half a
/// spacing from lo, each particle of mass rho0 times its cell (the product of the spacings),
/// those inside a solid left out. Each spacing is within dx / (2 n_d) of dx, and the particles'
/// volume is the box's, where fill_box's lattice rounds every face to a multiple of dx (a volume
/// error of up to dx / 2 per face). A face that lies on a wall on the lattice keeps its first
/// layer (s_d + dx) / 2 from the wall's first layer, about dx as with fill_box. Returns the number
/// added.
template <int D>
std::size_t fill_box_fitted(ParticleSet<D>& particles, const Settings<D>& settings, const Vec<D>& lo,
                            const Vec<D>& hi, const std::vector<const SolidGeometry<D>*>& solids = {});
/// Fluid particles on a hexagonal (triangular) lattice filling the box [lo, hi] (2D), at the
/// number density of the square lattice of spacing dx: rows about dx (sqrt(3)/2)^(1/2) = 0.931 dx
/// apart, about 1.075 dx between neighbours in a row, every other row shifted by half of that.
/// Both spacings are stretched (by less than half a row or column over the box) so that whole
/// rows and columns fill the box, and each particle's mass is rho0 times its cell, row spacing
/// by column spacing. Rows sit at a quarter column from the box's sides, alternately left and
/// right, so the two sides see the same rows. The square lattice is not the fluid's resting
/// arrangement: in water at rest its particles slide, over seconds, into this close packing (six
/// neighbours at about 1.07 dx), and the energy of that change does not damp away quickly;
/// water laid this way starts from the packing it would reach. Returns the number added.
std::size_t fill_box_hexagonal(ParticleSet<2>& particles, const Settings<2>& settings, const Vec<2>& lo,
                               const Vec<2>& hi);
/// The same for a polygonal fluid region (2D).
std::size_t fill_polygon(ParticleSet<2>& particles, const Settings<2>& settings, const Polygon& region,
                         const std::vector<const SolidGeometry<2>*>& solids = {});

/// Points exactly on the polygon's outline, every vertex included, each edge divided into
/// ceil(length / spacing) equal parts (so no gap exceeds the spacing, at sharp edges too), with
/// the unit normal pointing away from the polygon's inside (vertices: the normalised mean of the
/// two edge normals).
struct OutlinePoint {
  Vec<2> x;
  Vec<2> outward_normal;
};
std::vector<OutlinePoint> outline_points(const Polygon& poly, Real spacing);

/// Sets a hydrostatic initial state on the fluid: p = rho0 |g| (surface - height), density from
/// the EOS, where height is the coordinate along -g.
template <int D>
void set_hydrostatic(ParticleSet<D>& particles, const Settings<D>& settings, Real surface_height);

}  // namespace sph
