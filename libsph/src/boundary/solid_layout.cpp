#include <sph/boundary/solid_layout.hpp>

#include <cmath>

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

/// The polygon moved `depth` into the solid: every vertex along the miter of its two edges.
Polygon offset_into_solid(const Polygon& poly, const SolidGeometry<2>& solid, Real depth) {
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
  Polygon out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Vec<2>& n1 = normal[(k + n - 1) % n];
    const Vec<2>& n2 = normal[k];
    // The point at distance depth from both edges' lines: depth (n1 + n2) / (1 + n1 . n2).
    out[k] = poly[k] + depth * (n1 + n2) / (1 + n1.dot(n2));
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
      for (const auto& outline : solid.outlines) {
        const Polygon line = depth > 0 ? offset_into_solid(outline, solid, depth) : outline;
        for (const auto& q : outline_points(line, settings.dx)) {
          particles.add(q.x, Vec<2>::Zero(), rho0, mass, kind, body,
                        surface_normal(solid, q.x, Real(0.01) * settings.dx));
          ++added;
        }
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
