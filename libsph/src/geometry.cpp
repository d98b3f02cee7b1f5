#include <sph/geometry.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

template <int D>
Real box_distance(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  const Vec<D> c = (lo + hi) / 2, half = (hi - lo) / 2;
  const Vec<D> q = (p - c).cwiseAbs() - half;
  const Real outside = q.cwiseMax(Real(0)).norm();
  const Real inside = std::min(q.maxCoeff(), Real(0));
  return outside + inside;
}

bool polygon_contains(const Polygon& poly, const Vec<2>& p) {
  bool in = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const Real xc = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < xc) in = !in;
    }
  }
  return in;
}

Real polygon_distance(const Vec<2>& p, const Polygon& poly) {
  Real best = std::numeric_limits<Real>::max();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[(i + 1) % n];
    const Vec<2> ab = b - a;
    const Real t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), Real(0), Real(1));
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return polygon_contains(poly, p) ? -best : best;
}

template <int D>
SolidGeometry<D> box_tank(const Vec<D>& lo, const Vec<D>& hi, Real thickness) {
  SolidGeometry<D> s;
  s.signed_distance = [lo, hi](const Vec<D>& p) { return box_distance<D>(p, lo, hi); };
  s.lo = lo - Vec<D>::Constant(thickness);
  s.hi = hi + Vec<D>::Constant(thickness);
  if constexpr (D == 2)
    s.outlines.push_back({lo, Vec<2>(hi.x(), lo.y()), hi, Vec<2>(lo.x(), hi.y())});
  return s;
}

namespace {
void bounds(const Polygon& poly, Vec<2>& lo, Vec<2>& hi) {
  lo = hi = poly.front();
  for (const auto& v : poly) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}
}  // namespace

SolidGeometry<2> polygon_tank(const Polygon& poly, Real thickness) {
  SolidGeometry<2> s;
  s.signed_distance = [poly](const Vec<2>& p) { return polygon_distance(p, poly); };
  bounds(poly, s.lo, s.hi);
  s.lo -= Vec<2>::Constant(thickness);
  s.hi += Vec<2>::Constant(thickness);
  s.outlines.push_back(poly);
  return s;
}

SolidGeometry<2> polygon_solid(const Polygon& poly) {
  SolidGeometry<2> s;
  s.signed_distance = [poly](const Vec<2>& p) { return -polygon_distance(p, poly); };
  bounds(poly, s.lo, s.hi);
  s.outlines.push_back(poly);
  return s;
}

SolidGeometry<2> circle_solid(const Vec<2>& centre, Real radius, Real spacing) {
  SolidGeometry<2> s;
  s.signed_distance = [centre, radius](const Vec<2>& p) { return radius - (p - centre).norm(); };
  s.lo = centre - Vec<2>::Constant(radius);
  s.hi = centre + Vec<2>::Constant(radius);
  const double pi = std::acos(-1.0);
  const int n = std::max(16, static_cast<int>(std::lround(2 * pi * double(radius) / double(spacing))));
  Polygon outline(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n;
    outline[static_cast<std::size_t>(k)] = centre + radius * Vec<2>(Real(std::cos(a)), Real(std::sin(a)));
  }
  s.outlines.push_back(std::move(outline));
  return s;
}

template <int D>
std::vector<Vec<D>> lattice_points(const Vec<D>& lo, const Vec<D>& hi, Real dx,
                                   const std::function<bool(const Vec<D>&)>& keep) {
  Eigen::Matrix<long, D, 1> k0, k1;
  for (int d = 0; d < D; ++d) {
    // Smallest and largest k with lo <= (k + 1/2) dx <= hi (a tolerance keeps points on the edge).
    const double tol = 1e-9 * double(dx);
    k0[d] = static_cast<long>(std::ceil((double(lo[d]) - tol) / double(dx) - 0.5));
    k1[d] = static_cast<long>(std::floor((double(hi[d]) + tol) / double(dx) - 0.5));
  }
  std::vector<Vec<D>> out;
  Eigen::Matrix<long, D, 1> k = k0;
  if ((k1.array() < k0.array()).any()) return out;
  while (true) {
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = Real((double(k[d]) + 0.5) * double(dx));
    if (keep(p)) out.push_back(p);
    int d = 0;
    while (d < D && ++k[d] > k1[d]) {
      k[d] = k0[d];
      ++d;
    }
    if (d == D) break;
  }
  return out;
}

template <int D>
Vec<D> surface_normal(const SolidGeometry<D>& solid, const Vec<D>& p, Real eps) {
  Vec<D> g;
  for (int d = 0; d < D; ++d) {
    Vec<D> e = Vec<D>::Zero();
    e[d] = eps;
    g[d] = solid.signed_distance(p + e) - solid.signed_distance(p - e);
  }
  const Real n = g.norm();
  return n > 0 ? Vec<D>(-g / n) : Vec<D>(Vec<D>::Zero());
}

template <int D>
std::size_t fill_box(ParticleSet<D>& particles, const Settings<D>& settings, const Vec<D>& lo,
                     const Vec<D>& hi, const std::vector<const SolidGeometry<D>*>& solids) {
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * settings.particle_volume();
  // The global lattice (k + 1/2) dx: for a box on whole multiples of dx these are the points of
  // [lo, hi] anyway; otherwise the last one could sit on the face itself, half a spacing from a
  // wall's first particle layer (found by water at rest filled to a 3.22 m wall at dx = 0.04 m).
  const Vec<D> half = Vec<D>::Constant(Real(0.5) * settings.dx);
  const auto pts = lattice_points<D>(lo, hi, settings.dx, [&](const Vec<D>& p) {
    if (((p - half).array() < lo.array() - Real(1e-3) * settings.dx).any() ||
        ((p + half).array() > hi.array() + Real(1e-3) * settings.dx).any())
      return false;
    for (const auto* s : solids)
      if (s->signed_distance(p) > 0) return false;
    return true;
  });
  for (const auto& p : pts) particles.add(p, Vec<D>::Zero(), rho0, mass, Kind::fluid);
  return pts.size();
}

template <int D>
std::size_t fill_box_fitted(ParticleSet<D>& particles, const Settings<D>& settings, const Vec<D>& lo,
                            const Vec<D>& hi, const std::vector<const SolidGeometry<D>*>& solids) {
  const double dx = double(settings.dx);
  Eigen::Matrix<long, D, 1> n;
  Eigen::Matrix<double, D, 1> spacing;
  double cell = 1;
  for (int d = 0; d < D; ++d) {
    const double extent = double(hi[d]) - double(lo[d]);
    if (!(extent > 0)) return 0;
    n[d] = std::max(1L, std::lround(extent / dx));
    spacing[d] = extent / double(n[d]);
    cell *= spacing[d];
  }
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * Real(cell);
  std::size_t added = 0;
  Eigen::Matrix<long, D, 1> k = Eigen::Matrix<long, D, 1>::Zero();
  while (true) {
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = Real(double(lo[d]) + (double(k[d]) + 0.5) * spacing[d]);
    bool keep = true;
    for (const auto* s : solids)
      if (s->signed_distance(p) > 0) keep = false;
    if (keep) {
      particles.add(p, Vec<D>::Zero(), rho0, mass, Kind::fluid);
      ++added;
    }
    // x fastest, as lattice_points.
    int d = 0;
    while (d < D && ++k[d] >= n[d]) {
      k[d] = 0;
      ++d;
    }
    if (d == D) break;
  }
  return added;
}

std::size_t fill_box_hexagonal(ParticleSet<2>& particles, const Settings<2>& settings, const Vec<2>& lo,
                               const Vec<2>& hi) {
  const double dx = double(settings.dx), width = double(hi.x() - lo.x()), height = double(hi.y() - lo.y());
  if (!(width > 0) || !(height > 0)) return 0;
  // The close packing of area dx^2 per particle: neighbour distance a with (sqrt(3)/2) a^2 = dx^2,
  // rows sqrt(3)/2 a apart.
  const double a = dx * std::sqrt(2 / std::sqrt(3.0));
  const double row = std::sqrt(3.0) / 2 * a;
  const long rows = std::max(1L, std::lround(height / row));
  const long columns = std::max(1L, std::lround(width / a));
  const double dy = height / double(rows), ax = width / double(columns);
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * Real(ax * dy);
  std::size_t added = 0;
  for (long r = 0; r < rows; ++r) {
    const double shift = r % 2 == 0 ? 0.25 : 0.75;
    const double y = double(lo.y()) + (double(r) + 0.5) * dy;
    for (long k = 0; k < columns; ++k) {
      const Vec<2> p(Real(double(lo.x()) + (double(k) + shift) * ax), Real(y));
      particles.add(p, Vec<2>::Zero(), rho0, mass, Kind::fluid);
      ++added;
    }
  }
  return added;
}

std::size_t fill_polygon(ParticleSet<2>& particles, const Settings<2>& settings, const Polygon& region,
                         const std::vector<const SolidGeometry<2>*>& solids) {
  Vec<2> lo, hi;
  bounds(region, lo, hi);
  const Real rho0 = settings.eos.rho0;
  const Real mass = rho0 * settings.particle_volume();
  const auto pts = lattice_points<2>(lo, hi, settings.dx, [&](const Vec<2>& p) {
    if (!polygon_contains(region, p)) return false;
    for (const auto* s : solids)
      if (s->signed_distance(p) > 0) return false;
    return true;
  });
  for (const auto& p : pts) particles.add(p, Vec<2>::Zero(), rho0, mass, Kind::fluid);
  return pts.size();
}

std::vector<OutlinePoint> outline_points(const Polygon& poly, Real spacing) {
  const std::size_t n = poly.size();
  // Orientation: positive signed area means counter-clockwise, whose outward normal of edge
  // (a -> b) is (dy, -dx) / length.
  Real area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[(i + 1) % n];
    area2 += a.x() * b.y() - b.x() * a.y();
  }
  const Real sign = area2 > 0 ? 1 : -1;
  auto edge_normal = [&](std::size_t i) {
    const Vec<2> t = (poly[(i + 1) % n] - poly[i]).normalized();
    return Vec<2>(sign * t.y(), -sign * t.x());
  };
  std::vector<OutlinePoint> out;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec<2>& a = poly[i];
    const Vec<2>& b = poly[(i + 1) % n];
    const Vec<2> ne = edge_normal(i);
    const Vec<2> nv = (edge_normal((i + n - 1) % n) + ne).normalized();
    out.push_back({a, nv});
    const auto parts = static_cast<int>(std::ceil((b - a).norm() / spacing - 1e-9));
    for (int k = 1; k < parts; ++k) out.push_back({a + (b - a) * (Real(k) / Real(parts)), ne});
  }
  return out;
}

template <int D>
void set_hydrostatic(ParticleSet<D>& particles, const Settings<D>& settings, Real surface_height) {
  const Real g = settings.gravity.norm();
  const Vec<D> up = g > 0 ? Vec<D>(-settings.gravity / g) : Vec<D>(Vec<D>::Unit(D - 1));
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] != Kind::fluid) continue;
    const Real depth = surface_height - particles.x[i].dot(up);
    const Real p = depth > 0 ? settings.eos.rho0 * g * depth : Real(0);
    particles.p[i] = p;
    particles.rho[i] = settings.eos.density(p);
  }
}

#define SPH_INSTANTIATE(D)                                                                         \
  template Real box_distance<D>(const Vec<D>&, const Vec<D>&, const Vec<D>&);                      \
  template SolidGeometry<D> box_tank<D>(const Vec<D>&, const Vec<D>&, Real);                       \
  template std::vector<Vec<D>> lattice_points<D>(const Vec<D>&, const Vec<D>&, Real,               \
                                                 const std::function<bool(const Vec<D>&)>&);       \
  template Vec<D> surface_normal<D>(const SolidGeometry<D>&, const Vec<D>&, Real);                 \
  template std::size_t fill_box<D>(ParticleSet<D>&, const Settings<D>&, const Vec<D>&,             \
                                   const Vec<D>&, const std::vector<const SolidGeometry<D>*>&);    \
  template std::size_t fill_box_fitted<D>(ParticleSet<D>&, const Settings<D>&, const Vec<D>&,      \
                                          const Vec<D>&, const std::vector<const SolidGeometry<D>*>&); \
  template void set_hydrostatic<D>(ParticleSet<D>&, const Settings<D>&, Real);
SPH_INSTANTIATE(2)
SPH_INSTANTIATE(3)
#undef SPH_INSTANTIATE

}  // namespace sph
