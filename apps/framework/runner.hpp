#pragma once
/// The case runner shared by the apps: command line and case file, output folder, the time loop
/// with snapshots, probes, time series, checkpoints and a progress line, restart, and the stop on
/// a non-finite state or a particle leaving the domain.
///
/// Output folder (--out DIR):
///   DIR/case.toml           the effective case (every key), which --restart DIR reads back
///   DIR/probes.csv          t, then one column per probe in case-file order [s, Pa]
///   DIR/<series>.csv        case-specific time series (e.g. front.csv)
///   DIR/particles.xdmf      the snapshot series for ParaView
///   DIR/snapshots/*.h5      one HDF5 file per snapshot
///   DIR/checkpoint.h5       the latest checkpoint (particles, clock, rigid bodies' poses, what
///                           the body drivers keep: Bullet's contact points)
///   DIR/summary.toml        particles, steps and wall seconds of the run
/// Exit codes: 0 done, 1 unexpected error, 2 bad input, 3 the simulation failed (message says why).
#include "framework/command_line.hpp"
#include "framework/parameters.hpp"
#include "framework/solver_keys.hpp"

#include <sph/simulation.hpp>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sph::app {

/// A case-specific time series written as DIR/<file>: one row per sample from `sample`, or, when
/// `sample_rows` is set instead, any number of rows per sample (e.g. one per body).
template <int D>
struct TimeSeriesSpec {
  std::string file;                  ///< e.g. "front.csv"
  std::vector<std::string> columns;  ///< after the leading "t"
  std::function<std::vector<double>(const Simulation<D>&)> sample;
  std::function<std::vector<std::vector<double>>(const Simulation<D>&)> sample_rows = {};
};

template <int D>
struct CaseDefinition {
  std::string name;
  std::string description;
  SolverDefaults defaults;
  /// Declares the case's own keys (geometry, probes, ...).
  std::function<void(ParameterSet&)> declare;
  /// Defaults that follow other keys (optional): called once the case file and the overrides are
  /// read, it sets what the user left unset through ParameterSet::derive_default (the dam break's
  /// probes on the right wall at x = tank.length). case.toml then holds the derived values.
  std::function<void(ParameterSet&)> derive;
  /// Builds the simulation from the parameters: particles laid, initial state set, domain set;
  /// not yet initialized. Throws CaseError for inconsistent input.
  std::function<std::unique_ptr<Simulation<D>>(const ParameterSet&)> build;
  /// Called once on a fresh run (not on a restart) after the simulation is initialized, before
  /// any output (optional): still water's settling (sph::settle).
  std::function<void(Simulation<D>&, const ParameterSet&)> prepare;
  /// Extra time series (sampled with the probes).
  std::function<std::vector<TimeSeriesSpec<D>>(const ParameterSet&)> series;
  /// Checks the finished run against the reference (optional): prints what it finds and writes it
  /// into the output folder (e.g. validation.toml).
  std::function<void(const ParameterSet&, const std::filesystem::path&)> report;
  /// Writes figures into the output folder at the end of a run (optional).
  std::function<void(const ParameterSet&, const std::filesystem::path&)> figures;
};

/// The parameters of a case: shared keys with the case's defaults plus the case's own keys.
template <int D>
ParameterSet case_parameters(const CaseDefinition<D>& def);

/// Pressure probes of the case's `probes` key: the point each one reads (at + probe_offset dx
/// normal when a normal is given) and its name.
template <int D>
struct ProbePoint {
  std::string name;
  Vec<D> point;
  /// Where the reading is taken: `point` alone, or for a sensor with a face (probe key `size`)
  /// points spaced at most dx along the face, whose readings are averaged (a pressure sensor
  /// integrates over its face).
  std::vector<Vec<D>> samples;
};
template <int D>
std::vector<ProbePoint<D>> probe_points(const ParameterSet& params);

/// Full app: parses the command line and runs the case. Returns the process exit code.
template <int D>
int run_case(const CaseDefinition<D>& def, int argc, char** argv);

/// A run's progress, as the progress line shows it.
struct RunProgress {
  double time = 0, end_time = 0;
  long long step = 0;
  double dt = 0;
  double steps_per_second = 0;
  std::size_t particles = 0;
  double eta_seconds = 0;  ///< wall seconds left at the rate so far
};

/// What a caller that drives a run itself (the Python module) hooks into it; every member is
/// optional.
struct RunControl {
  /// Called instead of printing the progress line, every output.progress_interval wall seconds.
  std::function<void(const RunProgress&)> progress;
  /// Polled after every step (once its output is written): true stops the run there, with the
  /// time series and a checkpoint written (so that --restart continues it); run_case then
  /// returns 130.
  std::function<bool()> stop;
  /// Set by the run: the output folder, and the message when the simulation stopped (exit 3).
  std::filesystem::path dir;
  std::string failure;
};

/// The run behind run_case(def, argc, argv) once the command line is read: `params` holds the
/// case's keys (case_parameters) with opt.case_file and every assignment of opt.sets applied; a
/// restart reads the stored case again and applies opt.sets over it. Throws CaseError for bad
/// input, before anything is written; returns 0 (done), 3 (the simulation stopped) or 130
/// (control->stop).
template <int D>
int run_case(const CaseDefinition<D>& def, ParameterSet params, const RunOptions& opt, RunControl* control = nullptr);

/// Runs the python plot script apps/<script> with the given arguments (the interpreter found at
/// configure time); prints a warning and returns false when it fails.
bool run_plot_script(const std::string& script, const std::vector<std::string>& args);

}  // namespace sph::app
