// SPHERIC Test 2, the 3D dam break against a box (Kleefsman et al. 2005), at the shipped defaults
// at two coarse spacings, dx = 0.05 and 0.04 m (11 and 14 particles over the column's depth), to
// t = 1.0 s: the collapse, the front's run along the floor, the first impact on the box and the
// half second of water against its face after it. What is bounded is what the experiment supports
// at these spacings, each bound with its reason beside it:
// - no fluid particle inside the tank's walls or the box (no tolerance);
// - when the front arrives (at gauge H3, 0.50 m ahead of the column, and at the box's face): not
//   before the experiment's;
// - the face's mean load over 0.5-1.0 s, by the energy the column holds;
// - the first impact's peak at dx = 0.04 m, against an established code's at the same spacing.
// docs/validation.md (*SPHERIC Test 2 in 3D*) has these quantities at four dx from the validation
// command, against the experiment.
#include <catch2/catch.hpp>

#include "cases/dam_break_3d_case.hpp"

#include "running_mean_peak.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

using test::mean_peak;

/// Columns of a CSV file whose comment lines start with '#' (the experiment's file).
std::map<std::string, std::vector<double>> read_columns(const fs::path& file) {
  std::ifstream in(file);
  REQUIRE(in.good());
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    if (names.empty()) {
      while (std::getline(ss, cell, ',')) names.push_back(cell);
      continue;
    }
    for (std::size_t k = 0; std::getline(ss, cell, ','); ++k) out[names.at(k)].push_back(std::stod(cell));
  }
  return out;
}

/// The first time column `col` of `s` exceeds `level`; NaN where it never does.
double first_above(const io::TimeSeries& s, std::size_t col, double level) {
  for (const auto& row : s.rows())
    if (row[col] > level) return row[0];
  return std::nan("");
}

double first_above(const std::vector<double>& t, const std::vector<double>& v, double level) {
  for (std::size_t i = 0; i < t.size(); ++i)
    if (v[i] > level) return t[i];
  return std::nan("");
}

/// Mean of column `col` over the samples with t0 <= t <= t1.
double window_mean(const io::TimeSeries& s, std::size_t col, double t0, double t1) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& row : s.rows())
    if (row[0] >= t0 && row[0] <= t1) {
      sum += row[col];
      ++n;
    }
  return n ? sum / double(n) : std::nan("");
}

struct Run {
  double dx = 0;
  double inside_walls = 0, inside_box = 0;
  double h3_wet = 0, p1_arrival = 0;  // [s]
  double p1_mean = 0;                 // [Pa] over 0.5-1.0 s
  double p1_peak = 0, p1_peak_time = 0;
};

Run run(double dx) {
  const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_dam_break_3d_" + stamp);
  std::vector<std::string> args{"dam_break_3d", "--out", out.string(), "--set", "dx=" + std::to_string(dx), "--set",
                                "end_time=1.0", "--set", "output.figures=false", "--set",
                                "output.snapshot_interval=0", "--set", "output.checkpoint_interval=10"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const int rc = app::run_case(app::dam_break_3d_case(), static_cast<int>(argv.size()), argv.data());
  // Exit code 0: the run reached t = 1.0 s with every fluid particle finite and inside the domain.
  REQUIRE(rc == 0);
  Run r;
  r.dx = dx;
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  for (const auto& row : walls.rows()) {
    r.inside_walls = std::max(r.inside_walls, row[1]);
    r.inside_box = std::max(r.inside_box, row[2]);
  }
  const auto probes = io::TimeSeries::load(out / "probes.csv");    // t, P1, ..., P8
  const auto heights = io::TimeSeries::load(out / "heights.csv");  // t, H1, ..., H4
  r.h3_wet = first_above(heights, 3, 0.01);
  r.p1_arrival = first_above(probes, 1, 1000);
  r.p1_mean = window_mean(probes, 1, 0.5, 1.0);
  std::tie(r.p1_peak, r.p1_peak_time) = mean_peak(probes, 1, 0.01);
  fs::remove_all(out);
  std::cerr << "[dam_break_3d] dx = " << dx << " m: H3 wet at " << r.h3_wet << " s, P1 > 1 kPa at " << r.p1_arrival
            << " s, P1 mean 0.5-1.0 s " << r.p1_mean / 1000 << " kPa, P1 peak (10 ms mean) " << r.p1_peak / 1000
            << " kPa at " << r.p1_peak_time << " s, inside walls " << r.inside_walls << ", inside box " << r.inside_box
            << "\n";
  return r;
}

}  // namespace

TEST_CASE("3D dam break against a box (SPHERIC Test 2): no particle in the walls, the front not early, the face's "
          "load within the column's head, the impact no harder than DualSPHysics', dx = 0.05 and 0.04 m",
          "[validation][dam_break_3d]") {
  const auto exp = read_columns(fs::path(SPH_TEST_DATA_DIR) / "experiments" / "spheric_test2_kleefsman2005_exp.csv");
  const double exp_h3 = first_above(exp.at("t"), exp.at("H3"), 0.01);    // 0.194 s
  const double exp_p1 = first_above(exp.at("t"), exp.at("P1"), 1000.0);  // 0.394 s
  const Run coarse = run(0.05), fine = run(0.04);
  for (const Run* r : {&coarse, &fine}) {
    INFO("dx = " << r->dx << " m");
    // No fluid particle inside the tank's walls or the box at any sample (every 1 ms). No
    // tolerance: a crossing is a failure of the treatment.
    CHECK(r->inside_walls == 0);
    CHECK(r->inside_box == 0);
    // Late, not early: a front resolved by 11-14 particles over the column's depth advances more
    // slowly than the water's (the 2D dam break's front at H/dx = 11 is 1.54 H out at t sqrt(g/H) =
    // 1.69 where finer runs reach 1.85-2.01 H, docs/dam_break_3d.md), so it must not arrive before
    // the experiment's, less the 0.02 s by which the experiment's clock may lead the release (the
    // reservoir's first centimetre falls 0.02-0.03 s later in every run, at every dx: *The late
    // collapse*).
    CHECK(r->h3_wet > exp_h3 - 0.02);
    CHECK(r->p1_arrival > exp_p1 - 0.02);
    // The face's mean load over 0.5-1.0 s: water stands against the face (the experiment's mean is
    // 4.1 kPa) and its pressure there cannot exceed the column's total head at the probe's height,
    // rho g (H - z) = 1000 x 9.81 x (0.55 - 0.021) = 5.19 kPa (Bernoulli along the flow, which only
    // loses energy). How near the experiment the coarse runs read is reported by docs/validation.md,
    // not bounded: the mean does not yet settle with dx there.
    CHECK(r->p1_mean > 0);
    CHECK(r->p1_mean < 1000 * 9.81 * (0.55 - 0.021));
  }
  // The first impact's 10 ms peak at the case's dx = 0.04 m, no higher than DualSPHysics 5.4's on
  // the same case and spacing with the physics matched (Wendland, h = 1.33 dx, c0 = 40 m/s, alpha
  // = 0.08, dynamic walls): 29.7 kPa on its own geometry, 32.4 kPa on these particles laid on our
  // lattice (docs/dam_break_3d.md, *The first impact*). The experiment's 10.2 kPa is not the bound:
  // at these spacings the weakly compressible impact is a water hammer of order rho c0 U, whose
  // height moves by a third with the particles' arrangement. The arrival is not extrapolated in
  // dx: with these walls it does not fall with dx, and the 0.02 s of the experiment's clock is
  // most of its lag (docs/validation.md, *Convergence in dx*; docs/dam_break_3d.md, *The late
  // collapse*).
  std::cerr << "[dam_break_3d] H3 wet at " << coarse.h3_wet << ", " << fine.h3_wet << " s (experiment " << exp_h3
            << "); P1 > 1 kPa at " << coarse.p1_arrival << ", " << fine.p1_arrival << " s (experiment " << exp_p1
            << ")\n";
  CHECK(fine.p1_peak < 29.7e3);
}
