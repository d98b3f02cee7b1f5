// A case run over the ranks of mpirun against the same case on one process (docs/parallel.md):
//   mpirun -np R distributed_run CASE STEPS TOLERANCE [key=value ...]
// Every rank runs the case on its own first (the reference), then all run it together
// (Simulation::distribute). Rank 0 gathers every fluid particle of the distributed run by id and
// prints the largest differences from the reference in position [m], velocity [m/s] and density
// [kg/m^3] after STEPS steps, with the times and the bodies' poses; exit 1 when the position's
// exceeds TOLERANCE [m] or the clocks differ by more than 1e-9 s.
//   mpirun -np R distributed_run hangs|dies
// The last rank hangs or dies while the others wait for it: the job must end with a message.
// With SPH_NO_REFERENCE set, the one-process run is skipped and only the times are printed.
#include "cases/dam_break_3d_case.hpp"
#include "cases/dam_break_case.hpp"
#include "cases/still_water_case.hpp"
#include "cases/water_entry_case.hpp"
#include "framework/runner.hpp"

#include <sph/mpi_collective.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <thread>
#include <vector>

namespace {

template <int D>
int compare(const sph::app::CaseDefinition<D>& def, long long steps, double tolerance,
            const std::vector<std::string>& sets) {
  auto world = sph::mpi_world();
  auto make = [&] {
    auto params = sph::app::case_parameters(def);
    for (const auto& s : sets) params.set_override(s);
    if (def.derive) def.derive(params);
    return def.build(params);
  };
  auto record = [](const sph::Simulation<D>& sim, std::vector<double>& out) {
    const auto& P = sim.particles();
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != sph::Kind::fluid || sim.is_halo(i)) continue;
      out.push_back(double(P.id[i]));
      for (int d = 0; d < D; ++d) out.push_back(double(P.x[i][d]));
      for (int d = 0; d < D; ++d) out.push_back(double(P.v[i][d]));
      out.push_back(double(P.rho[i]));
    }
  };
  const std::size_t width = 2 + 2 * D;

  auto clock = [] { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); };
  const bool compared = std::getenv("SPH_NO_REFERENCE") == nullptr;  // a timing of the distributed run alone
  auto one = make();
  one->initialize();
  const double one_start = clock();
  for (long long k = 0; compared && k < steps && !one->failure(); ++k) one->step();
  const double one_seconds = clock() - one_start;
  std::vector<double> reference;
  record(*one, reference);

  auto many = make();
  many->distribute(world);
  many->initialize();
  const double many_start = clock();
  for (long long k = 0; k < steps && !many->failure(); ++k) many->step();
  const double many_seconds = clock() - many_start;
  const auto phases = many->phase_times();
  std::vector<double> mine;
  record(*many, mine);
  const std::size_t owned = many->owned_count(), held = many->particles().size();

  // Every rank's fluid to rank 0.
  std::vector<std::vector<std::byte>> to(static_cast<std::size_t>(world->size()));
  to[0].resize(mine.size() * sizeof(double));
  std::memcpy(to[0].data(), mine.data(), to[0].size());
  const auto from = world->exchange(to);
  std::vector<double> counts = {double(owned), double(held - owned)};
  std::vector<double> all_counts(2 * static_cast<std::size_t>(world->size()), 0.0);
  all_counts[2 * static_cast<std::size_t>(world->rank())] = counts[0];
  all_counts[2 * static_cast<std::size_t>(world->rank()) + 1] = counts[1];
  world->sum(all_counts);
  if (world->rank() != 0) return 0;

  std::map<long long, const double*> by_id;
  for (std::size_t k = 0; k < reference.size(); k += width) by_id[static_cast<long long>(reference[k])] = &reference[k];
  double dx = 0, dv = 0, drho = 0;
  std::size_t seen = 0;
  bool missing = false;
  for (const auto& bytes : from) {
    std::vector<double> got(bytes.size() / sizeof(double));
    std::memcpy(got.data(), bytes.data(), bytes.size());
    for (std::size_t k = 0; k < got.size(); k += width) {
      const auto it = by_id.find(static_cast<long long>(got[k]));
      if (it == by_id.end()) {
        missing = true;
        continue;
      }
      ++seen;
      const double* r = it->second;
      double ex = 0, ev = 0;
      for (int d = 0; d < D; ++d) {
        ex += std::pow(got[k + 1 + d] - r[1 + d], 2);
        ev += std::pow(got[k + 1 + D + d] - r[1 + D + d], 2);
      }
      dx = std::max(dx, std::sqrt(ex));
      dv = std::max(dv, std::sqrt(ev));
      drho = std::max(drho, std::abs(got[k + width - 1] - r[width - 1]));
    }
  }
  std::printf("%s on %d ranks, %lld steps: t = %.9f s (one process %.9f s)\n", def.name.c_str(), world->size(), steps,
              many->time(), one->time());
  for (int r = 0; r < world->size(); ++r)
    std::printf("  rank %d: %.0f own particles, %.0f halo copies\n", r, all_counts[2 * r], all_counts[2 * r + 1]);
  std::printf("  fluid particles: %zu of %zu; largest difference: position %.3e m, velocity %.3e m/s, density %.3e kg/m^3\n",
              seen, by_id.size(), dx, dv, drho);
  for (std::size_t b = 0; b < one->boundaries().size(); ++b)
    if (one->boundaries()[b].rigid)
      std::printf("  body '%s': centre difference %.3e m\n", one->boundaries()[b].name.c_str(),
                  double((one->boundaries()[b].pose.centre - many->boundaries()[b].pose.centre).norm()));
  std::printf("  steps' wall time: one process %.3f s, %d ranks %.3f s (rank 0: exchange %.3f s, neighbours %.3f s)\n",
              one_seconds, world->size(), many_seconds, phases[sph::Phase::exchange], phases[sph::Phase::neighbours]);
  if (!compared) return 0;
  if (one->failure() || many->failure()) {
    std::printf("FAIL: a run stopped: %s\n", (many->failure() ? *many->failure() : *one->failure()).c_str());
    return 1;
  }
  if (missing || seen != by_id.size()) {
    std::printf("FAIL: the ranks' own fluid particles are not the reference's, each once\n");
    return 1;
  }
  if (std::abs(many->time() - one->time()) > 1e-9 || !(dx <= tolerance)) {
    std::printf("FAIL: beyond the tolerance %.1e m or the clocks differ\n", tolerance);
    return 1;
  }
  std::printf("ok\n");
  return 0;
}

}  // namespace

/// A rank that hangs (sleeps) or dies (exits) while the others wait for it in a collective: the
/// job must end with a message within SPH_RANK_TIMEOUT, never hang.
int fault(const std::string& kind) {
  auto world = sph::mpi_world();
  if (world->rank() == world->size() - 1) {
    if (kind == "dies") std::_Exit(3);
    std::this_thread::sleep_for(std::chrono::hours(1));
  }
  std::vector<double> v = {1.0};
  world->sum(v);
  std::printf("the collective returned without the last rank\n");
  return 1;
}

int main(int argc, char** argv) {
  sph::MpiSession session(argc, argv);
  if (argc == 2 && (std::string(argv[1]) == "hangs" || std::string(argv[1]) == "dies")) return fault(argv[1]);
  if (argc < 4) {
    std::fprintf(stderr, "usage: mpirun -np R %s CASE STEPS TOLERANCE [key=value ...]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  const long long steps = std::atoll(argv[2]);
  const double tolerance = std::atof(argv[3]);
  const std::vector<std::string> sets(argv + 4, argv + argc);
  try {
    if (name == "dam_break") return compare<2>(sph::app::dam_break_case(), steps, tolerance, sets);
    if (name == "water_entry") return compare<2>(sph::app::water_entry_case(), steps, tolerance, sets);
    if (name == "still_water") return compare<2>(sph::app::still_water_case(), steps, tolerance, sets);
    if (name == "dam_break_3d") return compare<3>(sph::app::dam_break_3d_case(), steps, tolerance, sets);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    sph::mpi_abort(2);
  }
  std::fprintf(stderr, "unknown case '%s'\n", name.c_str());
  return 2;
}
