// Still water, every boundary treatment, to t = 2 s at a coarse resolution: no fluid particle
// may cross a wall, and the treatments that carry the hydrostatic pressure into the wall must read
// it at the bottom probe.
#include <catch2/catch.hpp>

#include "cases/still_water_case.hpp"

#include <sph/boundary/registry.hpp>
#include <sph/io/time_series.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>

namespace fs = std::filesystem;
using namespace sph;

namespace {

struct StillWater {
  double bottom_error;  // mean over t in [1.5, 2] s of the bottom probe, relative to rho0 g (H - y_probe)
  double max_inside;    // most fluid particles inside a wall at any sample
  double noise;         // mean near-wall noise over t in [1.5, 2] s
};

StillWater run_still_water(const std::string& treatment, const std::string& repulsion = "always") {
  static const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_still_" + stamp) / (treatment + "_" + repulsion);
  fs::remove_all(out);
  // A 0.6 m x 0.3 m pool at dx = 0.02 m (15 particles deep), c0 = 40 m/s as in the dam break.
  std::vector<std::string> args{"still_water", "--out", out.string(), "--set", "boundary=" + treatment,
                                "--set", "dx=0.02", "--set", "water.depth=0.3", "--set", "tank.length=0.6",
                                "--set", "tank.height=0.4", "--set", "probes=[{name=\"bottom\", at=[0.3, 0.0], normal=[0.0, 1.0]}]",
                                "--set", "output.figures=false", "--set", "output.snapshot_interval=0",
                                "--set", "repulsion=" + repulsion};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  REQUIRE(app::run_case(app::still_water_case(), static_cast<int>(argv.size()), argv.data()) == 0);
  const auto probes = io::TimeSeries::load(out / "probes.csv");
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  const double expected = 1000 * 9.81 * (0.3 - 1.5 * 0.02);
  StillWater r{0, 0, 0};
  double sum = 0;
  int n = 0;
  for (const auto& row : probes.rows())
    if (row[0] >= 1.5) {
      sum += row[1];
      ++n;
    }
  r.bottom_error = (sum / n - expected) / expected;
  double noise = 0;
  int m = 0;
  for (const auto& row : walls.rows()) {
    r.max_inside = std::max(r.max_inside, row[1]);
    if (row[0] >= 1.5) {
      noise += row[2];
      ++m;
    }
  }
  r.noise = noise / m;
  fs::remove_all(out);
  return r;
}

}  // namespace

TEST_CASE("still water: no treatment lets a particle through a wall in 2 s", "[validation]") {
  for (const std::string& treatment : sph::boundary_treatment_names()) {  // every registered one
    const auto r = run_still_water(treatment);
    INFO(treatment << ": bottom pressure error " << 100 * r.bottom_error << " %, near-wall noise " << r.noise);
    CHECK(r.max_inside == 0);
    if (treatment == "dynamic" || treatment == "generalized_wall" || treatment == "ghost_mirror") {
      // 3%, the foundation's bound: these treatments give the wall the fluid's pressure (dynamic
      // by continuity, generalized_wall with the hydrostatic term, ghost_mirror by copying it to
      // the mirror image), so the bottom probe must read
      // hydrostatic; the mean over 0.5 s (8 periods 4H/c0 of the tank's acoustic mode) removes
      // the ringing. coupled_dynamic and repulsive_lj push the first fluid row off the wall with
      // their repulsive force even at rest; their bottom pressure is reported in
      // docs/boundary_treatments.md, "Still water", not asserted.
      CHECK(std::abs(r.bottom_error) < 0.03);
    }
  }
}

TEST_CASE("still water: coupled_dynamic with the contact repulsion reads hydrostatic at the bottom", "[validation]") {
  // repulsion = "contact" subtracts eq (15)'s value at the lattice spacing, so at rest it no
  // longer holds the first row off the wall (its bottom pressure against the paper's reading:
  // studies/still_water/results.md, "Four readings of the soft repulsion"). The same 3% bound as
  // the treatments that carry the fluid's pressure into the wall.
  const auto r = run_still_water("coupled_dynamic", "contact");
  INFO("coupled_dynamic, contact: bottom pressure error " << 100 * r.bottom_error << " %, near-wall noise " << r.noise);
  CHECK(r.max_inside == 0);
  CHECK(std::abs(r.bottom_error) < 0.03);
}
