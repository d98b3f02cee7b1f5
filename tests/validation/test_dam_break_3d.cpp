// SPHERIC Test 2, the 3D dam break against a box (Kleefsman et al. 2005), at a coarse dx with the
// case's default dynamic walls, to shortly after the first impact on the box (the experiment's P1,
// on the face that meets the water 0.021 m above the floor, rises at 0.40 s and peaks at
// 0.415 s): the run must end normally with no fluid particle inside the tank's walls or the box,
// and P1's impact (the peak of its 10 ms running mean, and when it comes) must lie within the
// bounds set below from the runs of docs/dam_break_3d.md and from the experiment.
//
// Why a running mean: a weakly compressible run's impact carries a water-hammer spike of order
// rho c0 U whose height is set by the artificial sound speed and the particle spacing, not by the
// flow; 10 ms (about 4 h / U at the test's dx, the time the front takes to cross the kernel, and
// 10 samples of the experiment) is the window the obstacle case's test uses for the same reason.
#include <catch2/catch.hpp>

#include "cases/dam_break_3d_case.hpp"

#include "running_mean_peak.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

using test::mean_peak;

}  // namespace

TEST_CASE("3D dam break against a box (SPHERIC Test 2): no particle in the walls, P1 impact regression at dx = 0.05 m",
          "[validation][dam_break_3d]") {
  const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_dam_break_3d_" + stamp);
  std::vector<std::string> args{"dam_break_3d", "--out", out.string(), "--set", "dx=0.05", "--set",
                                "end_time=0.7", "--set", "output.figures=false", "--set",
                                "output.snapshot_interval=0", "--set", "output.checkpoint_interval=10"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = app::run_case(app::dam_break_3d_case(), static_cast<int>(argv.size()), argv.data());
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Exit code 0: the run reached t = 0.7 s with every fluid particle finite and inside the domain.
  REQUIRE(rc == 0);
  double inside_walls = 0, inside_box = 0;
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  for (const auto& row : walls.rows()) {
    inside_walls = std::max(inside_walls, row[1]);
    inside_box = std::max(inside_box, row[2]);
  }
  const auto [peak, when] = mean_peak(io::TimeSeries::load(out / "probes.csv"), 1, 0.01);
  fs::remove_all(out);
  INFO("P1 peak (10 ms mean) " << peak / 1000 << " kPa at t = " << when << " s; most fluid inside walls "
                               << inside_walls << ", inside the box " << inside_box << "; " << wall << " s wall");
  std::cerr << "[dam_break_3d] dx = 0.05 m: P1 peak (10 ms mean) " << peak / 1000 << " kPa at t = " << when
            << " s, inside walls " << inside_walls << ", inside box " << inside_box << ", " << wall << " s wall\n";
  // No fluid particle inside the tank's walls or the box at any sample (every 1 ms). No
  // tolerance: a crossing is a failure of the treatment.
  CHECK(inside_walls == 0);
  CHECK(inside_box == 0);
  // The impact, against the experiment's P1 (10 ms mean: 10.2 kPa at 0.418 s; the raw series first
  // exceeds 2 kPa at 0.395 s) and this run's own history (docs/dam_break_3d.md, "Runs": the same
  // 10 ms mean reads 26.9 kPa at 0.498 s at dx = 0.05 m and 41.9 kPa at 0.509 s at dx = 0.06 m).
  // When: not before the experiment's rise, 0.40 s; at most 0.56 s, the later of the two coarse
  // runs plus 0.05 s. Both run late because their front is slow: at dx = 0.05 m it is at x = 1.14 m
  // at t = 0.4 s, where the experiment's is already at the box (0.82 m), with 11 particles over the
  // column's depth (the page has the numbers); the bound leaves room for a better run to come earlier.
  CHECK(when > 0.40);
  CHECK(when < 0.56);
  // How high: this is a regression bound, not validation. At this dx the run reads 2.6-4 times the
  // experiment's 10.2 kPa (docs/dam_break_3d.md): the front meets the face as a blunt block of
  // weakly compressible water, a water hammer of order rho c0 U = 1000 x 40 x 3 = 120 kPa raw, not
  // the experiment's rho U^2 ~ 10 kPa, and the four face probes, 0.04 m apart, read nearly the same
  // particles (support 2h = 0.13 m). Nothing here resolves the experiment's impact, so the bounds
  // are drawn around this method's own coarse runs (26.9 kPa at dx = 0.05 m, 41.9 kPa at 0.06 m):
  // at least 0.8 of the experiment's value (a run that reads less has lost the impact), at most
  // 45 kPa (the hammer has grown past the coarser run's). They guard against a change of the
  // method, not against the disagreement with the experiment, which the page reports.
  CHECK(peak > 0.8 * 10.2e3);
  CHECK(peak < 45e3);
}
