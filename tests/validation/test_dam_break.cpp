// Dam break against a vertical wall (Liu, Shao & Chang 2012, section 5.1; Buchner 2002) at coarse
// resolution, dx = 0.02 m (H/dx = 30), to t* = 6 (t = 1.48 s): no fluid particle may cross a wall
// (coupled dynamic walls, the case's default walls, dynamic walls with KGC), and P1 at 0.16 m
// (a Shepard mean of fluid particles 1.5 dx inside the wall; studies/treatments/compare_treatments.py reads the
// same number) follows the converged 2D solution and an independent code window by window.
#include <catch2/catch.hpp>

#include "cases/dam_break_case.hpp"
#include "framework/reference_data.hpp"

#include <sph/io/time_series.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;

namespace {

constexpr double kH = 0.6, kG = 9.81, kRho = 1000;

struct DamBreakRun {
  int rc = -1;
  double crossings = 0;                 // most fluid particles inside a wall at any sample
  double peak = 0, peak_t_star = 0;     // first P1 peak, p / (rho g H), and its t sqrt(g/H)
  std::vector<double> t_star, p_star;   // the P1 series
};

/// The dam break at dx = 0.02 m to t* = 6 with the given boundary treatment (empty: the case's
/// default) and further `key=value` settings, one thread.
DamBreakRun run_dam_break(const std::string& boundary, const std::vector<std::string>& sets = {}) {
  const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  const fs::path out = fs::temp_directory_path() / ("sph_dam_break_" + boundary + "_" + stamp);
  std::vector<std::string> args{"dam_break", "--out", out.string(), "--threads", "1", "--set", "dx=0.02",
                                "--set", "end_time=" + std::to_string(6.0 / std::sqrt(kG / kH)),
                                "--set", "output.figures=false", "--set", "output.snapshot_interval=0"};
  if (!boundary.empty()) args.insert(args.end(), {"--set", "boundary=" + boundary});
  for (const auto& kv : sets) args.insert(args.end(), {"--set", kv});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  DamBreakRun run;
  run.rc = app::run_case(app::dam_break_case(), static_cast<int>(argv.size()), argv.data());
  if (run.rc != 0) return run;
  // walls.csv counts the distinct particles found inside a wall at any step since the last sample.
  const auto walls = io::TimeSeries::load(out / "walls.csv");
  for (const auto& row : walls.rows()) run.crossings = std::max(run.crossings, row[1]);
  const auto probes = io::TimeSeries::load(out / "probes.csv");
  run.peak = -1;
  for (const auto& row : probes.rows()) {
    const double t_star = row[0] * std::sqrt(kG / kH), p_star = row[1] / (kRho * kG * kH);
    run.t_star.push_back(t_star);
    run.p_star.push_back(p_star);
    if (t_star >= 2 && t_star <= 3.5 && p_star > run.peak) {
      run.peak = p_star;
      run.peak_t_star = t_star;
    }
  }
  fs::remove_all(out);
  return run;
}

const DamBreakRun& coupled_run() {
  static const DamBreakRun r = run_dam_break("coupled_dynamic");
  return r;
}

/// Mean of p* over the samples with lo <= t* < hi.
double window_mean(const std::vector<double>& t, const std::vector<double>& p, double lo, double hi) {
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] >= lo && t[k] < hi) {
      sum += p[k];
      ++n;
    }
  return n ? sum / n : std::nan("");
}

/// TrixiParticles' WCSPH reference run read at y = 0.16 m (data/experiments, its source line).
void load_peer(std::vector<double>& t, std::vector<double>& p) {
  for (const auto& [ts, ps] : app::read_reference_columns(fs::path(SPH_TEST_DATA_DIR) / "experiments" /
                                                          "damb_trixiparticles_wcsph_h40_y0.16.csv")) {
    t.push_back(ts);
    p.push_back(ps);
  }
}

}  // namespace

TEST_CASE("dam break with coupled dynamic walls at dx = 0.02 m: no particle crosses a wall up to t* = 6", "[validation]") {
  const auto& r = coupled_run();
  REQUIRE(r.rc == 0);
  INFO("first P1 peak " << r.peak << " at t* " << r.peak_t_star);
  // No tolerance: a crossing is a failure of the treatment.
  CHECK(r.crossings == 0);
}

/// De Courcy et al. 2024's delta-SPH at H/dx = 400 read at 0.16 m (data/experiments, its source line).
void load_decourcy(std::vector<double>& t, std::vector<double>& p) {
  for (const auto& [ts, ps] : app::read_reference_columns(fs::path(SPH_TEST_DATA_DIR) / "experiments" /
                                                          "damb_decourcy2024_dsph_h400_y160mm.csv")) {
    t.push_back(ts);
    p.push_back(ps);
  }
}

// P1 at 0.16 m with the case's default walls against the converged 2D solution at that height
// (issue 16: the experiment's early plateau belongs to another probe convention): the RMS
// difference of the window means over t* 2.6-2.8, 2.8-3.0, 3.0-3.5, 3.5-4.5, 4.5-5.5. It replaces
// the first-peak test, whose bound at 0.16 m was withdrawn.
TEST_CASE("dam break at dx = 0.02 m, default walls: P1 follows De Courcy et al.'s converged curve", "[validation]") {
  static const DamBreakRun r = run_dam_break("");  // the case's defaults: generalized_wall, kgc = false
  REQUIRE(r.rc == 0);
  std::vector<double> t_ref, p_ref;
  load_decourcy(t_ref, p_ref);
  const std::vector<std::pair<double, double>> windows{{2.6, 2.8}, {2.8, 3.0}, {3.0, 3.5}, {3.5, 4.5}, {4.5, 5.5}};
  double sum = 0;
  for (const auto& [lo, hi] : windows) {
    const double ours = window_mean(r.t_star, r.p_star, lo, hi), ref = window_mean(t_ref, p_ref, lo, hi);
    INFO("t* " << lo << "-" << hi << ": " << ours << " (De Courcy " << ref << ")");
    sum += (ours - ref) * (ours - ref);
  }
  const double rms = std::sqrt(sum / double(windows.size()));
  INFO("RMS of the window means against De Courcy et al.: " << rms);
  // Measured 0.054 at dx = 0.02 m (0.030 at 0.01 m, 0.012 at 0.005 m: studies/resolution) with
  // the default walls; 0.095 with the default before (the no-slip velocity in continuity and the
  // wall's artificial viscosity, which open a gap of about 0.8 h at the wall after the surge). The
  // bound 0.085 leaves 0.03 for run-to-run scatter (five nudged runs scatter P1's window means by
  // about 0.01, studies/ensemble/ensemble_study.sh, and the early windows are short) and fails the
  // old default. The default's settings were chosen for closing the gap at the wall
  // (studies/resolution/results.md, "Why they disagree"), not fitted to this curve.
  CHECK(rms < 0.085);
  // No tolerance: a crossing is a failure of the treatment.
  CHECK(r.crossings == 0);
}

// P1 after impact against an independent code: TrixiParticles.jl's own weakly compressible SPH
// reference run (H/dx = 40, Adami 2012 walls, Molteni-Colagrossi diffusion, c0 = 20 sqrt(gH)),
// read on the right wall at the experiment's P1 height (data/experiments, its source line). Both
// codes ramp after impact instead of jumping to the experiment's 0.69
// (studies/treatments/results.md, "An independent code read at the same height"); this checks
// that our default walls keep reading that ramp as the peer does, in the ramp (t* 3-3.5) and
// after it (t* 3.5-5.5).
TEST_CASE("dam break with dynamic walls and KGC at dx = 0.02 m: P1 after impact reads as an independent WCSPH code's",
          "[validation]") {
  static const DamBreakRun r = run_dam_break("dynamic", {"kgc=true"});
  REQUIRE(r.rc == 0);
  std::vector<double> t_peer, p_peer;
  load_peer(t_peer, p_peer);
  const double ramp = window_mean(r.t_star, r.p_star, 3.0, 3.5), ramp_peer = window_mean(t_peer, p_peer, 3.0, 3.5);
  const double after = window_mean(r.t_star, r.p_star, 3.5, 5.5), after_peer = window_mean(t_peer, p_peer, 3.5, 5.5);
  INFO("mean P1 over t* 3-3.5: " << ramp << " (peer " << ramp_peer << "); over t* 3.5-5.5: " << after << " (peer "
                                 << after_peer << ")");
  // 0.08 (about 20% of the peer's 0.375 after impact): the peer runs at H/dx = 40 against our 30,
  // and our own mean over t* 3.5-5.5 moves by about 0.035 per halving of dx (0.386, 0.421, 0.453 at
  // dx = 0.02, 0.01, 0.005 m); runs nudged by a physically negligible change of viscosity scatter
  // by about 0.01 (studies/ensemble/ensemble_study.sh). Nothing in the solver was set from the peer's curve.
  CHECK(std::abs(ramp - ramp_peer) < 0.08);
  CHECK(std::abs(after - after_peer) < 0.08);
  // No tolerance: a crossing is a failure of the treatment.
  CHECK(r.crossings == 0);
}
