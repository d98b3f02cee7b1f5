#include <sph/io/simulation_checkpoint.hpp>

#include <map>
#include <stdexcept>
#include <utility>
#include <string>

namespace sph::io {

namespace {

/// Numbers per pose: centre, rotation (row-major), velocity, angular velocity, acceleration,
/// angular acceleration.
template <int D>
constexpr std::size_t pose_size = D + D * D + 2 * (D + (D == 2 ? 1 : 3));

template <int D>
void append_pose(std::vector<double>& a, const RigidPose<D>& p) {
  for (int i = 0; i < D; ++i) a.push_back(double(p.centre[i]));
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) a.push_back(double(p.rotation(r, c)));
  for (int i = 0; i < D; ++i) a.push_back(double(p.velocity[i]));
  for (int i = 0; i < p.omega.size(); ++i) a.push_back(double(p.omega[i]));
  for (int i = 0; i < D; ++i) a.push_back(double(p.acceleration[i]));
  for (int i = 0; i < p.alpha.size(); ++i) a.push_back(double(p.alpha[i]));
}

template <int D>
RigidPose<D> read_pose(const std::vector<double>& a, std::size_t& at) {
  RigidPose<D> p;
  for (int i = 0; i < D; ++i) p.centre[i] = Real(a[at++]);
  for (int r = 0; r < D; ++r)
    for (int c = 0; c < D; ++c) p.rotation(r, c) = Real(a[at++]);
  for (int i = 0; i < D; ++i) p.velocity[i] = Real(a[at++]);
  for (int i = 0; i < p.omega.size(); ++i) p.omega[i] = Real(a[at++]);
  for (int i = 0; i < D; ++i) p.acceleration[i] = Real(a[at++]);
  for (int i = 0; i < p.alpha.size(); ++i) p.alpha[i] = Real(a[at++]);
  return p;
}

}  // namespace

template <int D>
void write_simulation_checkpoint(const std::filesystem::path& file, const Simulation<D>& sim,
                                 const std::map<std::string, std::vector<double>>& extra) {
  CheckpointMeta meta;
  meta.time = sim.time();
  meta.step = sim.step_count();
  meta.dt = sim.last_dt();
  meta.arrays = extra;
  // A rigid body's pose as laid and now; its driver is set back from them on restart.
  for (std::size_t b = 0; b < sim.boundaries().size(); ++b) {
    const auto& B = sim.boundaries()[b];
    if (!B.rigid) continue;
    std::vector<double> a;
    append_pose(a, B.initial_pose);
    append_pose(a, B.pose);
    meta.arrays["body_" + std::to_string(b)] = a;
  }
  // With a Verlet skin, the positions the neighbour list in use was built from: a restart
  // rebuilds that list, not a new one, and so continues bit for bit.
  if (const auto& x_ref = sim.neighbour_reference(); !x_ref.empty()) {
    std::vector<double> a;
    a.reserve(x_ref.size() * D);
    for (const auto& x : x_ref)
      for (int d = 0; d < D; ++d) a.push_back(double(x[d]));
    meta.arrays["neighbour_reference"] = std::move(a);
  }
  // Velocity Verlet starts each step from the rates of the last one's evaluation, made at the
  // predicted state: they cannot be recomputed from the particles, so they are kept.
  if (sim.carries_rates()) {
    std::vector<double> a, r, loads;
    a.reserve(sim.acceleration().size() * D);
    for (const auto& v : sim.acceleration())
      for (int d = 0; d < D; ++d) a.push_back(double(v[d]));
    r.assign(sim.density_rate().begin(), sim.density_rate().end());
    for (const auto& B : sim.boundaries()) {
      for (int d = 0; d < D; ++d) loads.push_back(double(B.load.force[d]));
      for (int d = 0; d < B.load.torque.size(); ++d) loads.push_back(double(B.load.torque[d]));
    }
    meta.arrays["rates_acceleration"] = std::move(a);
    meta.arrays["rates_density"] = std::move(r);
    meta.arrays["rates_loads"] = std::move(loads);
  }
  sim.time_scheme().save(meta.arrays);
  const auto flags = sim.crossing_flags();
  meta.arrays["crossing_flags"] = std::vector<double>(flags.begin(), flags.end());
  // What the drivers keep beyond the poses (Bullet's contact points, whose cached impulses warm
  // start its solver): without it a restart in contact would not continue bit for bit.
  for (std::size_t k = 0; k < sim.drivers().size(); ++k) {
    auto state = sim.drivers()[k]->state();
    if (!state.empty()) meta.arrays["driver_" + std::to_string(k)] = std::move(state);
  }
  write_checkpoint<D>(file, sim.particles(), meta);
}

template <int D>
CheckpointMeta read_simulation_checkpoint(const std::filesystem::path& file, Simulation<D>& sim) {
  CheckpointMeta meta;
  ParticleSet<D> particles;
  read_checkpoint<D>(file, particles, meta);
  // The particles must be this case's: as many wall and body particles in each boundary as sim
  // has, and as many fluid particles if sim was built with its fluid (a library user may build the
  // walls alone and take the fluid from the file). A checkpoint of another case, or of this one at
  // another dx, would otherwise run on, with boundary indices the case does not have.
  const auto census = [](const ParticleSet<D>& p, bool with_fluid) {
    std::map<std::pair<int, std::int32_t>, std::size_t> n;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (with_fluid || p.kind[i] != Kind::fluid) ++n[{static_cast<int>(p.kind[i]), p.body[i]}];
    return n;
  };
  const bool with_fluid = sim.particles().count(Kind::fluid) > 0;
  if (census(particles, with_fluid) != census(sim.particles(), with_fluid))
    throw std::runtime_error("checkpoint '" + file.string() + "' is not of this case: it holds " +
                             std::to_string(particles.size()) + " particles (" +
                             std::to_string(particles.count(Kind::fluid)) + " fluid), the case builds " +
                             std::to_string(sim.particles().size()) + " (" +
                             std::to_string(sim.particles().count(Kind::fluid)) +
                             " fluid) or another split among its walls and bodies");
  // Every body's state is checked before anything of sim is touched.
  for (std::size_t b = 0; b < sim.boundaries().size(); ++b) {
    if (!sim.boundaries()[b].rigid) continue;
    const auto it = meta.arrays.find("body_" + std::to_string(b));
    if (it == meta.arrays.end() || it->second.size() != 2 * pose_size<D>)
      throw std::runtime_error("checkpoint '" + file.string() + "' has no state of body '" +
                               sim.boundaries()[b].name + "'");
  }
  sim.particles() = std::move(particles);
  sim.restore(meta.time, meta.step);
  for (std::size_t b = 0; b < sim.boundaries().size(); ++b) {
    if (!sim.boundaries()[b].rigid) continue;
    const auto& a = meta.arrays.at("body_" + std::to_string(b));
    std::size_t at = 0;
    const RigidPose<D> initial = read_pose<D>(a, at);
    const RigidPose<D> pose = read_pose<D>(a, at);
    sim.restore_body(static_cast<std::int32_t>(b), initial, pose);
  }
  std::vector<Vec<D>> x_ref;
  if (const auto it = meta.arrays.find("neighbour_reference");
      it != meta.arrays.end() && it->second.size() == sim.particles().size() * D) {
    x_ref.resize(sim.particles().size());
    for (std::size_t i = 0; i < x_ref.size(); ++i)
      for (int d = 0; d < D; ++d) x_ref[i][d] = Real(it->second[i * D + static_cast<std::size_t>(d)]);
  }
  sim.restore_neighbour_reference(std::move(x_ref));
  // Without them (a checkpoint of the predictor-corrector, or an older one) initialize(true)
  // evaluates the rates of the state as read.
  const auto ra = meta.arrays.find("rates_acceleration"), rr = meta.arrays.find("rates_density"),
             rl = meta.arrays.find("rates_loads");
  constexpr std::size_t load_size = D + (D == 2 ? 1 : 3);
  const std::size_t n = sim.particles().size();
  if (sim.carries_rates() && ra != meta.arrays.end() && rr != meta.arrays.end() && rl != meta.arrays.end() &&
      ra->second.size() == n * D && rr->second.size() == n && rl->second.size() == sim.boundaries().size() * load_size) {
    std::vector<Vec<D>> accel(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int d = 0; d < D; ++d) accel[i][d] = Real(ra->second[i * D + static_cast<std::size_t>(d)]);
    std::vector<Real> drho(rr->second.begin(), rr->second.end());
    std::vector<RigidLoad<D>> loads(sim.boundaries().size());
    std::size_t at = 0;
    for (auto& l : loads) {
      for (int d = 0; d < D; ++d) l.force[d] = Real(rl->second[at++]);
      for (int d = 0; d < l.torque.size(); ++d) l.torque[d] = Real(rl->second[at++]);
    }
    sim.restore_rates(std::move(accel), std::move(drho), loads);
  }
  sim.time_scheme().restore(meta.arrays, n);
  if (const auto it = meta.arrays.find("crossing_flags"); it != meta.arrays.end())
    sim.set_crossing_flags(std::vector<std::int32_t>(it->second.begin(), it->second.end()));
  // A checkpoint written before drivers kept a state has none: they start from the poses alone.
  for (std::size_t k = 0; k < sim.drivers().size(); ++k) {
    const auto it = meta.arrays.find("driver_" + std::to_string(k));
    if (it != meta.arrays.end()) sim.drivers()[k]->restore_state(it->second);
  }
  return meta;
}

template void write_simulation_checkpoint<2>(const std::filesystem::path&, const Simulation<2>&,
                                             const std::map<std::string, std::vector<double>>&);
template void write_simulation_checkpoint<3>(const std::filesystem::path&, const Simulation<3>&,
                                             const std::map<std::string, std::vector<double>>&);
template CheckpointMeta read_simulation_checkpoint<2>(const std::filesystem::path&, Simulation<2>&);
template CheckpointMeta read_simulation_checkpoint<3>(const std::filesystem::path&, Simulation<3>&);

}  // namespace sph::io
