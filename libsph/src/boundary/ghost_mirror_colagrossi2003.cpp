#include <sph/boundary/ghost_mirror_colagrossi2003.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/boundary/detail/solid_layout.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph {

template <int D>
void GhostMirrorBoundary<D>::lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                                           std::int32_t body, ParticleSet<D>& particles) {
  if constexpr (D != 2) {
    throw std::invalid_argument("ghost_mirror mirrors across the straight edges of 2D outlines; it has no 3D form yet");
  } else {
    if (solid.outlines.empty() || !solid.signed_distance)
      throw std::invalid_argument("ghost_mirror needs a solid with outlines (box_tank, polygon_tank, polygon_solid)");
    solid_ = solid;
    walls_.clear();
    corners_.clear();
    for (const auto& poly : solid.outlines) {
      const std::size_t n = poly.size(), first = walls_.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Vec<2> a = poly[k], b = poly[(k + 1) % n];
        const Real length = (b - a).norm();
        if (!(length > 0)) continue;
        Wall w{a, (b - a) / length, Vec<2>::Zero(), length};
        Vec<2> nrm(-w.t.y(), w.t.x());
        // Into the fluid: the side where the solid's signed distance decreases.
        const Vec<2> mid = (a + b) / 2;
        const Real probe = Real(1e-3) * length;
        if (solid.signed_distance(mid + probe * nrm) > solid.signed_distance(mid - probe * nrm)) nrm = -nrm;
        w.n = nrm;
        walls_.push_back(w);
      }
      // Consecutive walls meeting at a right angle (the last meets the first).
      const std::size_t m = walls_.size() - first;
      for (std::size_t k = 0; k < m; ++k) {
        const int w1 = int(first + k), w2 = int(first + (k + 1) % m);
        if (std::abs(walls_[w1].n.dot(walls_[w2].n)) < Real(1e-6)) corners_.emplace_back(w1, w2);
      }
    }
    // The pool. What a wall can need: the fluid lattice sites within its reach (2h and half the
    // list's skin, see the header) on the fluid side (at rest density), plus a block of that reach
    // squared per right-angle corner, with a quarter to spare for compression and clustering. The
    // slots are laid on the solid's lattice of the support depth, in as many copies as that
    // takes, copy c shifted by c dx / copies along the diagonal so that idle slots do not coincide.
    const Real depth = support_layers(settings) * settings.dx, support = 2 * settings.h();
    const Real reach = support + margin(settings);
    const Vec<2> pad = Vec<2>::Constant(reach + 2 * settings.dx);
    const auto band = lattice_points<2>(solid.lo - pad, solid.hi + pad, settings.dx, [&](const Vec<2>& p) {
      const Real d = solid.signed_distance(p);
      return d <= 0 && d > -reach;
    });
    const Real block = std::ceil(reach / settings.dx);
    const auto needed = static_cast<std::size_t>(
        std::ceil(Real(1.25) * (Real(band.size()) + Real(corners_.size()) * block * block)));
    const auto sites = lattice_points<2>(solid.lo - pad, solid.hi + pad, settings.dx, [&](const Vec<2>& p) {
      const Real d = solid.signed_distance(p);
      return d > 0 && d <= depth;
    });
    if (sites.empty()) throw std::invalid_argument("ghost_mirror: the solid has no lattice site to hold its ghosts");
    const std::size_t copies = std::max<std::size_t>(1, (needed + sites.size() - 1) / sites.size());
    const std::size_t start = particles.size();
    const Real rho0 = settings.eos.rho0;
    for (std::size_t c = 0; c < copies; ++c) {
      const Vec<2> shift = Vec<2>::Constant(settings.dx * Real(c) / Real(copies));
      for (const auto& p : sites)
        particles.add(p + shift, Vec<2>::Zero(), rho0, 0, Kind::ghost, body,
                      surface_normal(solid, p, Real(0.01) * settings.dx));
    }
    for (std::size_t i = start; i < particles.size(); ++i) particles.m[i] = 0;
  }
}

template <int D>
std::vector<typename GhostMirrorBoundary<D>::Wall> GhostMirrorBoundary<D>::current_walls(
    const StageContext<D>& ctx) const {
  if (!ctx.pose) return walls_;
  const Mat<D> turn = ctx.pose->rotation * ctx.initial_pose->rotation.transpose();
  std::vector<Wall> now = walls_;
  for (auto& w : now) {
    w.a = ctx.pose->to_lab(ctx.initial_pose->to_body(w.a));
    w.t = turn * w.t;
    w.n = turn * w.n;
  }
  return now;
}

template <int D>
Vec<D> GhostMirrorBoundary<D>::image_position(const std::vector<Wall>& walls, const Image& image,
                                              const Vec<D>& x) const {
  // x_g = 2 x_w - x_i with x_w the foot of x on the wall (eq 12); twice for a corner.
  const Wall& w1 = walls[image.first];
  Vec<D> g = x - 2 * (x - w1.a).dot(w1.n) * w1.n;
  if (image.second >= 0) {
    const Wall& w2 = walls[image.second];
    g -= 2 * (g - w2.a).dot(w2.n) * w2.n;
  }
  return g;
}

template <int D>
bool GhostMirrorBoundary<D>::inside_solid(const StageContext<D>& ctx, const Vec<D>& x) const {
  const Vec<D> laid = ctx.pose ? ctx.initial_pose->to_lab(ctx.pose->to_body(x)) : x;
  return solid_.signed_distance(laid) > 0;
}

template <int D>
bool GhostMirrorBoundary<D>::near_wall(const Wall& w, const Vec<D>& x, Real reach, Real overhang) const {
  const Vec<D> r = x - w.a;
  const Real d = r.dot(w.n), s = r.dot(w.t);
  return d > -overhang && d < reach && s >= -overhang && s <= w.length + overhang;
}

template <int D>
bool GhostMirrorBoundary<D>::near_corner(const Wall& w1, const Wall& w2, const Vec<D>& x, Real reach,
                                         Real overhang) const {
  const Real d1 = (x - w1.a).dot(w1.n), d2 = (x - w2.a).dot(w2.n);
  return d1 > -overhang && d1 < reach && d2 > -overhang && d2 < reach;
}

template <int D>
Real GhostMirrorBoundary<D>::margin(const Settings<D>& settings) {
  // Half the list's skin: how far a particle moves before the list is rebuilt (see the header).
  return Real(0.5) * std::max(settings.neighbour_skin, Real(0)) * 2 * settings.h();
}

template <int D>
void GhostMirrorBoundary<D>::before_neighbour_search(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const Real support = 2 * ctx.settings.h(), m = margin(ctx.settings);
  const auto walls = current_walls(ctx);
  images_.clear();
  // Every image that may hold eq (12)'s condition before the next search (header): within the
  // support and the margin of a wall, on either side of it by the margin, its foot on the wall
  // extended by the margin; whether it does is decided at each stage (update_virtual).
  // Each thread over its range of the particles (the step's split), its images then appended in
  // thread order: the list is in particle order for any number of threads.
  thread_images_.resize(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
  {
    auto& mine = thread_images_[static_cast<std::size_t>(omp_get_thread_num())];
    mine.clear();
    for (auto [i, end] = ctx.particle_split.range(P.size()); i < end; ++i) {
      if (P.kind[i] != Kind::fluid) continue;
      const auto fi = static_cast<std::uint32_t>(i);
      for (int k = 0; k < int(walls.size()); ++k)
        if (near_wall(walls[k], P.x[i], support + m, m)) mine.push_back(Image{fi, k, -1});
      for (const auto& [w1, w2] : corners_)
        if (near_corner(walls[w1], walls[w2], P.x[i], support + m, m)) mine.push_back(Image{fi, w1, w2});
    }
  }
  for (const auto& t : thread_images_) images_.insert(images_.end(), t.begin(), t.end());
  const auto& members = ctx.members;
  if (images_.size() > members.size())
    throw std::runtime_error("ghost_mirror on boundary " + std::to_string(members.empty() ? -1 : P.body[members[0]]) +
                             ": " + std::to_string(images_.size()) + " fluid particles need mirror images, " +
                             std::to_string(members.size()) + " slots");
  active_.assign(images_.size(), 0);
  for (std::size_t k = 0; k < members.size(); ++k) {
    const std::uint32_t j = members[k];
    if (k < images_.size()) {
      P.x[j] = image_position(walls, images_[k], P.x[images_[k].fluid]);
    } else {
      // Idle slot: inert where it is.
      P.m[j] = 0;
      P.rho[j] = ctx.settings.eos.rho0;
      P.p[j] = 0;
      P.v[j].setZero();
    }
  }
}

template <int D>
void GhostMirrorBoundary<D>::update_virtual(StageContext<D>& ctx) {
  auto& P = ctx.particles;
  const auto walls = current_walls(ctx);
  const auto& members = ctx.members;
  const std::size_t n = std::min(images_.size(), members.size());
  const Real support = 2 * ctx.settings.h();
  active_.resize(images_.size(), 0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t j = members[k];
    const Image& image = images_[k];
    const std::uint32_t i = image.fluid;
    const Vec<D> g = image_position(walls, image, P.x[i]);
    P.x[j] = g;  // where it is, active or not: it follows its fluid particle for the list's skin
    // Eq (12)'s condition now: within 2h of the wall (both walls for a corner), on its fluid side,
    // the foot on the wall, the image inside the solid.
    const bool near = image.second < 0 ? near_wall(walls[image.first], P.x[i], support, 0)
                                       : near_corner(walls[image.first], walls[image.second], P.x[i], support, 0);
    active_[k] = near && inside_solid(ctx, g);
    if (!active_[k]) {
      P.m[j] = 0;
      P.rho[j] = ctx.settings.eos.rho0;
      P.p[j] = 0;
      P.v[j].setZero();
      P.v_wall[j].setZero();
      continue;
    }
    const Vec<D> vw = ctx.pose ? ctx.pose->velocity_at(g) : Vec<D>(Vec<D>::Zero());
    // Eq (12) relative to the wall: free slip reverses the normal part across each wall of the
    // image, no slip the whole relative velocity.
    Vec<D> u = P.v[i] - vw;
    if (no_slip_) {
      u = -u;
    } else {
      u -= 2 * u.dot(walls[image.first].n) * walls[image.first].n;
      if (image.second >= 0) u -= 2 * u.dot(walls[image.second].n) * walls[image.second].n;
    }
    Vec<D> nrm = walls[image.first].n;
    if (image.second >= 0) nrm = (nrm + walls[image.second].n).normalized();
    P.v_wall[j] = vw;
    P.v[j] = vw + u;
    // Pressure: the mirror's p_g = p_i would impose dp/dn = 0 at the wall, which is wrong under
    // gravity. The normal momentum equation at the wall gives dp/dn = rho (g - a_w) . n (Adami et
    // al. 2012, eq 27, for one fluid neighbour): p_g = p_i + rho_i (g - a_w) . (x_g - x_i), the
    // hydrostatic difference across the mirror (2 rho g d under a floor, none beside a vertical
    // wall). Never below zero: as in the other treatments a wall does not pull fluid (a drop or a
    // splash in tension would otherwise be drawn to its own image and through the wall).
    const Vec<D> a_wall = ctx.pose ? ctx.pose->acceleration_at(g) : Vec<D>(Vec<D>::Zero());
    P.p[j] = std::max(Real(0), P.p[i] + P.rho[i] * (ctx.settings.gravity - a_wall).dot(g - P.x[i]));
    P.rho[j] = ctx.settings.eos.density(P.p[j]);
    P.m[j] = P.m[i];
    P.normal[j] = nrm;
  }
}

template <int D>
void GhostMirrorBoundary<D>::add_fluid_forces(StageContext<D>& ctx) {
  if (!image_contact_) return;
  auto& P = ctx.particles;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const auto& members = ctx.members;
  const std::size_t n = std::min(images_.size(), members.size());
  // In slot order on one thread: a fluid particle may have two or three images (a corner), and
  // the sum over them is then the same for any thread count. The images near enough are few.
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t j = members[k];
    const std::uint32_t i = images_[k].fluid;
    if (images_[k].second >= 0 || !active_[k]) continue;  // a corner's double image lies along the diagonal
    const Vec<D> xij = P.x[i] - P.x[j];
    const Real factor = liu2012::contact_factor(xij.norm(), c0, dd, h);
    if (factor == 0) continue;
    const Vec<D> a = factor * xij;
    ctx.acceleration[i] += a;
    if (ctx.halo.empty() || !ctx.halo[i]) ctx.wall_force[j] -= P.m[i] * a;  // a copy's reaction is its owner's
  }
}

template class GhostMirrorBoundary<2>;
template class GhostMirrorBoundary<3>;

}  // namespace sph
