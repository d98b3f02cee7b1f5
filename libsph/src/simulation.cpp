// Simulation: its boundaries and bodies, the neighbour search, initialisation and restore. The
// rates of one stage are in simulation_rates.cpp, the time step in simulation_step.cpp.
#include <sph/simulation.hpp>


#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace sph {

template <int D>
Simulation<D>::Simulation(const Settings<D>& settings)
    : settings_(settings), kernel_(settings.kernel, settings.h()), scheme_(make_time_scheme<D>(settings.time_scheme)) {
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
  check_body_overlap(body);
  return body;
}

template <int D>
void Simulation<D>::check_body_overlap(std::int32_t body) const {
  // Two solids overlap when a particle laid in one lies inside the other: every treatment lays
  // its particles inside its own solid, so this finds any overlap deeper than the particles'
  // depth, and the tolerance dx/4 keeps a body that only touches a wall (surface on surface,
  // particles on the surface at round-off) from being refused. Both ways, for the case where one
  // solid is thinner than the other's particle layers.
  const auto& P = particles_;
  const Real tolerance = settings_.dx / 4;
  const auto& nb = boundaries_[static_cast<std::size_t>(body)];
  // The particle i, laid by `owner`, lies in the solid of `holder`.
  auto refuse = [&](std::size_t i, const Boundary<D>& owner, const Boundary<D>& holder, Real depth) {
    const auto& other = &owner == &nb ? holder : owner;
    std::ostringstream msg;
    msg << "add_body '" << nb.name << "': it overlaps '" << other.name << "' (a particle of '" << owner.name
        << "' at (" << P.x[i].transpose() << ") m is " << depth << " m inside '" << holder.name << "'; dx = "
        << settings_.dx << " m)";
    throw std::invalid_argument(msg.str());
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] == Kind::fluid || P.body[i] > body) continue;
    const auto& owner = boundaries_[static_cast<std::size_t>(P.body[i])];
    if (P.body[i] == body) {
      for (std::int32_t o = 0; o < body; ++o) {
        const auto& ob = boundaries_[static_cast<std::size_t>(o)];
        if (!ob.solid.signed_distance) continue;
        if (const Real d = ob.depth_of(P.x[i]); d > tolerance) refuse(i, owner, ob, d);
      }
    } else if (nb.solid.signed_distance) {
      if (const Real d = nb.depth_of(P.x[i]); d > tolerance) refuse(i, owner, nb, d);
    }
  }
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
  check_body_overlap(body);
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
  StageContext<D> ctx{particles_, grid_, kernel_, settings_, accel_, drho_, wall_force_, b.members, b.fluid_neighbours, split_, t};
  ctx.halo = halo_;
  ctx.solid = &b.solid;
  if (b.rigid) {
    ctx.pose = &b.pose;
    ctx.initial_pose = &b.initial_pose;
  }
  return ctx;
}

template <int D>
bool Simulation<D>::keeps_neighbour_list() const {
  if (!(settings_.neighbour_skin > 0)) return false;
  for (const auto& b : boundaries_)
    if (b.treatment->searches_every_step(b.rigid)) return false;
  return true;
}

template <int D>
typename Simulation<D>::Motion Simulation<D>::motion_since_build() const {
  const auto& P = particles_;
  const std::size_t n = P.size();
  Real d2max = 0, v2max = 0, v2fluid = 0;
#pragma omp parallel reduction(max : d2max, v2max, v2fluid)
  for (auto [i, end] = split_.range(n); i < end; ++i) {
    d2max = std::max(d2max, (P.x[i] - x_ref_[i]).squaredNorm());
    // A wall or body particle moves with its wall (v_wall); its v may be a treatment's own.
    const bool fluid = P.kind[i] == Kind::fluid;
    const Real v2 = fluid ? P.v[i].squaredNorm() : P.v_wall[i].squaredNorm();
    v2max = std::max(v2max, v2);
    if (fluid) v2fluid = std::max(v2fluid, v2);
  }
  return {d2max, v2max, v2fluid};
}

template <int D>
bool Simulation<D>::neighbour_list_holds(std::optional<Real> d2max_known) const {
  // A list built from x_ref with radius 2h + s holds every pair closer than 2h as long as no
  // particle is more than s/2 from where it was: |x_i - x_j|_ref <= |x_i - x_j| + d_i + d_j.
  // The scheme evaluates rates up to list_lookahead() dt past the state tested here (the
  // predictor-corrector's midpoint: 1/2), so the test is made for that: d_i now, plus |v_i| times
  // that time with dt bounded by the sound CFL limit of the fluid's speed (the one stable_dt
  // takes), |v_i| the fastest of all particles. A scheme that tests just before each evaluation
  // (look-ahead 0) needs d_i now only. Everything in the test is a function of the state (no
  // last dt), so a restart decides as the uninterrupted run does.
  if (!keeps_neighbour_list() || x_ref_.size() != particles_.size()) return false;
  const Real half_skin = Real(0.5) * settings_.neighbour_skin * kernel_.support_radius();
  const double lookahead = scheme_->list_lookahead();
  if (d2max_known && lookahead == 0) return std::sqrt(*d2max_known) <= half_skin;
  const auto [d2max, v2max, v2fluid] = motion_since_build();
  if (lookahead == 0) return std::sqrt(d2max) <= half_skin;
  const Real vmax = std::sqrt(v2max);
  const double dt = settings_.adaptive_dt ? sound_dt(std::sqrt(double(v2fluid))) : settings_.dt;
  return std::sqrt(d2max) + Real(lookahead * dt) * vmax <= half_skin;
}

template <int D>
void Simulation<D>::rebuild_neighbours(std::optional<Real> d2max) {
  if (neighbour_list_holds(d2max)) return;
  // A list rebuilt every step is reordered every reorder_interval steps; a kept one only at its
  // builds (a permutation would invalidate it), where the particles have left the cell order.
  const int every = settings_.reorder_interval;
  build_neighbour_list(every > 0 && (keeps_neighbour_list() || step_ % every == 0));
}

template <int D>
void Simulation<D>::build_neighbour_list(bool permute) {
  const Real support = kernel_.support_radius();
  // One bin serves the reorder and the list when no treatment moves a particle in between.
  bool binned = false;
  const bool keep = keeps_neighbour_list();
  // The skin only where the list is kept: a list rebuilt every step needs the support alone.
  const Real radius = keep ? support * (1 + std::max(settings_.neighbour_skin, Real(0))) : support;
  // The passes over every particle are shared among the threads by the step's split, each over
  // the particles its kicks write: read by one thread for all, the other's positions would have
  // to be taken back from its cache by its next kick, which would wait for those lines.
  const std::size_t n = particles_.size();
  if (permute) {
    grid_.bin(particles_.x, radius, split_);
    binned = true;
    // A kept list is built every few steps, and each time only a few particles have changed
    // cell (the skin bounds how far any has moved): reordering then costs more than the pair
    // loops lose to the disorder. The reorder waits until 1/32 of the particles are out of cell order. The
    // test reads only the positions, the order and the step, so a restart decides as the run did.
    // The first build of a run always reorders: a case's lay order (walls and bodies first, then
    // the fluid row by row) may never reach 1/32 out of order (the water entry's never did), and
    // it would leave every wall and body particle in the first thread's range and cut the
    // threads' particles where the lay order falls rather than across the cells' shortest side.
    if (keep && step_ > 0 && grid_.out_of_cell_order() * 32 <= particles_.size()) permute = false;
  }
  if (permute) {
    const auto& order = grid_.binned_order();
    particles_.permute(order, permute_scratch_);
    if (!halo_.empty()) {
      // A distributed run builds its list at the start of a step, after the exchange: the halo
      // flags and the rates the step starts from follow the particles.
      std::vector<std::uint8_t> scratch;
      reorder(halo_, order, scratch);
      std::vector<std::int32_t> owners;
      if (halo_owner_.size() == order.size()) reorder(halo_owner_, order, owners);
      if (accel_.size() == order.size()) reorder(accel_, order, permute_scratch_.vec);
      if (drho_.size() == order.size()) reorder(drho_, order, permute_scratch_.real);
    }
    // A scheme may build between two stages of a step: its own per-particle state follows the
    // particles.
    scheme_->reorder(order, permute_scratch_);
    grid_.follow_binned_order();
  }
  // A kept list needs the positions it is built from (x_ref_); copied before the treatments'
  // hook, they also tell whether the hook moved a particle after the bin.
  if (keep && binned) {
    x_ref_.resize(n);
#pragma omp parallel
    for (auto [i, end] = split_.range(n); i < end; ++i) x_ref_[i] = particles_.x[i];
  }
  assign_roles();
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_);
    b.treatment->before_neighbour_search(ctx);
  }
  if (keep) {
    // (A hook that added or removed particles differs in length.)
    bool same = binned && x_ref_.size() == particles_.size();
    if (same) {
#pragma omp parallel reduction(&& : same)
      for (auto [i, end] = split_.range(n); i < end; ++i) same = same && x_ref_[i] == particles_.x[i];
    }
    if (!same) {
      x_ref_ = particles_.x;
      binned = false;
    }
  } else {
    x_ref_.clear();
    binned = false;  // nothing to tell whether the hook moved a particle
  }
  if (!binned) grid_.bin(particles_.x, radius, split_);
  grid_.build_list(particles_.x, list_role_);
  // The work of a fluid particle in the pair sums grows with its neighbours; a wall particle's
  // is a few array updates.
  // Over several ranks the copies far from this rank's region are read, not summed.
  rates_skipped_.clear();
  if (ranks_) {
    const int me = ranks_->rank();
    const Real near = rates_width();
    rates_skipped_.resize(n);
#pragma omp parallel
    for (auto [i, end] = split_.range(n); i < end; ++i)
      rates_skipped_[i] = is_halo(i) && !decomposition_.near(me, particles_.x[i], near);
  }
  split_.balance(particles_.size(), omp_get_max_threads(), [this](std::size_t i) {
    const bool summed = particles_.kind[i] == Kind::fluid && (rates_skipped_.empty() || !rates_skipped_[i]);
    return summed ? 2 + grid_.neighbours(i).size() : std::size_t(1);
  });
  for (auto& b : boundaries_) b.fluid_neighbours.build(b.members, grid_, particles_.kind, split_);
  ++builds_;
  // A build (perhaps a reorder, a new x_ref_) within a distributed step leaves the halo's routes
  // and its reference behind: the next step makes the halo afresh (Simulation::step).
  halo_routed_ = false;
}

template <int D>
void Simulation<D>::assign_roles() {
  const std::size_t n = particles_.size();
  in_sums_.resize(n);
  evolves_rho_.resize(n);
  // Each boundary's roles by particle kind, asked of its treatment once per build rather than
  // per particle. Bit 0: a neighbour in the fluid's sums; bit 1: the fluid's tension stays out
  // of the pair; bit 2: the continuity sum takes it at the wall's velocity.
  constexpr std::size_t kinds = 4;  // Kind's values
  std::vector<std::array<std::uint8_t, kinds>> sums(boundaries_.size());
  std::vector<std::uint8_t> evolves(boundaries_.size());
  // List roles (NeighbourGrid::build_list): a fluid particle lists every neighbour and is listed
  // by all; a virtual particle lists its fluid neighbours alone, unless its treatment reads more.
  std::vector<std::array<std::uint8_t, kinds>> lists(boundaries_.size());
  list_role_.resize(n);
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    const auto& t = *boundaries_[b].treatment;
    const bool tension = settings_.wall_tension && t.fluid_tension_enters();
    const int wall_velocity = t.continuity_takes_wall_velocity() ? 4 : 0;
    for (std::size_t k = 0; k < kinds; ++k)
      sums[b][k] = t.in_fluid_sums(static_cast<Kind>(k)) ? std::uint8_t((tension ? 1 : 3) | wall_velocity) : 0;
    evolves[b] = t.evolves_density() ? 1 : 0;
    for (std::size_t k = 0; k < kinds; ++k) lists[b][k] = t.lists_every_neighbour(static_cast<Kind>(k)) ? 1 : 0;
    boundaries_[b].members.clear();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Kind k = particles_.kind[i];
    if (k == Kind::fluid) {
      in_sums_[i] = 1;
      evolves_rho_[i] = 1;
      list_role_[i] = 3;
      continue;
    }
    const auto b = static_cast<std::size_t>(particles_.body[i]);
    boundaries_.at(b).members.push_back(static_cast<std::uint32_t>(i));
    in_sums_[i] = sums[b][static_cast<std::size_t>(k)];
    evolves_rho_[i] = evolves[b];
    list_role_[i] = lists[b][static_cast<std::size_t>(k)];
  }
}

template <int D>
void Simulation<D>::initialize(bool restarted) {
  // A distributed run: every rank laid the whole case (or read the whole checkpoint), and each
  // keeps its region's particles and its halo. A restart rebuilds its list at its first step,
  // as every step of a distributed run does.
  if (ranks_) exchange(true);
  const std::size_t n = particles_.size();
  if (!rates_ready_) {
    accel_.assign(n, Vec<D>::Zero());
    drho_.assign(n, 0);
  }
  p_rho2_.assign(n, 0);
  volume_.assign(n, 0);
  wall_force_.assign(n, Vec<D>::Zero());
  initialized_ = true;
  if (restarted) {
    // The list the interrupted run was using, rebuilt from the positions it was built from (in
    // this order: the particles are reordered only at a build), so the run goes on bit for bit.
    // Without them (no skin, or a checkpoint without them) the first step builds a new one.
    if (keeps_neighbour_list() && x_ref_.size() == n) {
      const std::vector<Vec<D>> x = particles_.x;
      particles_.x = x_ref_;
      build_neighbour_list(false);
      particles_.x = x;
    } else {
      x_ref_.clear();
      // The particles' roles in this order (the order of the interrupted run's last build):
      // velocity Verlet's first half kick reads them before its step builds a list.
      assign_roles();
    }
    for (auto& d : drivers_) d->restored(*this);
    // Velocity Verlet starts a step from the last one's rates: the checkpoint's
    // (restore_rates), or, from a checkpoint without them, the rates of the state as read.
    if (carries_rates() && !rates_ready_) {
      if (grid_.size() != n) build_neighbour_list(false);  // a list to evaluate them on
      evaluate_rates(time_);
      rates_ready_ = true;
    }
    fingerprint_ = state_fingerprint();
    return;
  }
  rebuild_neighbours();
  for (std::size_t i = 0; i < n; ++i)
    if (particles_.kind[i] == Kind::fluid) particles_.p[i] = settings_.eos.pressure(particles_.rho[i]);
  for (auto& b : boundaries_) {
    auto ctx = context(b, time_);
    b.treatment->initialize(ctx);
  }
  if (carries_rates()) {
    evaluate_rates(time_);
    rates_ready_ = true;
  }
  fingerprint_ = state_fingerprint();
}

template <int D>
void Simulation<D>::restore_rates(std::vector<Vec<D>> accel, std::vector<Real> drho,
                                  const std::vector<RigidLoad<D>>& loads) {
  if (initialized_) throw std::logic_error("restore_rates after initialize");
  if (accel.size() != particles_.size() || drho.size() != particles_.size() || loads.size() != boundaries_.size())
    throw std::invalid_argument("restore_rates: sizes differ from the particles' or the boundaries'");
  accel_ = std::move(accel);
  drho_ = std::move(drho);
  for (std::size_t b = 0; b < loads.size(); ++b) boundaries_[b].load = loads[b];
  rates_ready_ = true;
}

template <int D>
void Simulation<D>::restore(double time, long long step) {
  time_ = time;
  step_ = step;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace sph
