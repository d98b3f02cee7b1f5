#include <sph/boundary/coupled_dynamic_liu2012.hpp>
#include <sph/boundary/detail/member_forces.hpp>
#include <sph/boundary/detail/repulsive_force_liu2012.hpp>
#include <sph/boundary/detail/solid_layout.hpp>

namespace sph {

template <int D>
void CoupledDynamicBoundary<D>::lay_particles(const SolidGeometry<D>& solid, const Settings<D>& settings,
                                              std::int32_t body, ParticleSet<D>& particles) {
  const Real dx = settings.dx;
  const Real line = options_.repulsive_depth_dx * dx;
  lay_surface_line<D>(solid, settings, line, Kind::repulsive, body, particles);
  lay_lattice_layer<D>(solid, settings, line + dx / 2, support_layers(settings) * dx, Kind::ghost, body,
                       particles);
}

template <int D>
void CoupledDynamicBoundary<D>::interpolate_kind(StageContext<D>& ctx, Kind kind) {
  auto& P = ctx.particles;
  const auto& members = ctx.members;
  const std::int32_t body = members.empty() ? -1 : P.body[members[0]];
  const Real rho0 = ctx.settings.eos.rho0;
  const bool ghost = kind == Kind::ghost;
  const std::size_t n = members.size();
  // Each thread over the members among its own particles (FluidNeighbours' split, or one by the
  // members' own work where they do not lie among every thread's particles); each member is
  // written by one thread, so any split gives the same bits.
#pragma omp parallel
  for (auto [k, end] = ctx.fluid_neighbours.split().range(n); k < end; ++k) {
    const std::uint32_t i = members[k];
    if (P.kind[i] != kind) continue;
    // Repulsive particles read the fluid only; ghosts also this body's repulsive particles,
    // whose fields were interpolated just before (paper, section 4).
    auto accept = [&](std::uint32_t j) {
      return P.kind[j] == Kind::fluid || (ghost && P.kind[j] == Kind::repulsive && P.body[j] == body);
    };
    auto rho_of = [&](std::uint32_t j) { return P.rho[j]; };
    auto v_of = [&](std::uint32_t j) { return P.kind[j] == Kind::fluid ? P.v[j] : v_fluid_[j]; };
    const auto r = interpolate<D>(P, ctx.kernel, P.x[i], ctx.neighbours.neighbours(i), options_.interpolation,
                                  accept, rho_of, v_of);
    const Vec<D> vw = P.v_wall[i];
    if (r.count == 0 || !(r.rho > 0)) {
      P.rho[i] = rho0;
      v_fluid_[i] = vw;
      P.v[i] = vw;
    } else {
      // Never below rho0: a wall does not pull fluid towards itself (tension at a wall would
      // glue splashes to it, the same guard as the dynamic boundary's).
      P.rho[i] = std::max(r.rho, rho0);
      v_fluid_[i] = r.v;
      const Vec<D> u = r.v - vw;
      if (options_.slip == Slip::no_slip) {
        P.v[i] = vw - u;  // eq (20) about the wall's velocity
      } else {
        const Vec<D>& nrm = P.normal[i];
        P.v[i] = vw + u - 2 * u.dot(nrm) * nrm;
      }
    }
    if (options_.hydrostatic_pressure) {
      Real sw = 0, sp = 0;
      // g - a_v: on a moving body the fluid's momentum balance carried to the particle includes
      // the body's acceleration there (Adami et al. 2012, eq 27).
      const Vec<D> g = ctx.settings.gravity - (ctx.pose ? ctx.pose->acceleration_at(P.x[i]) : Vec<D>(Vec<D>::Zero()));
      for (std::uint32_t j : ctx.fluid_neighbours.of(k)) {
        const Vec<D> xvf = P.x[i] - P.x[j];
        const Real W = ctx.kernel.W(xvf.norm());
        if (W <= 0) continue;
        sw += W;
        sp += W * (ctx.settings.eos.pressure(P.rho[j]) + P.rho[j] * g.dot(xvf));
      }
      const Real pv = sw > 0 ? std::max(sp / sw, Real(0)) : Real(0);
      P.rho[i] = ctx.settings.eos.density(pv);
      P.p[i] = pv;
      continue;
    }
    P.p[i] = ctx.settings.eos.pressure(P.rho[i]);
  }
}

template <int D>
void CoupledDynamicBoundary<D>::update_virtual(StageContext<D>& ctx) {
  v_fluid_.resize(ctx.particles.size());
  interpolate_kind(ctx, Kind::repulsive);
  interpolate_kind(ctx, Kind::ghost);
}

template <int D>
void CoupledDynamicBoundary<D>::add_fluid_forces(StageContext<D>& ctx) {
  // The soft repulsive force (eq 15) from the repulsive particles on their fluid neighbours, in
  // member order whatever the thread count (detail::add_member_forces).
  const auto& P = ctx.particles;
  if (options_.repulsion_scale == 0) return;
  const Real c0 = ctx.settings.eos.c0, dd = ctx.settings.dx, h = ctx.kernel.h();
  const Real scale = options_.repulsion_scale;
  const Repulsion mode = options_.repulsion;
  detail::add_member_forces(ctx, [&](std::uint32_t j, std::uint32_t i, Vec<D>& a) {
    if (P.kind[j] != Kind::repulsive) return false;
    const Vec<D> xij = P.x[i] - P.x[j];
    const bool approaching = (P.v[i] - P.v_wall[j]).dot(xij) < 0;
    if (mode == Repulsion::approaching && !approaching) return false;
    const Real r = xij.norm();
    const bool contact = mode == Repulsion::contact || (mode == Repulsion::approaching_contact && !approaching);
    const Real factor = contact ? liu2012::contact_factor(r, c0, dd, h) : liu2012::repulsion_factor(r, c0, dd, h);
    if (factor == 0) return false;
    a = scale * factor * xij;
    return true;
  });
}

template class CoupledDynamicBoundary<2>;
template class CoupledDynamicBoundary<3>;

}  // namespace sph
