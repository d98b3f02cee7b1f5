#include "framework/runner.hpp"
#include "framework/resources.hpp"

#include <sph/io/atomic_file.hpp>
#include <sph/io/checkpoint.hpp>
#include <sph/io/simulation_checkpoint.hpp>
#include <sph/io/snapshot.hpp>
#include <sph/io/time_series.hpp>
#include <sph/io/xdmf.hpp>
#include <sph/probes.hpp>
#ifdef SPH_HAVE_MPI
#include <sph/mpi_collective.hpp>
#endif

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace sph::app {

namespace fs = std::filesystem;

template <int D>
ParameterSet case_parameters(const CaseDefinition<D>& def) {
  ParameterSet params;
  declare_solver_keys(params, D, def.defaults);
  if (def.declare) def.declare(params);
  return params;
}

template <int D>
std::vector<ProbePoint<D>> probe_points(const ParameterSet& params) {
  std::vector<ProbePoint<D>> out;
  const double offset = params.real("probe_offset") * params.real("dx");
  for (const auto& p : params.probes("probes")) {
    if (p.at.size() != D)
      throw CaseError("probe '" + p.name + "': 'at' has " + std::to_string(p.at.size()) +
                      " components, the case is " + std::to_string(D) + "D");
    ProbePoint<D> q{p.name, Vec<D>::Zero(), {}};
    for (int k = 0; k < D; ++k) q.point[k] = Real(p.at[static_cast<std::size_t>(k)]);
    if (!p.normal.empty()) {
      if (p.normal.size() != D)
        throw CaseError("probe '" + p.name + "': 'normal' has " + std::to_string(p.normal.size()) +
                        " components, the case is " + std::to_string(D) + "D");
      Vec<D> n;
      for (int k = 0; k < D; ++k) n[k] = Real(p.normal[static_cast<std::size_t>(k)]);
      if (!(n.norm() > 0)) throw CaseError("probe '" + p.name + "': 'normal' is zero");
      q.point += Real(offset) * n.normalized();
    }
    q.samples = {q.point};
    if (p.size > 0) {
      // The face runs along the wall, perpendicular to the normal, centred on the probe.
      if constexpr (D != 2) {
        throw CaseError("probe '" + p.name + "': 'size' (a sensor face) is supported in 2D cases only");
      } else {
        if (p.normal.empty()) throw CaseError("probe '" + p.name + "': 'size' needs 'normal' (the face lies across it)");
        const Vec<2> n = Vec<2>(Real(p.normal[0]), Real(p.normal[1])).normalized();
        const Vec<2> along(-n.y(), n.x());
        const double dx = params.real("dx");
        const int count = std::max(2, int(std::ceil(p.size / dx)) + 1);
        q.samples.clear();
        for (int k = 0; k < count; ++k)
          q.samples.push_back(q.point + Real(p.size * (double(k) / (count - 1) - 0.5)) * along);
      }
    }
    out.push_back(q);
  }
  return out;
}

bool run_plot_script(const std::string& script, const std::vector<std::string>& args) {
  // The scripts read the experiments from SPH_DATA_DIR, the same folder the app reads.
  const auto& r = resources();
  std::string cmd = "SPH_DATA_DIR='" + r.data.string() + "' " + std::string(SPH_PYTHON) + " '" +
                    (r.scripts / script).string() + "'";
  for (const auto& a : args) cmd += " '" + a + "'";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::cerr << "warning: figure script failed (" << cmd << ")\n";
    return false;
  }
  return true;
}

namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}

/// Sampling on a regular grid of times k * interval: due() is true at the first step at or
/// after each grid time; the grid is the same for a restarted run.
struct Schedule {
  double interval = 0;
  long long next = 0;
  void start(double t) { next = interval > 0 ? static_cast<long long>(std::floor(t / interval + 1e-9)) + 1 : 0; }
  bool due(double t) const { return interval > 0 && t >= double(next) * interval - 1e-12; }
  void advance(double t) {
    while (due(t)) ++next;
  }
};

template <int D>
class Run {
 public:
  Run(const CaseDefinition<D>& def, ParameterSet params, const RunOptions& opt, RunControl* control)
      : def_(def), params_(std::move(params)), opt_(opt), control_(control),
        dir_(opt.restart ? *opt.restart : opt.out_dir), xdmf_(dir_ / "particles.xdmf", D), probes_({"t"}),
        ranks_(opt.ranks), root_(!ranks_ || ranks_->rank() == 0) {
    if (control_) control_->dir = dir_;
  }

  int execute() {
    // Everything that can be wrong with the input is found before the output folder is touched.
    sim_ = def_.build(params_);
    probes_def_ = probe_points<D>(params_);
    check_probes();
    // Over several ranks rank 0 alone writes, from the whole run gathered into a simulation of
    // the case as laid (Simulation::gather); every rank steps its own region.
    if (ranks_ && root_) whole_ = def_.build(params_);
    distribute();
    on_root([&] { prepare_folder(); });
    std::vector<std::string> header{"t"};
    for (const auto& p : probes_def_) header.push_back(p.name);
    probes_ = io::TimeSeries(header);
    if (def_.series) series_specs_ = def_.series(params_);
    for (const auto& s : series_specs_) {
      std::vector<std::string> h{"t"};
      h.insert(h.end(), s.columns.begin(), s.columns.end());
      series_.emplace_back(h);
    }
    const double end_time = params_.real("end_time");
    if (opt_.restart) {
      restore();
    } else {
      sim_->initialize();
      if (def_.prepare) def_.prepare(*sim_, params_);
    }

    snapshots_.interval = params_.real("output.snapshot_interval");
    probe_clock_.interval = params_.real("output.probe_interval");
    checkpoint_clock_.interval = params_.real("output.checkpoint_interval");
    extra_times_ = params_.vector("output.snapshot_times");
    snapshots_.start(sim_->time());
    probe_clock_.start(sim_->time());
    checkpoint_clock_.start(sim_->time());
    while (next_extra_ < extra_times_.size() && extra_times_[next_extra_] <= sim_->time() + 1e-12) ++next_extra_;

    if (!opt_.restart) {
      sample();
      snapshot();
    }
    const auto& P = view().particles();
    std::cerr << "[" << def_.name << "] " << P.size() << " particles (" << P.count(Kind::fluid)
              << " fluid), dx = " << params_.real("dx") << " m, " << omp_get_max_threads() << " threads"
              << (ranks_ ? " on each of " + std::to_string(ranks_->size()) + " ranks" : std::string()) << ", to t = "
              << end_time << " s, output in " << dir_.string() << "\n";

    const auto wall0 = std::chrono::steady_clock::now();
    auto last_progress = wall0;
    const long long step0 = sim_->step_count();
    const double t0 = sim_->time();
    const double progress_every = params_.real("output.progress_interval");
    sim_->reset_phase_times();
    double output_seconds = 0;  // probes, snapshots, checkpoints inside the loop
    while (sim_->time() < end_time - 1e-12) {
      sim_->step();
      const double t = sim_->time();
      if (sim_->failure()) {
        snapshot();
        flush();
        std::cerr << "\nerror: simulation stopped: " << *sim_->failure() << "\n"
                  << "the last state is in " << (dir_ / "particles.xdmf").string() << "\n";
        if (control_) control_->failure = *sim_->failure();
        return 3;
      }
      const auto output0 = std::chrono::steady_clock::now();
      if (probe_clock_.due(t)) {
        sample();
        probe_clock_.advance(t);
      }
      bool snap = snapshots_.due(t);
      snapshots_.advance(t);
      while (next_extra_ < extra_times_.size() && t >= extra_times_[next_extra_] - 1e-12) {
        snap = true;
        ++next_extra_;
      }
      if (snap) snapshot();
      if (checkpoint_clock_.due(t)) {
        checkpoint();
        checkpoint_clock_.advance(t);
      }
      const auto now = std::chrono::steady_clock::now();
      output_seconds += std::chrono::duration<double>(now - output0).count();
      const double since = std::chrono::duration<double>(now - last_progress).count();
      if (since >= progress_every) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - wall0).count();
        const double rate = double(sim_->step_count() - step0) / wall;
        const double eta = (end_time - t) / ((t - t0) / wall);
        if (control_ && control_->progress)
          control_->progress(RunProgress{t, end_time, sim_->step_count(), sim_->last_dt(), rate,
                                         view().particles().size(), eta});
        else if (root_)
          std::fprintf(stderr, "[%s] t = %.4f / %.4f s  step %lld  dt %.2e s  %.0f steps/s  %zu particles  ETA %s%s",
                       def_.name.c_str(), t, end_time, sim_->step_count(), sim_->last_dt(), rate,
                       view().particles().size(), clock_text(eta).c_str(), isatty(2) ? "   \r" : "\n");
        std::fflush(stderr);
      }
      if (stop_requested()) {
        if (last_snapshot_step_ != sim_->step_count()) snapshot();
        checkpoint();
        if (root_)
          std::fprintf(stderr, "\n[%s] stopped at t = %.4f s (step %lld); --restart %s continues it\n",
                       def_.name.c_str(), sim_->time(), sim_->step_count(), dir_.string().c_str());
        return 130;
      }
    }
    if (last_snapshot_step_ != sim_->step_count()) snapshot();
    checkpoint();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const std::size_t ever_entered = sim_->ever_entered();  // collective
    const auto per_rank = rank_costs(output_seconds);       // collective
    if (!root_) return 0;
    const auto& whole = view();
    std::fprintf(stderr, "\n[%s] done: t = %.4f s, %lld steps in %.1f s wall (%.0f steps/s), %zu fluid particles ever inside a solid\n",
                 def_.name.c_str(), sim_->time(), sim_->step_count() - step0, wall,
                 double(sim_->step_count() - step0) / wall, ever_entered);
    // What the comparison tables quote: the cost of this run (of this leg, after a restart).
    std::ostringstream summary;
    summary << "particles = " << whole.particles().size() << "\nfluid_particles = "
            << whole.particles().count(Kind::fluid) << "\nsteps = " << sim_->step_count() - step0
            << "\n# neighbour lists built (fewer than steps with a Verlet skin, neighbour_skin)\nneighbour_builds = "
            << sim_->neighbour_builds() << "\nend_time = " << sim_->time() << "\nwall_seconds = " << wall << "\nthreads = " << omp_get_max_threads()
            << "\nranks = " << (ranks_ ? ranks_->size() : 1) << "\nrestarted = " << (opt_.restart ? "true" : "false")
            << "\n# distinct fluid particles found inside a wall or body at any step of the run\nfluid_ever_inside = "
            << ever_entered << "\n"
            << "\n# wall seconds in each phase of the steps (sph::Phase) and in the output, this leg\n[phases]\n";
    for (std::size_t k = 0; k < sim_->phase_times().seconds.size(); ++k)
      summary << phase_names[k] << " = " << sim_->phase_times().seconds[k] << "\n";
    summary << "output = " << output_seconds << "\n";
    if (!per_rank.empty()) {
      // Where a distributed run's time goes, rank by rank: a rank that waits for another shows
      // the wait in the phase that ends in a reduction (exchange, crossings, output).
      auto row = [&](std::string_view key, std::size_t k) {
        summary << key << " = [";
        for (std::size_t r = 0; r < per_rank.size(); ++r) summary << (r ? ", " : "") << per_rank[r][k];
        summary << "]\n";
      };
      summary << "\n# each rank's own particles, its halo's copies and its lists built, at the end\n[per_rank]\n";
      row("owned", 0);
      row("halo", 1);
      row("neighbour_builds", 2);
      summary << "\n# each rank's wall seconds in each phase, this leg\n[per_rank.phases]\n";
      const std::size_t phases = sim_->phase_times().seconds.size();
      for (std::size_t k = 0; k < phases; ++k) row(phase_names[k], 3 + k);
      row("output", 3 + phases);
    }
    io::write_text_atomically(dir_ / "summary.toml", summary.str());
    if (def_.report) def_.report(params_, dir_);
    if (def_.figures && params_.boolean("output.figures")) def_.figures(params_, dir_);
    return 0;
  }

 private:
  void prepare_folder() {
    if (opt_.restart) {
      if (!fs::exists(dir_ / "checkpoint.h5"))
        throw CaseError("--restart '" + dir_.string() + "': no checkpoint.h5 in that folder");
    } else {
      if (fs::exists(dir_) && !fs::is_empty(dir_)) {
        if (!opt_.overwrite)
          throw CaseError("output folder '" + dir_.string() +
                          "' exists and is not empty; pass --overwrite to replace it or choose another --out");
        fs::remove_all(dir_);
      }
    }
    // A folder that cannot be made is a bad --out (exit 2), said before any work.
    std::error_code ec;
    fs::create_directories(dir_ / "snapshots", ec);
    if (ec)
      throw CaseError("--out '" + dir_.string() + "': cannot create the output folder (" + ec.message() + ")");
    io::write_text_atomically(dir_ / "case.toml", "# effective case of " + def_.name +
                                                      " (every key; read back by --restart)\n" +
                                                      params_.to_toml());
  }

  /// A probe must read in the fluid's domain, outside every fixed wall: one in a wall or beyond the
  /// tank would read a wall particle's pressure or nothing, silently.
  void check_probes() const {
    const auto& S = sim_->settings();
    auto where = [](const Vec<D>& x) {
      std::string s = "(";
      for (int d = 0; d < D; ++d) s += (d ? ", " : "") + number_text(x[d]);
      return s + ")";
    };
    for (const auto& p : probes_def_)
      for (const auto& x : p.samples) {
        if ((x.array() < S.domain_lo.array()).any() || (x.array() > S.domain_hi.array()).any())
          throw CaseError("probes: probe '" + p.name + "' reads at " + where(x) + " m, outside the domain " +
                          where(S.domain_lo) + " - " + where(S.domain_hi) + " m");
        for (const auto& b : sim_->boundaries())
          if (!b.rigid && b.solid.signed_distance && b.solid.signed_distance(x) > 0)
            throw CaseError("probes: probe '" + p.name + "' reads at " + where(x) + " m, inside the wall '" + b.name +
                            "' (give `at` on the wall's surface and `normal` into the fluid)");
      }
  }

  void restore() {
    io::CheckpointMeta meta;
    try {
      // Every rank reads the whole checkpoint (written by any number of ranks: it is the whole
      // run's) and keeps its own region of it.
      meta = io::read_simulation_checkpoint<D>(dir_ / "checkpoint.h5", *sim_);
    } catch (const std::runtime_error& e) {
      throw CaseError("--restart '" + dir_.string() + "': " + e.what());
    }
    sim_->initialize(true);
    const double t = meta.time;
    if (fs::exists(dir_ / "probes.csv")) {
      probes_ = io::TimeSeries::load(dir_ / "probes.csv");
      probes_.truncate_after(t);
    }
    for (std::size_t k = 0; k < series_specs_.size(); ++k)
      if (fs::exists(dir_ / series_specs_[k].file)) {
        series_[k] = io::TimeSeries::load(dir_ / series_specs_[k].file);
        series_[k].truncate_after(t);
      }
    if (fs::exists(dir_ / "particles.xdmf")) {
      xdmf_ = io::XdmfSeries::load(dir_ / "particles.xdmf");
      xdmf_.truncate_after(t);
    }
    last_snapshot_step_ = meta.step;
    std::cerr << "[" << def_.name << "] restarted from " << (dir_ / "checkpoint.h5").string() << " at t = " << t
              << " s (step " << meta.step << ")\n";
  }

  void sample() {
    gather(false);
    if (!root_) {
      sim_->reset_entered();
      return;
    }
    const Simulation<D>& sim = view();
    const double t = sim.time();
    std::vector<double> row{t};
    // Every probe's sample points in one pass over the particles.
    std::vector<Vec<D>> points;
    for (const auto& p : probes_def_) points.insert(points.end(), p.samples.begin(), p.samples.end());
    const auto values = probe_pressures<D>(sim.particles(), sim.kernel(), points, sim.split());
    std::size_t k = 0;
    for (const auto& p : probes_def_) {
      double sum = 0;
      for (std::size_t s = 0; s < p.samples.size(); ++s) sum += double(values[k++]);
      row.push_back(sum / double(p.samples.size()));
    }
    probes_.append(row);
    for (std::size_t k = 0; k < series_specs_.size(); ++k) {
      const auto& spec = series_specs_[k];
      auto rows = spec.sample_rows ? spec.sample_rows(sim) : std::vector<std::vector<double>>{spec.sample(sim)};
      for (auto& v : rows) {
        v.insert(v.begin(), t);
        series_[k].append(std::move(v));
      }
    }
    // Crossing counts (Simulation::entered) cover the steps since the previous sample.
    sim_->reset_entered();
  }

  void snapshot() {
    gather();
    last_snapshot_step_ = sim_->step_count();
    if (!root_) return;
    char name[64];
    std::snprintf(name, sizeof name, "snapshots/step_%09lld.h5", sim_->step_count());
    io::write_snapshot<D>(dir_ / name, view().particles(), sim_->time(), sim_->step_count());
    xdmf_.add(name, sim_->time(), view().particles().size());
  }

  /// Over several ranks: the run split among them. A treatment that does not run so is the
  /// case's input (exit 2, one message), found by every rank alike.
  void distribute() {
    if (!ranks_) return;
    try {
      sim_->distribute(ranks_);
    } catch (const std::invalid_argument& e) {
      throw CaseError(std::string(e.what()) + " (" + std::to_string(ranks_->size()) + " ranks here)");
    }
  }

  /// Whether the caller asked the run to stop (Ctrl-C in Python): over several ranks, if any rank
  /// was asked, decided by all together (the stop writes a checkpoint, a collective).
  bool stop_requested() {
    if (!control_ || !control_->stop) return false;
    std::vector<double> asked = {control_->stop() ? 1.0 : 0.0};
    if (ranks_) ranks_->max(asked);
    return asked[0] > 0;
  }

  /// Collective: each rank's own particles, halo copies, list builds, phase seconds and output
  /// seconds, on rank 0 (empty elsewhere and on one process).
  std::vector<std::vector<double>> rank_costs(double output_seconds) const {
    if (!ranks_) return {};
    const std::size_t owned = sim_->owned_count();
    std::vector<double> mine = {double(owned), double(sim_->particles().size() - owned), double(sim_->neighbour_builds())};
    for (double s : sim_->phase_times().seconds) mine.push_back(s);
    mine.push_back(output_seconds);
    std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(ranks_->size()));
    to[0].resize(mine.size() * sizeof(double));
    std::memcpy(to[0].data(), mine.data(), to[0].size());
    const auto from = ranks_->exchange(to);
    if (!root_) return {};
    std::vector<std::vector<double>> all;
    for (const auto& bytes : from) {
      std::vector<double> v(bytes.size() / sizeof(double));
      std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
      all.push_back(std::move(v));
    }
    return all;
  }

  /// A distributed run's whole state on rank 0 (whole_), once per step whatever asks for it:
  /// every field (`all`: snapshots, checkpoints), or what a sample reads (gather_state).
  void gather(bool all = true) {
    if (!ranks_ || gathered_step_ == sim_->step_count()) return;
    if (all) {
      sim_->gather(whole_.get());
      gathered_step_ = sim_->step_count();
    } else if (state_step_ != sim_->step_count()) {
      sim_->gather_state(whole_.get());
      state_step_ = sim_->step_count();
    }
  }
  const Simulation<D>& view() const { return whole_ ? *whole_ : *sim_; }

  /// Runs `work` (files, folders) on rank 0 alone; its CaseError, if any, is every rank's.
  void on_root(const std::function<void()>& work) {
    std::string error;
    if (root_) {
      try {
        work();
      } catch (const CaseError& e) {
        if (!ranks_) throw;
        error = e.what();
      }
    }
    if (ranks_) error = ranks_->broadcast(error, 0);
    if (!error.empty()) throw CaseError(error);
  }

  void flush() {
    if (!root_) return;
    probes_.write(dir_ / "probes.csv");
    for (std::size_t k = 0; k < series_specs_.size(); ++k) series_[k].write(dir_ / series_specs_[k].file);
    xdmf_.write();
  }

  void checkpoint() {
    // The time series first: a run killed at any instant then has on disk a checkpoint at t_c and
    // series that reach at least t_c, which --restart cuts back to t_c and continues. (The other
    // order loses the rows since the last flush if the kill falls between the two writes.)
    flush();
    gather();
    if (root_) io::write_simulation_checkpoint<D>(dir_ / "checkpoint.h5", view());
  }

  const CaseDefinition<D>& def_;
  ParameterSet params_;
  RunOptions opt_;
  RunControl* control_ = nullptr;
  fs::path dir_;
  std::unique_ptr<Simulation<D>> sim_;
  io::XdmfSeries xdmf_;
  io::TimeSeries probes_;
  std::vector<ProbePoint<D>> probes_def_;
  std::vector<TimeSeriesSpec<D>> series_specs_;
  std::vector<io::TimeSeries> series_;
  Schedule snapshots_, probe_clock_, checkpoint_clock_;
  std::vector<double> extra_times_;
  std::size_t next_extra_ = 0;
  long long last_snapshot_step_ = -1;
  std::shared_ptr<Collective> ranks_;
  bool root_ = true;
  std::unique_ptr<Simulation<D>> whole_;  // rank 0 of a distributed run: the whole state, gathered
  long long gathered_step_ = -1, state_step_ = -1;
};

}  // namespace

template <int D>
int run_case(const CaseDefinition<D>& def, int argc, char** argv) {
  auto parse_and_run = [&](std::shared_ptr<Collective> ranks) -> int {
    ParameterSet params = case_parameters(def);
    CommandLine cli(def.name, def.description);
    cli.options.out_dir = fs::path("out") / def.name;
    cli.options.ranks = std::move(ranks);
    if (auto rc = cli.parse(argc, argv, params)) return *rc;
    return run_case(def, std::move(params), cli.options);
  };
#ifdef SPH_HAVE_MPI
  // Started by mpirun (or srun) over several processes: one run over all of them. Every rank
  // reads the same input and makes the same checks, so rank 0 alone speaks for the job (the
  // others would say the same); an error on one rank alone ends every rank.
  MpiSession mpi(argc, argv);
  std::shared_ptr<Collective> ranks = mpi.parallel() ? mpi_world() : nullptr;
  std::streambuf* const kept_err = std::cerr.rdbuf();
  std::streambuf* const kept_out = std::cout.rdbuf();
  if (ranks && ranks->rank() != 0) {
    std::cerr.rdbuf(nullptr);
    std::cout.rdbuf(nullptr);
  }
  const int rc = run_guarded([&]() -> int {
    try {
      return parse_and_run(ranks);
    } catch (const CaseError&) {
      throw;
    } catch (const std::exception& e) {
      if (!ranks) throw;
      std::fprintf(stderr, "error on rank %d of %d: %s\n", ranks->rank(), ranks->size(), e.what());
      mpi_abort(1);
    }
  });
  std::cerr.rdbuf(kept_err);
  std::cout.rdbuf(kept_out);
  return rc;
#else
  return run_guarded([&] { return parse_and_run(nullptr); });
#endif
}

template <int D>
int run_case(const CaseDefinition<D>& def, ParameterSet params, const RunOptions& opt, RunControl* control) {
  if (opt.restart) {
    // A restart continues the run's own case; --set may still change e.g. end_time.
    if (opt.case_file)
      throw CaseError("--restart continues the case stored in '" + (*opt.restart / "case.toml").string() +
                      "'; do not give a case file as well");
    const fs::path dir = *opt.restart;
    if (!fs::exists(dir / "checkpoint.h5") || !fs::exists(dir / "case.toml"))
      throw CaseError("--restart '" + dir.string() +
                      "': not the output folder of a run (it needs checkpoint.h5 and case.toml)");
    params = case_parameters(def);
    params.load_file(dir / "case.toml");
    // A run stored without a time_scheme key ran the predictor-corrector: it continues with it,
    // whatever the case's default scheme, unless --set says otherwise.
    // (Every key a run had is written to its case.toml, so one not set there is one the code
    // did not have then.)
    if (!params.is_set("time_scheme")) params.set_override("time_scheme=predictor_corrector");
    for (const auto& s : opt.sets) params.set_override(s);
  }
  // The case's own checks (a column longer than its tank, a body through a wall) name keys
  // and values; with_origins adds the file and line or the --set each came from.
  const ParameterSet given = params;
  try {
    if (def.derive) def.derive(params);
    if (opt.threads > 0) omp_set_num_threads(opt.threads);
    Run<D> run(def, std::move(params), opt, control);
    return run.execute();
  } catch (const CaseError& e) {
    throw CaseError(given.with_origins(e.what()));
  }
}

template ParameterSet case_parameters<2>(const CaseDefinition<2>&);
template ParameterSet case_parameters<3>(const CaseDefinition<3>&);
template std::vector<ProbePoint<2>> probe_points<2>(const ParameterSet&);
template std::vector<ProbePoint<3>> probe_points<3>(const ParameterSet&);
template int run_case<2>(const CaseDefinition<2>&, int, char**);
template int run_case<3>(const CaseDefinition<3>&, int, char**);
template int run_case<2>(const CaseDefinition<2>&, ParameterSet, const RunOptions&, RunControl*);
template int run_case<3>(const CaseDefinition<3>&, ParameterSet, const RunOptions&, RunControl*);

}  // namespace sph::app
