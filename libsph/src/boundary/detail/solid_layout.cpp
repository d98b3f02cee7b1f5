#include <sph/boundary/detail/solid_layout.hpp>

#include <cmath>
#include <vector>

namespace sph {

template <int D>
int support_layers(const Settings<D>& settings) {
  return static_cast<int>(std::ceil(2 * settings.h() / settings.dx - Real(1e-6)));
}

template <int D>
std::size_t lay_lattice_layer(const SolidGeometry<D>& solid, const Settings<D>& settings, Real min_depth,
                              Real max_depth, Kind kind, std::int32_t body, ParticleSet<D>& particles) {
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * settings.particle_volume();
  const Real pad = max_depth + settings.dx;
  const auto pts = lattice_points<D>(solid.lo - Vec<D>::Constant(pad), solid.hi + Vec<D>::Constant(pad), settings.dx,
                                     [&](const Vec<D>& p) {
                                       const Real d = solid.signed_distance(p);
                                       return d > min_depth && d <= max_depth;
                                     });
  for (const auto& p : pts)
    particles.add(p, Vec<D>::Zero(), rho0, mass, kind, body, surface_normal(solid, p, Real(0.01) * settings.dx));
  return pts.size();
}

namespace {

/// The line of a polygon moved `depth` into the solid, as points spaced at most `spacing` along it.
///
/// Every vertex moves along the miter of its two edges, to the point at distance `depth` from both
/// edges' lines, so straight faces stay straight and at depth `depth` all along. At a vertex where
/// the solid is acute (interior angle below 90 degrees, e.g. the 45-degree apex of a wedge) that
/// point lies depth / sin(angle / 2) from the vertex (2.6 depth at 45 degrees, 5.8 depth at 20), and
/// the tip of the solid between it and the vertex would carry no particle: a fluid particle could
/// reach the tip, and cut through it, feeling only the far miter point. There the line gets a spur
/// along the bisector from the miter point to the point `depth` from the vertex, so that the tip,
/// like every point of the surface, has a line particle within about `depth` of it.
std::vector<Vec<2>> offset_line_points(const Polygon& poly, const SolidGeometry<2>& solid, Real depth, Real spacing) {
  const std::size_t n = poly.size();
  std::vector<Vec<2>> normal(n);  // unit normal of edge k (k -> k+1), pointing into the solid
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<2> a = poly[k], b = poly[(k + 1) % n];
    const Vec<2> t = (b - a).normalized();
    Vec<2> nk(t.y(), -t.x());
    const Vec<2> mid = (a + b) / 2;
    const Real probe = Real(1e-3) * (b - a).norm();
    if (solid.signed_distance(mid + probe * nk) < solid.signed_distance(mid - probe * nk)) nk = -nk;
    normal[k] = nk;
  }
  Polygon line(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<2>& n1 = normal[(k + n - 1) % n];
    const Vec<2>& n2 = normal[k];
    // The point at distance depth from both edges' lines: depth (n1 + n2) / (1 + n1 . n2).
    line[k] = depth > 0 ? Vec<2>(poly[k] + depth * (n1 + n2) / (1 + n1.dot(n2))) : poly[k];
  }
  std::vector<Vec<2>> out;
  for (const auto& q : outline_points(line, spacing)) out.push_back(q.x);
  if (!(depth > 0)) return out;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<2>& n1 = normal[(k + n - 1) % n];
    const Vec<2>& n2 = normal[k];
    const Vec<2> t_out = (poly[(k + 1) % n] - poly[k]).normalized();
    // Convex for the solid (the next edge turns towards the solid) and acute (the inward normals
    // more than 90 degrees apart); a right angle (n1 . n2 = 0) keeps its miter, depth sqrt 2.
    const bool convex = n1.dot(t_out) > 0;
    const bool acute = n1.dot(n2) < -Real(1e-6);
    if (!(convex && acute)) continue;
    const Vec<2> tip = poly[k] + depth * (n1 + n2).normalized();
    const Vec<2> spur = tip - line[k];
    const auto parts = static_cast<int>(std::ceil(spur.norm() / spacing - Real(1e-9)));
    for (int j = 1; j <= parts; ++j) out.push_back(line[k] + spur * (Real(j) / Real(parts)));
  }
  return out;
}

}  // namespace

template <int D>
std::size_t lay_surface_line(const SolidGeometry<D>& solid, const Settings<D>& settings, Real depth, Kind kind,
                             std::int32_t body, ParticleSet<D>& particles) {
  if constexpr (D == 2) {
    if (!solid.outlines.empty()) {
      const Real rho0 = settings.eos.rho0;
      const Real mass = rho0 * settings.particle_volume();
      std::size_t added = 0;
      for (const auto& outline : solid.outlines)
        for (const auto& x : offset_line_points(outline, solid, depth, settings.dx)) {
          particles.add(x, Vec<2>::Zero(), rho0, mass, kind, body, surface_normal(solid, x, Real(0.01) * settings.dx));
          ++added;
        }
      return added;
    }
  }
  return lay_lattice_layer<D>(solid, settings, depth - settings.dx / 2, depth + settings.dx / 2, kind, body,
                              particles);
}

#define SPH_INSTANTIATE(D)                                                                                 \
  template int support_layers<D>(const Settings<D>&);                                                     \
  template std::size_t lay_lattice_layer<D>(const SolidGeometry<D>&, const Settings<D>&, Real, Real, Kind, \
                                            std::int32_t, ParticleSet<D>&);                                \
  template std::size_t lay_surface_line<D>(const SolidGeometry<D>&, const Settings<D>&, Real, Kind,       \
                                           std::int32_t, ParticleSet<D>&);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)
#undef SPH_INSTANTIATE

}  // namespace sph
