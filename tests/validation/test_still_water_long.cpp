// Twenty seconds of still water (the reliability issue, item 5): the pool settled first, then run
// for 20 s with the dam break's default walls, with coupled_dynamic, and with still water's own
// default walls laid in the close packing. No fluid particle may
// enter a wall at any step, the bottom must read hydrostatic within 1% at the end (both the probe
// and the floor's load), and the kinetic energy must fall over the run.
#include <catch2/catch.hpp>

#include "cases/still_water_case.hpp"

#include <sph/io/time_series.hpp>

#include <toml++/toml.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

namespace {

/// Mean of column `col` of `series` over the rows with a <= t <= b.
double mean_between(const io::TimeSeries& series, std::size_t col, double a, double b) {
  double sum = 0;
  int n = 0;
  for (const auto& row : series.rows())
    if (row[0] >= a && row[0] <= b) {
      sum += row[col];
      ++n;
    }
  REQUIRE(n > 0);
  return sum / n;
}

/// What item 5 asks of a 20 s run.
struct LongRun {
  long ever_inside;    // distinct fluid particles inside a wall at any step
  double probe_error;  // bottom probe over the last 0.5 s, relative to rho0 g (H - 1.5 dx)
  double floor_error;  // the floor's load over the last 0.5 s, relative to rho0 g H
  double ke_start, ke_end;  // kinetic energy, means over 0-2 s and 18-20 s [J/m]
};

/// The pool of studies/still_water/results.md, "Twenty seconds of still water": 0.6 m x 0.3 m at
/// dx = 0.02 m, 30 s of settling with damped velocities (sph::settle) before t = 0 so that the
/// initial square lattice has rearranged, then 20 s; `walls` the treatment's --set options.
LongRun run_long(const std::string& name, const std::vector<std::string>& walls) {
  const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_still_long_" + stamp) / name;
  std::vector<std::string> args{
      "still_water", "--out", out.string(), "--threads", "1",
      "--set", "dx=0.02", "--set", "water.depth=0.3", "--set", "tank.length=0.6", "--set", "tank.height=0.4",
      "--set", "end_time=20", "--set", "settle.time=30",
      "--set", "probes=[{name=\"bottom\", at=[0.3, 0.0], normal=[0.0, 1.0]}]",
      "--set", "output.figures=false", "--set", "output.snapshot_interval=0", "--set", "output.probe_interval=0.01"};
  for (const auto& w : walls) {
    args.push_back("--set");
    args.push_back(w);
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  REQUIRE(app::run_case(app::still_water_case(), static_cast<int>(argv.size()), argv.data()) == 0);

  const auto probes = io::TimeSeries::load(out / "probes.csv");
  const auto wall_series = io::TimeSeries::load(out / "walls.csv");
  const auto energy = io::TimeSeries::load(out / "energy.csv");
  const double rho_g = 1000 * 9.81, H = 0.3, dx = 0.02;
  LongRun r{};
  const auto summary = toml::parse_file((out / "summary.toml").string());
  REQUIRE(summary["fluid_ever_inside"].is_integer());
  r.ever_inside = summary["fluid_ever_inside"].value_or(-1L);
  r.probe_error = (mean_between(probes, 1, 19.5, 20.0) - rho_g * (H - 1.5 * dx)) / (rho_g * (H - 1.5 * dx));
  r.floor_error = (mean_between(wall_series, 3, 19.5, 20.0) - rho_g * H) / (rho_g * H);
  r.ke_start = mean_between(energy, 1, 0.0, 2.0);
  r.ke_end = mean_between(energy, 1, 18.0, 20.0);
  fs::remove_all(out.parent_path());
  return r;
}

/// The checks of item 5, with the reasons for the bounds.
void check_still(const LongRun& r) {
  INFO("bottom probe " << 100 * r.probe_error << " %, floor load " << 100 * r.floor_error << " %, KE over 0-2 s "
                       << r.ke_start << " J/m, over 18-20 s " << r.ke_end << " J/m");
  // No particle through a wall at any step (the per-step check, not the samples).
  CHECK(r.ever_inside == 0);
  // 1%: the bound, over the last 0.5 s (many periods 4H/c0 = 0.03 s of the tank's
  // acoustic mode, so the ringing averages out). The probe 1.5 dx above the floor also reads the
  // column's level; the floor's load (walls.csv's floor_pressure) is the column's weight per
  // length whatever gap the wall keeps.
  CHECK(std::abs(r.probe_error) < 0.01);
  CHECK(std::abs(r.floor_error) < 0.01);
  // Decaying: the last 2 s hold less kinetic energy than the first 2 s. In between the energy
  // has bursts (the lattice still rearranging), so the test compares the ends, not every second.
  CHECK(r.ke_end < r.ke_start);
}

}  // namespace

TEST_CASE("still water: 20 s with the dam break's walls, settled first, stays still", "[validation]") {
  // The dam break's generalized_wall: no KGC, the contact spring, the wall's own velocity in
  // continuity, no wall artificial viscosity. About 45 s on one core. Measured on 2026-12-18:
  // probe +0.69%, floor load -0.20%, KE 2.5e-6 J/m over 0-2 s and 6e-8 over 18-20 s.
  check_still(run_long("generalized_wall", {"boundary=generalized_wall", "kgc=false", "wall_contact=on",
                                            "continuity_velocity=wall", "wall_artificial_viscosity=false"}));
}

TEST_CASE("still water: 20 s with coupled_dynamic and the contact repulsion, settled first, stays still", "[validation]") {
  // The dam break's coupled_dynamic with repulsion = contact (eq 15 less its value at dx): the
  // paper's "always" holds the fluid about 0.3 dx off every wall at rest, so the column stands
  // 6 mm high in this narrow pool and the probe reads +2.1% (the floor's load +1.2%;
  // studies/still_water/results.md). About 100 s on one core. Measured on 2026-12-18: probe
  // +0.73%, floor load -0.05%, KE 2.2e-5 J/m over 0-2 s and 3e-8 over 18-20 s.
  check_still(run_long("coupled_dynamic", {"boundary=coupled_dynamic", "kgc=false", "repulsion=contact",
                                           "continuity_velocity=wall", "wall_artificial_viscosity=false"}));
}

TEST_CASE("still water: 20 s with still water's default walls, laid in the close packing and settled, stays still", "[validation]") {
  // Still water's own default (dynamic walls, KGC). From the square lattice its energy does not
  // fall: the lattice slides into the close packing between 4 and 18 s in bursts of 2-4e-5 J/m
  // (studies/still_water/results.md). Laid in that packing (water.lattice = hexagonal) it has
  // nothing to rearrange. About 50 s on one core. Measured on 2026-12-18: probe -0.07%, floor
  // load -0.56%, KE 7.6e-6 J/m over 0-2 s and 6.9e-7 over 18-20 s (flat at 5e-7 to 1e-6 from
  // 9 s on: KGC's unequal pair forces keep a residue that the scheme does not damp).
  check_still(run_long("dynamic_kgc_hexagonal", {"water.lattice=hexagonal"}));
}
