// Water entry of a cylinder at a coarse resolution (D/dx = 11), the app's own case: the
// penetration depth against Sun et al. (2018)'s delta+-SPH at D/dx = 200, and no fluid particle
// inside the cylinder or the tank walls.
#include <catch2/catch.hpp>

#include "cases/water_entry_case.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph;

TEST_CASE("water entry at D/dx = 11 follows Sun et al. 2018 to t sqrt(g/D) = 1.9", "[validation][coupling]") {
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
  const double rms = app::penetration_rms_error(t, depth, 0.11, sun, 1.9);
  INFO("RMS of depth/D against Sun et al. 2018 SPH over t* in [0, 1.9]: " << rms << " of their depth at 1.9");
  // The aim, 5% of the final depth (0.13 D, 1.4 dx here): the reference is a digitised
  // curve (about 1% of the depth) from a run 18 times finer, and at D/dx = 11 the cylinder's
  // outline and the free surface are resolved to about dx. Measured: 0.011 at this resolution
  // with the case defaults (0.012 before bodies out of contact moved by the trapezoidal rule;
  // 0.022 with the paper-strict repulsion and virtual pressure).
  CHECK(rms < 0.05);
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  double inside = 0;
  for (const auto& row : walls.rows()) inside = std::max(inside, row[1]);
  CHECK(inside == 0);
  fs::remove_all(out);
}
