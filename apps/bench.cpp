// Benchmark: any case for a fixed number of steps (or to its end), timed phase by phase.
//   bench [--case dam_break|dam_break_obstacle|still_water|water_entry|floating_box_3d] [CASE.toml]
//         [--steps N | --to-end] [--from T] [--threads T] [--dx DX] [--set key=value]...
// Without --case it times the dam break in the configuration closest to DualSPHysics 5.4's
// (Wendland C2, h = 1.414 dx, artificial viscosity, density diffusion, dynamic walls, no KGC),
// the configuration docs/performance.md compares builds in; with --case, the case as its app runs
// it (its embedded default, or CASE.toml, plus the --set overrides), bodies and Bullet included.
// Without --threads it runs once on 1 thread and once on 2. With --from T the case first runs
// untimed to t = T, so the timing sees a developed flow (from the initial lattice the neighbour
// search is unrepresentatively cheap: every branch repeats). For each run it prints the wall time
// of every phase of the step (sph::Phase), then particles, steps, wall seconds, mean neighbours,
// peak memory and, as its last line, particle_steps_per_second=<value> (all particles x steps /
// wall seconds, of the last run). Output (snapshots, probes) is not timed here: every app writes
// its phases and its output time into summary.toml ([phases]). Not a test: nothing is asserted.
// `--case floating_box_3d` is the 3D case, defined here: the tank of
// apps/examples/floating_box_3d.cpp with its cube floating at rest (set body.edge=0 for still
// water alone). Under `mpirun -np N` (a build with -DSPH_MPI=ON) the case runs over the N ranks:
// rank 0 prints, the particles are the ranks' own summed, the wall time the slowest rank's, and
// a line per rank gives its own particles, its halo's copies and its seconds in each phase.
#include "cases/dam_break_case.hpp"
#include "cases/dam_break_obstacle_case.hpp"
#include "cases/still_water_case.hpp"
#include "cases/water_entry_case.hpp"

#include <coupling/coupled_bodies.hpp>
#include <coupling/rigid_world.hpp>
#include <coupling/shapes.hpp>

#include <btBulletDynamicsCommon.h>

#include <sph/collective.hpp>
#include <sph/geometry.hpp>

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <vector>

using namespace sph::app;

namespace {

/// The value of `--case NAME` or `--case=NAME` in argv, read before the case's keys exist.
std::string case_name(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--case") == 0 && i + 1 < argc) return argv[i + 1];
    if (std::strncmp(argv[i], "--case=", 7) == 0) return argv[i] + 7;
  }
  return "";
}

struct Run {
  int threads = 0;
  long long steps = 0;
  std::size_t particles = 0, fluid = 0;  // over every rank, each particle once
  double wall = 0, simulated = 0, neighbours = 0;
  long long builds = 0;  // neighbour lists built during the run
  sph::PhaseTimes phases;
  // Over several ranks, rank by rank: own particles, halo copies, then the phases' seconds.
  std::vector<std::vector<double>> ranks;
};

/// Every rank's values at rank 0, in rank order (empty elsewhere). Collective.
std::vector<std::vector<double>> at_root(sph::Collective& ranks, const std::vector<double>& mine) {
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(ranks.size()));
  to[0].resize(mine.size() * sizeof(double));
  std::memcpy(to[0].data(), mine.data(), to[0].size());
  const auto from = ranks.exchange(to);
  std::vector<std::vector<double>> all;
  if (ranks.rank() != 0) return all;
  for (const auto& bytes : from) {
    std::vector<double> v(bytes.size() / sizeof(double));
    std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
    all.push_back(std::move(v));
  }
  return all;
}

/// Times `steps` steps (or to the case's end) of sim on `threads` threads.
template <int D>
Run time_run(sph::Simulation<D>& sim, const ParameterSet& params, int threads, long long steps, bool to_end) {
  omp_set_num_threads(threads);
  sim.reset_phase_times();
  const double end = params.real("end_time");
  Run r;
  r.threads = threads;
  const long long builds0 = sim.neighbour_builds();
  const auto t0 = std::chrono::steady_clock::now();
  while (to_end ? sim.time() < end - 1e-12 : r.steps < steps) {
    sim.step();
    ++r.steps;
    if (sim.failure()) throw std::runtime_error(*sim.failure());
  }
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& P = sim.particles();
  std::size_t own = 0, fluid = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (sim.is_halo(i)) continue;
    ++own;
    if (P.kind[i] == sph::Kind::fluid) ++fluid;
  }
  r.particles = own;
  r.fluid = fluid;
  r.simulated = sim.time();
  r.neighbours = sim.neighbours().mean_neighbours();
  r.builds = sim.neighbour_builds() - builds0;
  r.phases = sim.phase_times();
  if (auto* ranks = sim.ranks()) {
    std::vector<double> counts = {double(own), double(fluid)};
    ranks->sum(counts);
    std::vector<double> slowest = {r.wall};
    ranks->max(slowest);
    std::vector<double> mine = {double(own), double(P.size() - own)};
    for (double s : r.phases.seconds) mine.push_back(s);
    r.ranks = at_root(*ranks, mine);
    r.particles = static_cast<std::size_t>(counts[0]);
    r.fluid = static_cast<std::size_t>(counts[1]);
    r.wall = slowest[0];
  }
  return r;
}

/// A fresh simulation of the case, advanced untimed to simulated time `from` on all threads.
template <int D>
std::unique_ptr<sph::Simulation<D>> started(const CaseDefinition<D>& def, const ParameterSet& params, double from,
                                            const std::shared_ptr<sph::Collective>& ranks) {
  auto sim = def.build(params);
  if (ranks) sim->distribute(ranks);
  sim->initialize();
  while (sim->time() < from) {
    sim->step();
    if (sim->failure()) throw std::runtime_error(*sim->failure());
  }
  return sim;
}

void print_run(const Run& r) {
  std::printf("\n# %d thread%s: %lld steps to t = %.6g s in %.3f s wall\n", r.threads, r.threads == 1 ? "" : "s",
              r.steps, r.simulated, r.wall);
  std::printf("%-16s %10s %7s\n", "phase", "seconds", "share");
  for (std::size_t k = 0; k < r.phases.seconds.size(); ++k)
    std::printf("%-16s %10.3f %6.1f%%\n", std::string(sph::phase_names[k]).c_str(), r.phases.seconds[k],
                100 * r.phases.seconds[k] / r.wall);
  const double other = r.wall - r.phases.total();
  std::printf("%-16s %10.3f %6.1f%%\n", "unaccounted", other, 100 * other / r.wall);
  if (!r.ranks.empty()) std::printf("(phases of rank 0; the wall time is the slowest rank's)\n");
  for (std::size_t q = 0; q < r.ranks.size(); ++q) {
    const auto& v = r.ranks[q];
    std::printf("rank %zu: own %.0f, halo %.0f;", q, v[0], v[1]);
    for (std::size_t k = 0; k + 2 < v.size() && k < sph::phase_names.size(); ++k)
      std::printf(" %s %.3f", std::string(sph::phase_names[k]).c_str(), v[k + 2]);
    std::printf("\n");
  }
  std::printf("particle_steps_per_second_threads%d=%.0f\n", r.threads, double(r.particles) * double(r.steps) / r.wall);
}

/// The 3D case: still water in a closed tank (dynamic walls by default) with a cube of density
/// body.density floating flat at rest in the middle (coupled_dynamic with
/// coupling::body_treatment_options(), Bullet free in six degrees of freedom), the geometry of
/// apps/examples/floating_box_3d.cpp. The cube starts at its Archimedes draught, so the timing
/// sees water at rest around a body (it then slowly rolls: flat is unstable at density 500).
CaseDefinition<3> floating_box_3d_case() {
  CaseDefinition<3> def;
  def.name = "floating_box_3d";
  def.description = "3D still water with a floating cube (the floating_box_3d example's tank), for the benchmark.";
  def.defaults.dx = 0.02;
  def.defaults.c0 = 20;  // about 10 sqrt(g depth), as the example
  def.defaults.end_time = 1.0;
  def.defaults.time_scheme = "velocity_verlet";  // as the 3D dam break, the 3D case the apps ship
  def.declare = [](ParameterSet& p) {
    p.declare_real("tank.length", 0.6, "m", "tank length along x (inner)", 0.01, 1e3);
    p.declare_real("tank.width", 0.6, "m", "tank width along y (inner)", 0.01, 1e3);
    p.declare_real("tank.height", 0.45, "m", "tank height (inner; closed)", 0.01, 1e3);
    p.declare_real("water.depth", 0.3, "m", "water depth", 0.001, 1e3);
    p.declare_real("body.edge", 0.15, "m", "the cube's edge; 0 for still water alone", 0, 1e3);
    p.declare_real("body.density", 500, "kg/m^3", "the cube's density", 1, 999.999);
  };
  def.build = [](const ParameterSet& p) {
    using sph::Real;
    using sph::Vec;
    sph::Settings<3> s = sph::app::settings_from<3>(p);
    const double L = p.real("tank.length"), W = p.real("tank.width"), Ht = p.real("tank.height");
    const double H = p.real("water.depth"), a = p.real("body.edge");
    if (H > Ht) throw CaseError("water.depth exceeds tank.height");
    const Real margin = 3 * s.h();
    s.domain_lo = Vec<3>::Constant(-margin);
    s.domain_hi = Vec<3>(Real(L), Real(W), Real(Ht)) + Vec<3>::Constant(margin);
    auto sim = std::make_unique<sph::Simulation<3>>(s);
    const auto tank = sph::box_tank<3>(Vec<3>::Zero(), Vec<3>(Real(L), Real(W), Real(Ht)), 3 * s.h());
    sim->add_boundary("tank", sph::make_boundary_treatment<3>(p.string("boundary"), treatment_options(p)), tank);
    std::vector<const sph::SolidGeometry<3>*> solids{&tank};
    sph::SolidGeometry<3> cube_solid;
    if (a > 0) {
      if (a > std::min(L, W) || a > Ht) throw CaseError("body.edge does not fit in the tank");
      // Flat at its Archimedes draught: the surface raised by the submerged volume.
      const double mass = p.real("body.density") * a * a * a, submerged = mass / p.real("rho0");
      const double surface = H + submerged / (L * W);
      btTransform start;
      start.setIdentity();
      start.setOrigin(btVector3(L / 2, W / 2, surface - submerged / (a * a) + a / 2));
      // The world and the cube live as long as the simulation: the driver (held by it) holds the
      // world, which owns the body.
      auto world = std::make_shared<coupling::RigidWorld>(s.gravity);
      btRigidBody& cube = world->create_body(std::make_unique<btBoxShape>(btVector3(a / 2, a / 2, a / 2)), mass, start);
      auto bodies = std::make_shared<coupling::CoupledBodies<3>>(world);
      cube_solid = coupling::box_solid(coupling::pose_of<3>(cube), Vec<3>::Constant(Real(a / 2)));
      bodies->attach(*sim, cube, "cube",
                     sph::make_boundary_treatment<3>("coupled_dynamic", coupling::body_treatment_options()), cube_solid);
      solids.push_back(&cube_solid);
    }
    sph::fill_box<3>(sim->particles(), s, Vec<3>::Zero(), Vec<3>(Real(L), Real(W), Real(H)), solids);
    sph::set_hydrostatic<3>(sim->particles(), s, Real(H));
    return sim;
  };
  return def;
}

/// Times the case on each thread count and prints the summary (the dimension's part of main).
template <int D>
int bench(const CaseDefinition<D>& def, ParameterSet& params, CommandLine& cli, int argc, char** argv, long long& steps,
          double& dx, bool& to_end, double& from, const std::shared_ptr<sph::Collective>& ranks) {
  if (auto rc = cli.parse(argc, argv, params)) return *rc;
  if (cli.app().count("--dx")) params.set_override("dx=" + std::to_string(dx));
  if (def.derive) def.derive(params);

  const std::vector<int> threads = cli.options.threads > 0 ? std::vector<int>{cli.options.threads} : std::vector<int>{1, 2};
  std::printf("case=%s\n", def.name.c_str());
  std::printf("dimension=%d\n", D);
  std::printf("precision=%s\n", sizeof(sph::Real) == 4 ? "float" : "double");
  std::printf("kernel=%s h_over_dx=%g dx=%g boundary=%s kgc=%s\n", params.string("kernel").c_str(),
              params.real("h_over_dx"), params.real("dx"), params.string("boundary").c_str(),
              params.boolean("kgc") ? "true" : "false");
  if (from > 0) std::printf("from=%g\n", from);
  std::printf("ranks=%d\n", ranks ? ranks->size() : 1);
  std::vector<Run> runs;
  std::unique_ptr<sph::Simulation<D>> sim;
  for (int t : threads) {
    // From t = 0 each thread count times a fresh run; from a developed flow they share one.
    if (!sim || from == 0) {
      omp_set_num_threads(threads.back());
      sim = started<D>(def, params, from, ranks);
    }
    runs.push_back(time_run<D>(*sim, params, t, steps, to_end));
    print_run(runs.back());
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const Run& last = runs.back();
  const double rss_mib = double(usage.ru_maxrss) / 1024.0;
  std::printf("\nparticles=%zu fluid=%zu\n", last.particles, last.fluid);
  std::printf("steps=%lld\n", last.steps);
  std::printf("simulated_time=%g\n", last.simulated);
  std::printf("wall_seconds=%.3f\n", last.wall);
  std::printf("threads=%d\n", last.threads);
  if (runs.size() > 1) std::printf("speedup=%.2f\n", runs.front().wall / last.wall);
  std::printf("mean_neighbours=%.2f\n", last.neighbours);  // in the list: the Verlet skin's pairs too
  std::printf("neighbour_builds=%lld\n", last.builds);
  std::printf("peak_rss_mib=%.1f\n", rss_mib);
  std::printf("peak_bytes_per_particle=%.0f\n", rss_mib * 1024 * 1024 / double(last.particles));
  std::printf("particle_steps_per_second=%.0f\n", double(last.particles) * double(last.steps) / last.wall);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Over the ranks mpirun starts (a build with -DSPH_MPI=ON), rank 0 prints for them all: bad
  // input is found by every rank alike, and a rank that fails alone ends the job through mpirun.
  const auto ranks = sph::launched_ranks();
  if (ranks && ranks->rank() != 0 &&
      (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)))
    return 1;
  return run_guarded([&]() -> int {
    const std::map<std::string, CaseDefinition<2> (*)()> cases = {{"dam_break", dam_break_case},
                                                                   {"dam_break_obstacle", dam_break_obstacle_case},
                                                                   {"still_water", still_water_case},
                                                                   {"water_entry", water_entry_case}};
    const std::string case_3d = "floating_box_3d";
    std::vector<std::string> names;
    for (const auto& [k, v] : cases) names.push_back(k);
    names.push_back(case_3d);
    const std::string name = case_name(argc, argv);
    if (!name.empty() && !cases.count(name) && name != case_3d) {
      std::string known;
      for (const auto& k : names) known += (known.empty() ? "" : ", ") + k;
      throw CaseError("--case " + name + ": not a case (one of " + known + ")");
    }
    CommandLine cli("bench", "Times a case phase by phase for --steps steps (or --to-end) on 1 and 2 threads; last "
                             "line particle_steps_per_second=<value>.");
    long long steps = 200;
    double dx = 0;
    bool to_end = false;
    std::string case_option;
    cli.app()
        .add_option("--case", case_option,
                    "the case to time (default: the dam break in DualSPHysics' configuration; floating_box_3d: 3D)")
        ->check(CLI::IsMember(names));
    cli.app().add_option("--steps", steps, "number of time steps")->check(CLI::PositiveNumber);
    cli.app().add_flag("--to-end", to_end, "run to the case's end_time instead of --steps steps (time to solution)");
    cli.app().add_option("--dx", dx, "particle spacing [m] (same as --set dx=...)")->check(CLI::PositiveNumber);
    double from = 0;
    cli.app()
        .add_option("--from", from,
                    "simulated time [s] to run untimed first, so the timing sees the developed flow, not the initial "
                    "lattice; the thread counts then continue the same run one after another")
        ->check(CLI::NonNegativeNumber);
    if (name == case_3d) {
      const auto def = floating_box_3d_case();
      ParameterSet params = case_parameters(def);
      return bench<3>(def, params, cli, argc, argv, steps, dx, to_end, from, ranks);
    }
    const auto def = cases.at(name.empty() ? "dam_break" : name)();
    ParameterSet params = case_parameters(def);
    if (name.empty()) {
      params.set_override("kernel=wendland_c2");
      params.set_override("h_over_dx=1.414");
      params.set_override("density_diffusion=fourtakas");
      params.set_override("boundary=dynamic");
      params.set_override("kgc=false");
      // DualSPHysics' Verlet scheme evaluates the rates once per step, as velocity Verlet does.
      params.set_override("time_scheme=velocity_verlet");
    }
    return bench<2>(def, params, cli, argc, argv, steps, dx, to_end, from, ranks);
  });
}
