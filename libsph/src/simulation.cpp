#include <sph/fluid_equations.hpp>
#include <sph/simulation.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sph {

template <int D>
Simulation<D>::Simulation(const Settings<D>& settings)
    : settings_(settings), kernel_(settings.kernel, settings.h()) {
  if (!(settings.dx > 0)) throw std::invalid_argument("dx must be positive");
  if (!(settings.h_over_dx > 0)) throw std::invalid_argument("h_over_dx must be positive");
}

template <int D>
std::int32_t Simulation<D>::add_boundary(const std::string& name,
                                         std::unique_ptr<BoundaryTreatment<D>> treatment,
                                         const SolidGeometry<D>& solid) {
  if (initialized_) throw std::logic_error("add_boundary after initialize");
  const auto body = static_cast<std::int32_t>(boundaries_.size());
  treatment->lay_particles(solid, settings_, body, particles_);
  Boundary<D> b;
  b.name = name;
  b.treatment = std::move(treatment);
  b.solid = solid;
  boundaries_.push_back(std::move(b));
  return body;
}

template <int D>
std::int32_t Simulation<D>::add_body(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                                     const SolidGeometry<D>& solid, const RigidPose<D>& pose) {
  const std::size_t first = particles_.size();
  const std::int32_t body = add_boundary(name, std::move(treatment), solid);
  auto& b = boundaries_.back();
  b.rigid = true;
  b.initial_pose = pose;
  b.pose = pose;
  auto& P = particles_;
  for (std::size_t i = first; i < P.size(); ++i) {
    P.x_body[i] = pose.to_body(P.x[i]);
    P.normal_body[i] = pose.rotation.transpose() * P.normal[i];
    P.v_wall[i] = pose.velocity_at(P.x[i]);
    P.v[i] = P.v_wall[i];
  }
  return body;
}

template <int D>
std::int32_t Simulation<D>::add_body(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                                     const std::vector<VirtualParticle<D>>& own, const RigidPose<D>& pose) {
  if (initialized_) throw std::logic_error("add_body after initialize");
  const auto body = static_cast<std::int32_t>(boundaries_.size());
  const Real rho0 = settings_.eos.rho0, mass = rho0 * settings_.particle_volume();
  auto& P = particles_;
  for (const auto& q : own) {
    if (q.kind == Kind::fluid) throw std::invalid_argument("add_body '" + name + "': a fluid particle in the set");
    const std::size_t i = P.add(q.x, pose.velocity_at(q.x), rho0, mass, q.kind, body, q.normal);
    P.x_body[i] = pose.to_body(q.x);
    P.normal_body[i] = pose.rotation.transpose() * q.normal;
    P.v_wall[i] = P.v[i];
  }
  Boundary<D> b;
  b.name = name;
  b.treatment = std::move(treatment);
  b.rigid = true;
  b.initial_pose = pose;
  b.pose = pose;
  boundaries_.push_back(std::move(b));
  return body;
}

template <int D>
void Simulation<D>::place_body(std::int32_t body, const RigidPose<D>& pose) {
  auto& b = boundaries_.at(static_cast<std::size_t>(body));
  if (!b.rigid) throw std::logic_error("place_body: boundary '" + b.name + "' is not a rigid body");
  // Normals from the pose, n = R n_body, like the positions: turned step by step
  // (n_new = R_new R_old^T n_old) they would gather the round-off of every step.
  auto& P = particles_;
  auto place = [&](std::size_t i) {
    P.x[i] = pose.to_lab(P.x_body[i]);
    P.v_wall[i] = pose.velocity_at(P.x[i]);
    P.normal[i] = pose.rotation * P.normal_body[i];
  };
  // Before the first neighbour search the member lists are not built yet.
  if (initialized_) {
    for (std::uint32_t i : b.members) place(i);
  } else {
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] != Kind::fluid && P.body[i] == body) place(i);
  }
  b.pose = pose;
}

template <int D>
void Simulation<D>::restore_body(std::int32_t body, const RigidPose<D>& initial, const RigidPose<D>& pose) {
  auto& b = boundaries_.at(static_cast<std::size_t>(body));
  if (!b.rigid) throw std::logic_error("restore_body: boundary '" + b.name + "' is not a rigid body");
  b.initial_pose = initial;
  b.pose = pose;
}

template <int D>
const RigidLoad<D>& Simulation<D>::load(std::int32_t body) const {
  return boundaries_.at(static_cast<std::size_t>(body)).load;
}

template <int D>
void Simulation<D>::add_driver(std::shared_ptr<BodyDriver<D>> driver) {
  drivers_.push_back(std::move(driver));
}

template <int D>
void Simulation<D>::advance_drivers(double t0, double dt, bool final) {
  for (auto& d : drivers_) d->advance(*this, t0, dt, final);
}

template <int D>
StageContext<D> Simulation<D>::context(Boundary<D>& b, double t) {
  StageContext<D> ctx{particles_, grid_, kernel_, settings_, accel_, drho_, wall_force_, b.members, t};
  if (b.rigid) {
    ctx.pose = &b.pose;
    ctx.initial_pose = &b.initial_pose;
  }
  return ctx;
}

template <int D>
void Simulation<D>::rebuild_neighbours() {
  const Real radius = kernel_.support_radius();
  if (settings_.reorder_interval > 0 && step_ % settings_.reorder_interval == 0)
    particles_.permute(grid_.cell_order(particles_.x, radius));

  const std::size_t n = particles_.size();
  in_sums_.resize(n);
  evolves_rho_.resize(n);
  for (auto& b : boundaries_) b.members.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Kind k = particles_.kind[i];
    if (k == Kind::fluid) {
      in_sums_[i] = 1;
      evolves_rho_[i] = 1;
      continue;
    }
    auto& b = boundaries_.at(static_cast<std::size_t>(particles_.body[i]));
    b.members.push_back(static_cast<std::uint32_t>(i));
    // Bit 0: a neighbour in the fluid's sums; bit 1: the fluid's tension stays out of the pair.
    const bool tension = settings_.wall_tension && b.treatment->fluid_tension_enters();
    in_sums_[i] = b.treatment->in_fluid_sums(k) ? (tension ? 1 : 3) : 0;
    evolves_rho_[i] = b.treatment->evolves_density() ? 1 : 0;
  }
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_);
    b.treatment->before_neighbour_search(ctx);
  }
  grid_.build(particles_.x, radius);
}

template <int D>
void Simulation<D>::initialize(bool restarted) {
  const std::size_t n = particles_.size();
  accel_.assign(n, Vec<D>::Zero());
  drho_.assign(n, 0);
  p_rho2_.assign(n, 0);
  volume_.assign(n, 0);
  wall_force_.assign(n, Vec<D>::Zero());
  initialized_ = true;
  if (restarted) {
    for (auto& d : drivers_) d->restored(*this);
    return;
  }
  rebuild_neighbours();
  for (std::size_t i = 0; i < n; ++i)
    if (particles_.kind[i] == Kind::fluid) particles_.p[i] = settings_.eos.pressure(particles_.rho[i]);
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_);
    b.treatment->initialize(ctx);
  }
}

template <int D>
void Simulation<D>::restore(double time, long long step) {
  time_ = time;
  step_ = step;
}

template <int D>
void Simulation<D>::compute_kgc() {
  const std::size_t n = particles_.size();
  kgc_.resize(n);
  const auto& P = particles_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    // M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij = -sum_j V_j F x_ij x_ij^T (symmetric), so the
    // corrected gradient L_i grad W with L_i = M_i^-1 differentiates linear fields exactly.
    Mat<D> M = Mat<D>::Zero();
    for (std::uint32_t j : grid_.neighbours(i)) {
      if (!in_sums_[j]) continue;
      const Vec<D> xij = P.x[i] - P.x[j];
      const Real F = kernel_.F(xij.norm());
      M.noalias() -= (P.m[j] / P.rho[j] * F) * xij * xij.transpose();
    }
    const Real det = M.determinant();
    kgc_[i] = std::abs(det) > settings_.kgc_min_determinant ? Mat<D>(M.inverse()) : Mat<D>(Mat<D>::Identity());
  }
}

namespace {

/// Constants of the pair terms between fluid particles, and between a fluid and a virtual
/// particle (artificial viscosity with the wall only if the settings say so).
template <int D>
PairConstants fluid_pair_constants(const Settings<D>& settings, const Kernel<D>& kernel) {
  const Real h = kernel.h();
  return PairConstants{h, Real(0.01) * h * h, settings.alpha * settings.eos.c0 * h, settings.viscosity};
}
template <int D>
PairConstants wall_pair_constants(const Settings<D>& settings, const Kernel<D>& kernel) {
  // Artificial viscosity regularises the fluid; between fluid and virtual particles it acts as a
  // wall friction of viscosity ~ alpha c0 h / 8, unless the walls are told to take it.
  PairConstants k = fluid_pair_constants(settings, kernel);
  if (!settings.wall_artificial_viscosity) k.alpha_c0_h = 0;
  return k;
}


/// The fluid's continuity and momentum sums with the kernel and the switches fixed at compile
/// time, so the pair loop has no branch on them.
template <int D, KernelType K, bool KGC, bool DIFFUSION, bool HYDROSTATIC>
void fluid_sums(const ParticleSet<D>& P, const NeighbourGrid<D>& grid, const Kernel<D>& kernel,
                const Settings<D>& settings, const std::vector<std::uint8_t>& in_sums,
                const std::vector<Real>& p_rho2, const std::vector<Real>& volume,
                const std::vector<Mat<D>>& kgc, std::vector<Vec<D>>& accel, std::vector<Real>& drho) {
  const std::size_t n = P.size();
  const Real h = kernel.h();
  const PairConstants k = fluid_pair_constants(settings, kernel);
  const PairConstants k_wall = wall_pair_constants(settings, kernel);
  const Real delta_h_c0 = settings.delta * h * settings.eos.c0;
  // Hydrostatic density difference rho_j - rho_i of still water: rho0 g . (x_j - x_i) / c0^2.
  const Vec<D> g_rho_c2 = settings.gravity * (settings.eos.rho0 / (settings.eos.c0 * settings.eos.c0));
  const Vec<D> gravity = settings.gravity;
  const bool kgc_walls = settings.kgc_walls;

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    const Vec<D> xi = P.x[i], vi = P.v[i];
    const Real rhoi = P.rho[i], pri = p_rho2[i];
    // p_i / rho_i^2 in a pair with a virtual particle whose treatment keeps the fluid's tension
    // out (in_sums bit 1: Settings::wall_tension off, or BoundaryTreatment::fluid_tension_enters).
    const Real pri_pushing = std::max(pri, Real(0));
    Vec<D> a = Vec<D>::Zero();
    Real dr = 0, diff = 0;
    for (std::uint32_t j : grid.neighbours(i)) {
      if (!in_sums[j]) continue;
      const Vec<D> xij = xi - P.x[j];
      const Real r2 = xij.squaredNorm();
      const Real F = kernel.template F_of<K>(std::sqrt(r2));
      Vec<D> grad = F * xij;
      const bool fluid_j = P.kind[j] == Kind::fluid;
      if constexpr (KGC) {
        if (fluid_j || kgc_walls) grad = kgc[i] * grad;
      }
      const Vec<D> vij = vi - P.v[j];
      const Real mj = P.m[j];
      dr += mj * vij.dot(grad);  // eq (5)
      a += pair_acceleration<D>(fluid_j ? k : k_wall, xij, r2, vij, grad, F, rhoi, P.rho[j],
                                (in_sums[j] & 2) ? pri_pushing : pri, p_rho2[j], mj);
      if constexpr (DIFFUSION) {
        if (fluid_j) {
          // psi_ji . grad W_ij V_j with psi_ji = 2 (rho_j - rho_i) x_ji / r^2 and x_ji . grad W =
          // -F r^2 (plain gradient): the term is -2 (rho_j - rho_i) F r^2 / (r^2 + eta^2) V_j.
          Real d = P.rho[j] - rhoi;
          if constexpr (HYDROSTATIC) d += g_rho_c2.dot(xij);
          diff -= 2 * d * F * r2 / (r2 + k.eta2) * volume[j];
        }
      }
    }
    accel[i] = a + gravity;
    drho[i] = dr + delta_h_c0 * diff;
  }
}

template <int D, KernelType K, bool KGC>
void fluid_sums_diffusion(DensityDiffusion diffusion, auto&&... args) {
  switch (diffusion) {
    case DensityDiffusion::none: return fluid_sums<D, K, KGC, false, false>(args...);
    case DensityDiffusion::molteni: return fluid_sums<D, K, KGC, true, false>(args...);
    case DensityDiffusion::fourtakas: return fluid_sums<D, K, KGC, true, true>(args...);
  }
}

template <int D, KernelType K>
void fluid_sums_kgc(bool kgc, DensityDiffusion diffusion, auto&&... args) {
  if (kgc) fluid_sums_diffusion<D, K, true>(diffusion, args...);
  else fluid_sums_diffusion<D, K, false>(diffusion, args...);
}

}  // namespace

template <int D>
void Simulation<D>::fluid_rates() {
  const bool kgc = settings_.kernel_gradient_correction;
  if (kernel_.type() == KernelType::wendland_c2)
    fluid_sums_kgc<D, KernelType::wendland_c2>(kgc, settings_.diffusion, particles_, grid_, kernel_, settings_,
                                                in_sums_, p_rho2_, volume_, kgc_, accel_, drho_);
  else
    fluid_sums_kgc<D, KernelType::cubic_spline>(kgc, settings_.diffusion, particles_, grid_, kernel_, settings_,
                                                 in_sums_, p_rho2_, volume_, kgc_, accel_, drho_);
}

template <int D>
void Simulation<D>::evaluate_rates(double t) {
  const std::size_t n = particles_.size();
  auto& P = particles_;
  // The fluid's pressure first: treatments that carry it into the wall (generalized_wall's eq 27,
  // coupled_dynamic's hydrostatic virtual pressure) must read p = EOS(rho) of this stage's
  // densities, not those of the step's start, or the wall lags the fluid by half a step.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (P.kind[i] == Kind::fluid) P.p[i] = settings_.eos.pressure(P.rho[i]);
  for (auto& b : boundaries_) {
    auto ctx = context(b, t);
    b.treatment->update_virtual(ctx);
  }
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    p_rho2_[i] = P.p[i] / (P.rho[i] * P.rho[i]);
    volume_[i] = P.m[i] / P.rho[i];
    if (P.kind[i] != Kind::fluid) {
      accel_[i].setZero();
      drho_[i] = 0;
    }
    wall_force_[i].setZero();
  }
  if (settings_.kernel_gradient_correction) compute_kgc();
  fluid_rates();
  for (auto& b : boundaries_) {
    if (b.rigid) body_reactions(b);
    auto ctx = context(b, t);
    b.treatment->add_fluid_forces(ctx);
    if (b.treatment->evolves_density()) b.treatment->density_rates(ctx);
    if (!b.rigid) continue;
    // The body's load: the sum of its particles' forces, the torque about its centre (eq 28 of
    // the paper sums the same forces over the body's boundary particles).
    RigidLoad<D> load;
    for (std::uint32_t j : b.members) {
      load.force += wall_force_[j];
      load.torque += moment_of<D>(P.x[j] - b.pose.centre, wall_force_[j]);
    }
    b.load = load;
  }
}

template <int D>
void Simulation<D>::body_reactions(Boundary<D>& b) {
  // The force of the fluid on each virtual particle j of the body: minus what j adds to its
  // fluid neighbours' momentum in the fluid's sums, m_i a_ij, evaluated with the same pair terms
  // (and the same corrected gradient) as fluid_sums. Each j gathers over its own neighbours, so
  // the sum is thread-count independent.
  const auto& P = particles_;
  const PairConstants k_wall = wall_pair_constants(settings_, kernel_);
  const bool kgc = settings_.kernel_gradient_correction && settings_.kgc_walls;
  const auto& members = b.members;
  const std::size_t n = members.size();
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q) {
    const std::uint32_t j = members[q];
    if (!in_sums_[j]) continue;
    // The fluid's p_i / rho_i^2 as fluid_sums put it into the pair (tension dropped if bit 1).
    const bool pushing = in_sums_[j] & 2;
    auto pi_rho2 = [&](std::uint32_t i) { return pushing ? std::max(p_rho2_[i], Real(0)) : p_rho2_[i]; };
    Vec<D> f = Vec<D>::Zero();
    for (std::uint32_t i : grid_.neighbours(j)) {
      if (P.kind[i] != Kind::fluid) continue;
      const Vec<D> xij = P.x[i] - P.x[j];
      const Real r2 = xij.squaredNorm();
      const Real F = kernel_.F(std::sqrt(r2));
      Vec<D> grad = F * xij;
      if (kgc) grad = kgc_[i] * grad;
      const Vec<D> vij = P.v[i] - P.v[j];
      f -= P.m[i] * pair_acceleration<D>(k_wall, xij, r2, vij, grad, F, P.rho[i], P.rho[j],
                                          pi_rho2(i), p_rho2_[j], P.m[j]);
    }
    wall_force_[j] += f;
  }
}

template <int D>
double Simulation<D>::stable_dt() const {
  if (!settings_.adaptive_dt) return settings_.dt;
  const auto& P = particles_;
  Real vmax2 = 0, amax2 = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    vmax2 = std::max(vmax2, P.v[i].squaredNorm());
    amax2 = std::max(amax2, accel_[i].squaredNorm());
  }
  const double h = kernel_.h();
  double dt = settings_.cfl_sound * h / (settings_.eos.c0 + std::sqrt(double(vmax2)));
  if (amax2 > 0) dt = std::min(dt, settings_.cfl_force * std::sqrt(h / std::sqrt(double(amax2))));
  const double nu = settings_.viscosity / settings_.eos.rho0;
  if (nu > 0) dt = std::min(dt, settings_.cfl_viscous * h * h / nu);
  return dt;
}

template <int D>
void Simulation<D>::step() {
  if (!initialized_) throw std::logic_error("Simulation::step before initialize");
  auto& P = particles_;
  rebuild_neighbours();
  const std::size_t n = P.size();
  accel_.resize(n);
  drho_.resize(n);
  p_rho2_.resize(n);
  volume_.resize(n);
  wall_force_.resize(n);

  // Stage 1: rates at t^n, then the half step to t^n + dt/2.
  evaluate_rates(time_);
  const double dt = stable_dt();
  dt_ = dt;
  const Real half = Real(0.5 * dt);
  x0_ = P.x;
  v0_ = P.v;
  rho0_ = P.rho;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (evolves_rho_[i]) P.rho[i] = rho0_[i] + half * drho_[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.x[i] = x0_[i] + half * v0_[i];
    P.v[i] = v0_[i] + half * accel_[i];
  }
  advance_drivers(time_, dt, false);
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_ + 0.5 * dt);
    b.treatment->after_density_update(ctx);
  }

  // Stage 2: rates at the midpoint, then the full step from t^n.
  evaluate_rates(time_ + 0.5 * dt);
  const Real full = Real(dt);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (evolves_rho_[i]) P.rho[i] = rho0_[i] + full * drho_[i];
    if (P.kind[i] != Kind::fluid) continue;
    P.v[i] = v0_[i] + full * accel_[i];
    P.x[i] = x0_[i] + half * (v0_[i] + P.v[i]);
  }
  advance_drivers(time_, dt, true);
  time_ += dt;
  ++step_;
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_);
    b.treatment->after_density_update(ctx);
  }
  if (settings_.shepard_interval > 0 && step_ % settings_.shepard_interval == 0) shepard_filter();
  // Pressures consistent with the final densities, for probes and snapshots.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (P.kind[i] == Kind::fluid) P.p[i] = settings_.eos.pressure(P.rho[i]);
  check_state();
  track_crossings();
}

template <int D>
void Simulation<D>::shepard_filter() {
  // rho_i = sum_j m_j W_ij / sum_j V_j W_ij over the particle itself and its neighbours in the
  // sums. Positions moved during the step; the list is still valid to O(|v| dt / h) at the edge
  // of the support, where W is negligible.
  auto& P = particles_;
  const std::size_t n = P.size();
  std::vector<Real> filtered(n);
  const Real W0 = kernel_.W(0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    Real num = P.m[i] * W0, den = P.m[i] / P.rho[i] * W0;
    for (std::uint32_t j : grid_.neighbours(i)) {
      if (!in_sums_[j]) continue;
      const Real W = kernel_.W((P.x[i] - P.x[j]).norm());
      num += P.m[j] * W;
      den += P.m[j] / P.rho[j] * W;
    }
    filtered[i] = num / den;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (P.kind[i] == Kind::fluid) P.rho[i] = filtered[i];
}

template <int D>
void Simulation<D>::check_state() {
  const auto& P = particles_;
  const std::size_t n = P.size();
  // Scan first (cheap, parallel); build a message only for the first bad particle.
  std::size_t bad = n;
#pragma omp parallel for schedule(static) reduction(min : bad)
  for (std::size_t i = 0; i < n; ++i) {
    const bool finite = P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) &&
                        std::isfinite(P.p[i]);
    const bool outside = P.kind[i] == Kind::fluid &&
                         ((P.x[i].array() < settings_.domain_lo.array()).any() ||
                          (P.x[i].array() > settings_.domain_hi.array()).any());
    if (!finite || outside) bad = std::min(bad, i);
  }
  if (bad == n) return;
  auto vec = [](const Vec<D>& v) {
    std::ostringstream s;
    s << "(";
    for (int d = 0; d < D; ++d) s << (d ? ", " : "") << v[d];
    s << ")";
    return s.str();
  };
  const std::size_t i = bad;
  std::ostringstream msg;
  if (!(P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]) && std::isfinite(P.p[i])))
    msg << "non-finite state of " << kind_name(P.kind[i]) << " particle id " << P.id[i] << " at "
        << vec(P.x[i]) << ", velocity " << vec(P.v[i]) << ", density " << P.rho[i] << ", at t = " << time_
        << " s (step " << step_ << ")";
  else
    msg << "fluid particle id " << P.id[i] << " left the domain " << vec(settings_.domain_lo) << " - "
        << vec(settings_.domain_hi) << ": at " << vec(P.x[i]) << " with velocity " << vec(P.v[i])
        << ", at t = " << time_ << " s (step " << step_ << ")";
  failure_ = msg.str();
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
