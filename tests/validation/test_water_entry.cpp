// Water entry of a cylinder at a coarse resolution (D/dx = 11), the app's own case: the
// penetration depth against Sun et al. (2018)'s delta+-SPH at D/dx = 200 where it agrees with
// their BEM solution, within the two references' band where they part, and no fluid particle
// inside the cylinder or the tank walls.
#include <catch2/catch.hpp>

#include "cases/water_entry_case.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph;

TEST_CASE("water entry at D/dx = 11 against Sun et al. 2018 SPH and BEM to t sqrt(g/D) = 1.75", "[validation][coupling]") {
  const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_water_entry_" + stamp);
  // t sqrt(g/D) = 1.9 is t = 0.2012 s.
  std::vector<std::string> args{"water_entry", "--out", out.string(), "--set", "dx=0.01", "--set", "end_time=0.205",
                                "--set", "output.figures=false", "--set", "output.snapshot_interval=0",
                                "--set", "output.snapshot_times=[]"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  REQUIRE(app::run_case(app::water_entry_case(), static_cast<int>(argv.size()), argv.data()) == 0);
  const auto pen = io::TimeSeries::load(out / "penetration.csv");
  std::vector<double> t, depth;
  for (const auto& row : pen.rows()) {
    t.push_back(row[0]);
    depth.push_back(row[1]);
  }
  const auto sun = app::sun2018_sph_curve(SPH_TEST_DATA_DIR);
  const auto bem = app::sun2018_bem_curve(SPH_TEST_DATA_DIR);
  const double D = 0.11, dx = 0.01;
  // The resolution's own scale: the free surface and the cylinder's outline are each placed to
  // about half a particle spacing, dx/2 = 0.045 D at D/dx = 11.
  const double half_dx = 0.5 * dx / D;
  // To t* = 1.0 Sun et al.'s SPH (D/dx = 200) and their BEM solution agree within 0.025 D
  // (docs/validation.md, *Water entry*): the depth is known there to about that, and ours must be
  // within half a particle spacing of it in the RMS.
  const double rms_early = app::penetration_rms_error(t, depth, D, sun, 1.0) * sun.at(1.0);
  INFO("RMS of depth/D against Sun et al. 2018 SPH over t* in [0, 1.0]: " << rms_early << " D");
  CHECK(rms_early < half_dx);
  // Later the two references part (by 0.16 D at t* = 1.75) and the convergence study finds our
  // depth moving from the SPH curve toward the BEM curve and the experiment from D/dx = 11 to
  // 44: there the test asks that the depth lie within the band the two references span, widened
  // by dx/2 on each side. The BEM curve ends at t* = 1.81.
  const double scale = std::sqrt(9.81 / D), t0 = app::contact_time(t, depth);
  app::PenetrationCurve run;  // ours, as t* from first contact and depth/D
  for (std::size_t k = 0; k < t.size(); ++k) {
    run.t_star.push_back((t[k] - t0) * scale);
    run.depth_star.push_back(depth[k] / D);
  }
  REQUIRE(run.t_star.back() > 1.75);
  for (double ts : {1.25, 1.5, 1.75}) {
    const double lo = std::min(sun.at(ts), bem.at(ts)) - half_dx, hi = std::max(sun.at(ts), bem.at(ts)) + half_dx;
    const double ours = run.at(ts);
    INFO("t* = " << ts << ": depth/D " << ours << ", Sun et al. SPH " << sun.at(ts) << ", BEM " << bem.at(ts));
    CHECK(ours > lo);
    CHECK(ours < hi);
  }
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  double inside = 0;
  for (const auto& row : walls.rows()) inside = std::max(inside, row[1]);
  CHECK(inside == 0);
  fs::remove_all(out);
}
