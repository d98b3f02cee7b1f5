// Dam break against a sharp-edged obstacle (Liu, Shao & Chang 2012, section 5.2) at coarse
// resolution with the paper's coupled dynamic treatment and the case's default c0 = 100 m/s, to
// t = 0.6 s (the first impact on the obstacle's face peaks at P1 near t = 0.45 s): no fluid particle
// may enter the obstacle or leave the tank, and the P1 peak at dx = 0.04 and 0.02 m must agree
// within the bound justified below from the finer runs of docs/dam_break_obstacle.md.
//
// The peak is that of P1's running mean over 10 ms (Ho / 50 m/s, the time sound crossed the
// obstacle's height at the paper's c0, kept so that runs at either c0 compare): the raw samples
// carry a water-hammer spike of order rho c0 U (1000 x 100 x 6 = 600 kPa; 397 kPa at dx = 0.01 m)
// whose height is set by the artificial sound speed and which changes with dx without settling
// (raw peaks 265, 216, 397, 455 kPa at dx = 0.04, 0.02, 0.01, 0.005 m). The 10 ms mean reads
// 139.1, 133.0, 138.0 kPa at dx = 0.04, 0.02, 0.01 m and then 93.6 kPa at 0.005 m: it is not
// settled (at c0 = 50 m/s: 84.1, 119.5, 127.7, 77.1 kPa), so the test is a guard of the method at
// the CI resolutions, not a convergence check. There is no measured P1 for this case (the paper
// shows its own runs only): the peak's bounds are a regression test drawn from this code's own
// runs, and say so; the crossings are the test's validation (none is allowed).
#include <catch2/catch.hpp>

#include "cases/dam_break_obstacle_case.hpp"

#include "running_mean_peak.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

struct ObstacleRun {
  int rc = -1;
  double inside_walls = 0;     // most fluid particles inside the tank's walls or the obstacle at any sample
  double inside_obstacle = 0;  // ... inside the obstacle alone
  double p1_peak = 0, p1_peak_time = 0;  // peak of P1's 10 ms running mean [Pa], [s]
  double wall_seconds = 0;
};

using test::mean_peak;

ObstacleRun run_obstacle(double dx) {
  static const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_obstacle_" + stamp) / std::to_string(dx);
  fs::remove_all(out);
  std::vector<std::string> args{"dam_break_obstacle", "--out", out.string(), "--set", "boundary=coupled_dynamic",
                                "--set", "dx=" + std::to_string(dx), "--set", "end_time=0.6", "--set",
                                "output.figures=false", "--set", "output.snapshot_interval=0", "--set",
                                "output.snapshot_times=[]"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const auto t0 = std::chrono::steady_clock::now();
  ObstacleRun r;
  r.rc = app::run_case(app::dam_break_obstacle_case(), static_cast<int>(argv.size()), argv.data());
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.rc != 0) return r;
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  for (const auto& row : walls.rows()) {
    r.inside_walls = std::max(r.inside_walls, row[1]);
    r.inside_obstacle = std::max(r.inside_obstacle, row[2]);
  }
  const auto probes = io::TimeSeries::load(out / "probes.csv");
  std::tie(r.p1_peak, r.p1_peak_time) = mean_peak(probes, 1, 0.01);
  fs::remove_all(out);
  return r;
}

}  // namespace

TEST_CASE("dam break against a sharp-edged obstacle: no particle enters the obstacle, P1 peak regression at dx = 0.04 and 0.02 m",
          "[validation][obstacle]") {
  const ObstacleRun coarse = run_obstacle(0.04);
  const ObstacleRun fine = run_obstacle(0.02);
  for (const auto* r : {&coarse, &fine}) {
    const double dx = r == &coarse ? 0.04 : 0.02;
    INFO("dx = " << dx << " m: P1 peak (10 ms mean) " << r->p1_peak / 1000 << " kPa at t = " << r->p1_peak_time
                 << " s; most fluid inside walls " << r->inside_walls << ", inside the obstacle " << r->inside_obstacle
                 << "; " << r->wall_seconds << " s wall");
    std::cerr << "[obstacle] dx = " << dx << " m: P1 peak (10 ms mean) " << r->p1_peak / 1000 << " kPa at t = "
              << r->p1_peak_time << " s, inside walls " << r->inside_walls << ", inside obstacle "
              << r->inside_obstacle << ", " << r->wall_seconds << " s wall\n";
    // Exit code 0: the run reached t = 0.6 s with every fluid particle finite and inside the
    // domain (the tank and its wall shell: leaving it stops the run with code 3).
    REQUIRE(r->rc == 0);
    // No fluid particle inside the tank's walls or the obstacle at any sample (every 0.2 ms). No
    // tolerance: a crossing is a failure of the treatment.
    CHECK(r->inside_walls == 0);
    CHECK(r->inside_obstacle == 0);
    // The impact happened: the front reaches the face at about 0.42 s at every dx so far.
    CHECK(r->p1_peak_time > 0.40);
    CHECK(r->p1_peak_time < 0.50);
  }
  const double rel = std::abs(coarse.p1_peak - fine.p1_peak) / fine.p1_peak;
  INFO("P1 peak (10 ms mean): " << coarse.p1_peak / 1000 << " kPa at dx = 0.04 m, " << fine.p1_peak / 1000
                                << " kPa at dx = 0.02 m, relative difference " << rel);
  // The bound, from the runs at c0 = 100 m/s (docs/dam_break_obstacle.md, *Results*, and *How much
  // a peak moves for reasons other than dx*; 10 ms-mean P1 peak 139.1, 133.0, 138.0, 93.6 kPa at
  // dx = 0.04, 0.02, 0.01, 0.005 m):
  // - resolution: each halving of dx moved the peak by -4.4%, +3.8% and then -32% (0.01 -> 0.005
  //   m, where the dynamic walls' peak falls too, 113.2 -> 88.5 kPa: the two treatments meet there);
  // - spread at fixed dx: changes that leave the physics alone or nearly (time step cfl_sound
  //   0.2 -> 0.15, c0 100 -> 101 m/s, h 1.33 -> 1.3 dx, probe sampling 0.2 -> 0.1 ms) moved the
  //   dx = 0.04 m peak over 129.4-139.1 kPa and the dx = 0.02 m one over 125.2-133.0 kPa. The
  //   widest gap these allow between the two, (139.1 - 125.2) / 125.2 = 11.1%, is the bound; it
  //   covers the two resolution steps at these dx, not the one below them. (The native build,
  //   -march=native, reads 139.1 and 133.0 as the portable one.)
  CHECK(rel < 0.12);
  // And the dx = 0.02 m peak lies within what the finer runs read, 93.6-138.0 kPa (dx = 0.005 and
  // 0.01 m), widened by the widest move of a variant at fixed dx (139.1 -> 129.4 kPa, 7.0%):
  // 87.0-147.7 kPa.
  INFO("dx = 0.02 m P1 peak against the finer runs' 93.6-138.0 kPa widened by 7%: " << fine.p1_peak / 1000);
  CHECK(fine.p1_peak > 0.93 * 93.6e3);
  CHECK(fine.p1_peak < 1.07 * 138.0e3);
}
