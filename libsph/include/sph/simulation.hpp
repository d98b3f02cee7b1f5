#pragma once
/// A weakly compressible SPH simulation: fluid particles plus any number of solid boundaries
/// (walls or bodies), each with its own boundary treatment, advanced by a two-stage
/// predictor-corrector scheme with fixed or adaptive time step.
#include <sph/boundary/boundary_treatment.hpp>
#include <sph/geometry.hpp>
#include <sph/kernel.hpp>
#include <sph/neighbour_grid.hpp>
#include <sph/particles.hpp>
#include <sph/settings.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sph {

/// Moves the virtual particles of one boundary (wall or body) to their state at `time`: sets x and
/// v of its members. Prescribed motion and the rigid-body coupling implement it.
template <int D>
class BoundaryMotion {
 public:
  virtual ~BoundaryMotion() = default;
  virtual void move(ParticleSet<D>& particles, std::span<const std::uint32_t> members, double time) = 0;
};

/// One wall or body: its name, treatment, optional motion and (each step) its members.
template <int D>
struct Boundary {
  std::string name;
  std::unique_ptr<BoundaryTreatment<D>> treatment;
  std::shared_ptr<BoundaryMotion<D>> motion;
  std::vector<std::uint32_t> members;
  SolidGeometry<D> solid;  ///< as laid (lab frame at the start)
};

template <int D>
class Simulation {
 public:
  explicit Simulation(const Settings<D>& settings);

  const Settings<D>& settings() const { return settings_; }
  const Kernel<D>& kernel() const { return kernel_; }
  ParticleSet<D>& particles() { return particles_; }
  const ParticleSet<D>& particles() const { return particles_; }
  const NeighbourGrid<D>& neighbours() const { return grid_; }
  std::vector<Boundary<D>>& boundaries() { return boundaries_; }
  const std::vector<Vec<D>>& acceleration() const { return accel_; }

  /// Adds a wall or body whose particles the treatment lays now; returns its body index.
  std::int32_t add_boundary(const std::string& name, std::unique_ptr<BoundaryTreatment<D>> treatment,
                            const SolidGeometry<D>& solid);
  void set_motion(std::int32_t body, std::shared_ptr<BoundaryMotion<D>> motion);

  /// Prepares the first step (neighbours, pressures, treatments' initial state). Call once after
  /// the particles are laid, or with restarted = true after the particles were read from a
  /// checkpoint and restore() was called (then the treatments keep the stored state).
  void initialize(bool restarted = false);
  /// Sets the clock after the particles were read from a checkpoint.
  void restore(double time, long long step);

  /// Advances one time step.
  void step();

  double time() const { return time_; }
  long long step_count() const { return step_; }
  double last_dt() const { return dt_; }

  /// Empty while every fluid particle is finite and inside the domain; otherwise a message that
  /// names the particle, where and when. Checked after each step; the step sets it, the caller
  /// decides to stop.
  const std::optional<std::string>& failure() const { return failure_; }

  /// Fluid particles now inside a fixed wall's solid (signed distance > 0): particles that went
  /// through a wall surface. Bodies with a motion are skipped (their solid moved).
  std::size_t fluid_inside_walls() const;

 private:
  void rebuild_neighbours();
  void evaluate_rates(double t);
  void compute_kgc();
  void fluid_rates();
  double stable_dt() const;
  void shepard_filter();
  void check_state();
  StageContext<D> context(Boundary<D>& b, double t);

  Settings<D> settings_;
  Kernel<D> kernel_;
  ParticleSet<D> particles_;
  std::vector<Boundary<D>> boundaries_;
  NeighbourGrid<D> grid_;

  // Work arrays, indexed like the particles.
  std::vector<Vec<D>> accel_;
  std::vector<Real> drho_;
  std::vector<std::uint8_t> in_sums_;       // neighbour takes part in the fluid's sums
  std::vector<std::uint8_t> evolves_rho_;   // density integrated in time
  std::vector<Real> p_rho2_;                // p / rho^2
  std::vector<Real> volume_;                // m / rho
  std::vector<Mat<D>> kgc_;                 // kernel gradient correction matrices L_i
  std::vector<Vec<D>> x0_, v0_;
  std::vector<Real> rho0_;

  double time_ = 0, dt_ = 0;
  long long step_ = 0;
  bool initialized_ = false;
  std::optional<std::string> failure_;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace sph
