#include <sph/boundary/detail/surface_contact.hpp>
#include <sph/boundary/detail/contact_spring.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/geometry.hpp>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace sph {

template <int D>
void add_surface_contact(StageContext<D>& ctx) {
  const auto& P = ctx.particles;
  const SolidGeometry<D>* solid = ctx.solid;
  if (!solid || !solid->signed_distance || ctx.members.empty()) return;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const std::int32_t body = P.body[ctx.members[0]];
  // The depth inside the solid where it is now: a body's solid is the one laid at its initial
  // pose (Boundary::depth_of).
  const RigidPose<D>* pose = ctx.pose;
  const RigidPose<D>* initial = ctx.initial_pose;
  auto depth = [&](const Vec<D>& x) {
    return solid->signed_distance(pose ? initial->to_lab(pose->to_body(x)) : x);
  };
  // The gradient by central differences, a step far below dx and far above round-off.
  const Real eps = Real(1e-4) * dd;
  // The law's spacing is the gap between a particle at rest and the surface, dx/2, so that it is
  // zero at rest and unbounded at the surface. At the surface and inside it is taken at a
  // fiftieth of dx (a particle put inside is pushed out, not held).
  const Real gap = dd / 2, r_min = Real(0.02) * dd;
  struct Term {
    std::uint32_t i, w;
    Vec<D> a;
  };
  const std::size_t n = P.size();
  const int threads = omp_get_max_threads();
  static thread_local std::vector<std::vector<Term>> lists;
  lists.resize(static_cast<std::size_t>(threads));
  auto* const terms = lists.data();
#pragma omp parallel
  {
    auto& mine = terms[omp_get_thread_num()];
    mine.clear();
    for (auto [i, end] = ctx.particle_split.range(n); i < end; ++i) {
      if (P.kind[i] != Kind::fluid) continue;
      const Vec<D> xi = P.x[i];
      const Real d = -depth(xi);  // the distance outside the surface
      if (!(d < gap)) continue;
      Vec<D> normal;
      for (int k = 0; k < D; ++k) {
        Vec<D> e = Vec<D>::Zero();
        e[k] = eps;
        normal[k] = (depth(xi - e) - depth(xi + e)) / (2 * eps);
      }
      const Real length = normal.norm();
      if (!(length > 0)) continue;
      normal /= length;
      // The member nearest to i carries the reaction (ties to the lower index).
      std::uint32_t w = std::numeric_limits<std::uint32_t>::max();
      Real best = std::numeric_limits<Real>::max();
      for (std::uint32_t j : ctx.neighbours.neighbours(i)) {
        if (P.kind[j] == Kind::fluid || P.body[j] != body) continue;
        const Real r2 = (xi - P.x[j]).squaredNorm();
        if (r2 < best || (r2 == best && j < w)) {
          best = r2;
          w = j;
        }
      }
      if (w == std::numeric_limits<std::uint32_t>::max()) continue;
      const Real r = std::max(d, r_min);
      const Vec<D> a = (liu2012::contact_factor(r, c0, gap, h) * r) * normal;
      ctx.acceleration[i] += a;
      mine.push_back({static_cast<std::uint32_t>(i), w, a});
    }
  }
  // The reactions in the fluid's order (the threads' ranges are in order), on one thread. Over
  // several ranks the rank that owns the member takes the reaction, from its own fluid and its
  // halo's alike, as for the pair forces (detail::add_member_forces): a member's load is summed
  // on its own rank only.
  for (int t = 0; t < threads; ++t)
    for (const Term& term : terms[t])
      if (ctx.halo.empty() || !ctx.halo[term.w]) ctx.wall_force[term.w] -= P.m[term.i] * term.a;
}

template <int D>
void add_wall_contact(StageContext<D>& ctx, WallContact contact) {
  if (contact == WallContact::off) return;
  if (contact == WallContact::surface && ctx.solid && ctx.solid->signed_distance) add_surface_contact(ctx);
  else add_contact_spring(ctx);
}

template void add_wall_contact<2>(StageContext<2>&, WallContact);
template void add_wall_contact<3>(StageContext<3>&, WallContact);
template void add_surface_contact<2>(StageContext<2>&);
template void add_surface_contact<3>(StageContext<3>&);

}  // namespace sph
