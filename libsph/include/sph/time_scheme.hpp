#pragma once
/// The time scheme: how Simulation::step advances the particles by one step. One object per
/// scheme behind this interface, made by name (Settings::time_scheme) from the registry in
/// src/time_schemes/registry.cpp: adding a scheme is its own file plus one registration line, and
/// Simulation asks the scheme what it needs to know (the neighbour test's look-ahead, the rates a
/// step carries, the state a checkpoint keeps) instead of branching on its name.
#include <sph/particles.hpp>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

template <int D>
class Simulation;

template <int D>
class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  virtual std::string_view name() const = 0;

  /// One step of `sim` from its time t to t + dt: the scheme takes dt from Simulation's stable
  /// limits, moves the particles, calls the bodies' drivers (BodyDriver: advance() with final =
  /// true once per step, after the fluid's positions reached t + dt; corrected() once the rates
  /// at t + dt are known, where the scheme evaluates there) and tests the neighbour list before
  /// each evaluation of the rates. Simulation::step makes its end-of-step checks after it.
  virtual void step(Simulation<D>& sim) = 0;

  /// How far past the state the neighbour list is tested at the scheme evaluates the rates, in
  /// units of dt: 0 for a scheme that tests just before each evaluation, 1/2 for one that
  /// evaluates again half a step on without a test of its own.
  virtual double list_lookahead() const = 0;

  /// How many times a step evaluates the rates (each a chain of neighbour sums): a distributed
  /// run holds copies of the other ranks' particles that far (Simulation::halo_width).
  virtual int evaluations_per_step() const = 0;

  /// Whether a step starts from the rates of the previous step's evaluation (acceleration,
  /// density rate, the bodies' loads): Simulation::initialize then evaluates them once, and a
  /// checkpoint keeps them (they are not a function of the particles' state alone).
  virtual bool carries_rates() const = 0;

  /// After the particles were reordered (ParticleSet::permute with `order`): the scheme's own
  /// per-particle arrays follow them.
  virtual void reorder(const std::vector<std::uint32_t>& /*order*/, PermuteScratch<D>& /*scratch*/) {}

  /// The scheme's own state a restart needs to continue bit for bit, as named arrays for the
  /// checkpoint; restore() takes them back (before Simulation::initialize(true)). A name that
  /// is missing, or an array of the wrong length, makes the scheme start afresh.
  virtual void save(std::map<std::string, std::vector<double>>& /*arrays*/) const {}
  virtual void restore(const std::map<std::string, std::vector<double>>& /*arrays*/, std::size_t /*particles*/) {}

  /// The scheme's history no longer describes the particles (their number changed, or their
  /// state was edited between steps): the next step starts as the first one does.
  virtual void forget() {}
};

/// A registered scheme: its name (the case key's value) and a one-line description for --help.
struct TimeSchemeInfo {
  std::string name;
  std::string description;
};

/// The registered schemes, in registration order.
const std::vector<TimeSchemeInfo>& time_schemes();
std::vector<std::string> time_scheme_names();
/// Makes the named scheme; std::invalid_argument naming the known ones for an unknown name.
template <int D>
std::unique_ptr<TimeIntegrator<D>> make_time_scheme(const std::string& name);

}  // namespace sph
