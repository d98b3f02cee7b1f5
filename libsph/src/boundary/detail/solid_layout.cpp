#include <sph/boundary/detail/solid_layout.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sph {

template <int D>
int support_layers(const Settings<D>& settings) {
  return static_cast<int>(std::ceil(2 * settings.h() / settings.dx - Real(1e-6)));
}

namespace {
std::vector<Vec<2>> offset_line_points(const Polygon& poly, const SolidGeometry<2>& solid, Real depth, Real spacing);

/// The nearest lattice point (k + 1/2) dx when x lies on it to round-off, else x: where a
/// solid's face runs along the lattice (every box tank), its first row laid along the face is
/// made of the very lattice points the rest of the layer has always used.
template <int D>
Vec<D> snap_to_lattice(const Vec<D>& x, Real dx) {
  Vec<D> q;
  for (int d = 0; d < D; ++d) {
    q[d] = Real((std::round(double(x[d]) / double(dx) - 0.5) + 0.5) * double(dx));
    if (std::abs(q[d] - x[d]) > Real(1e-6) * dx) return x;
  }
  return q;
}
}  // namespace

template <int D>
std::size_t lay_lattice_layer(const SolidGeometry<D>& solid, const Settings<D>& settings, Real min_depth,
                              Real max_depth, Kind kind, std::int32_t body, ParticleSet<D>& particles) {
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * settings.particle_volume();
  const Real dx = settings.dx;
  const Real pad = max_depth + dx;
  std::vector<Vec<D>> pts;
  Real lattice_from = min_depth;
  if constexpr (D == 2) {
    // The first row, the band of depth (0, dx], along the surface. On a face that runs along the
    // lattice the lattice's own row at dx/2 is that row; on any other face the lattice rows cut
    // the face at angles: on a 45-degree face one row lies on the face itself with its points
    // 1.41 dx apart, the next 0.71 dx deep, and a fluid particle driven down the face slipped
    // between two of the first (the obstacle's P1 face at dx = 0.01 m, docs/dam_break_obstacle.md).
    // Laid at depth dx/2, every dx along the outline (the same count per length as the lattice
    // band holds on average), the first row looks to the fluid as a lattice-aligned wall does,
    // whatever the face's angle; the lattice fills the layer from depth dx on.
    if (!solid.outlines.empty() && min_depth < dx / 2 && max_depth >= dx / 2) {
      for (const auto& outline : solid.outlines)
        for (const auto& x : offset_line_points(outline, solid, dx / 2, dx)) pts.push_back(snap_to_lattice<2>(x, dx));
      lattice_from = std::max(min_depth, dx);
    }
  }
  const auto lattice = lattice_points<D>(solid.lo - Vec<D>::Constant(pad), solid.hi + Vec<D>::Constant(pad), dx,
                                         [&](const Vec<D>& p) {
                                           const Real d = solid.signed_distance(p);
                                           return d > lattice_from && d <= max_depth;
                                         });
  pts.insert(pts.end(), lattice.begin(), lattice.end());
  // In the lattice's order (x fastest, then y, then z), so that a box tank gets its particles in
  // the same order as before the first row was laid along the surface, and the same sums.
  std::sort(pts.begin(), pts.end(), [](const Vec<D>& a, const Vec<D>& b) {
    for (int d = D - 1; d >= 0; --d)
      if (a[d] != b[d]) return a[d] < b[d];
    return false;
  });
  for (const auto& p : pts)
    particles.add(p, Vec<D>::Zero(), rho0, mass, kind, body, surface_normal(solid, p, Real(0.01) * dx));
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
