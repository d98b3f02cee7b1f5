// Benchmark: the dam break for a fixed number of steps.
//   bench [--steps N] [--dx DX] [--threads T] [--set key=value]...
// Prints particles, steps, wall seconds, threads, mean neighbours per particle, peak RSS and, as
// its last line, particle_steps_per_second=<value> (all particles x steps / wall seconds).
// The defaults are the configuration closest to DualSPHysics 5.4's (Wendland C2, h = 1.414 dx,
// artificial viscosity, density diffusion, dynamic walls). Not a test: nothing is asserted.
#include "cases/dam_break_case.hpp"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>

using namespace sph::app;

int main(int argc, char** argv) {
  return run_guarded([&]() -> int {
    const auto def = dam_break_case();
    ParameterSet params = case_parameters(def);
    params.set_override("kernel=wendland_c2");
    params.set_override("h_over_dx=1.414");
    params.set_override("density_diffusion=fourtakas");
    params.set_override("boundary=dynamic");
    params.set_override("kgc=false");
    CommandLine cli("bench", "Times the dam break for --steps steps; last line particle_steps_per_second=<value>.");
    long long steps = 200;
    double dx = 0.01;
    cli.app().add_option("--steps", steps, "number of time steps")->check(CLI::PositiveNumber);
    cli.app().add_option("--dx", dx, "particle spacing [m] (same as --set dx=...)")->check(CLI::PositiveNumber);
    if (auto rc = cli.parse(argc, argv, params)) return *rc;
    if (!params.is_set("dx") || cli.app().count("--dx")) params.set_override("dx=" + std::to_string(dx));
    if (cli.options.threads > 0) omp_set_num_threads(cli.options.threads);

    auto sim = def.build(params);
    sim->initialize();
    const auto t0 = std::chrono::steady_clock::now();
    for (long long s = 0; s < steps; ++s) {
      sim->step();
      if (sim->failure()) {
        std::cerr << "error: " << *sim->failure() << "\n";
        return 3;
      }
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto n = sim->particles().size();
    std::printf("precision=%s\n", sizeof(sph::Real) == 4 ? "float" : "double");
    std::printf("kernel=%s h_over_dx=%g dx=%g boundary=%s\n", params.string("kernel").c_str(),
                params.real("h_over_dx"), params.real("dx"), params.string("boundary").c_str());
    std::printf("particles=%zu fluid=%zu\n", n, sim->particles().count(sph::Kind::fluid));
    std::printf("steps=%lld\n", steps);
    std::printf("simulated_time=%g\n", sim->time());
    std::printf("wall_seconds=%.3f\n", wall);
    std::printf("threads=%d\n", omp_get_max_threads());
    std::printf("mean_neighbours=%.2f\n", sim->neighbours().mean_neighbours());
    std::printf("peak_rss_mib=%.1f\n", double(usage.ru_maxrss) / 1024.0);
    std::printf("particle_steps_per_second=%.0f\n", double(n) * double(steps) / wall);
    return 0;
  });
}
