// The dam break's fixed walls after the surge (issue 13): the pressure next to the walls must be
// consistent with the water above it, not only at the probe at 0.16 m. Run at dx = 0.02 m
// (H/dx = 30) with the case's default wall treatment to t* = 5, sampled every 0.1 in t* over
// t* 4-5, when the surge has run up the right wall and fallen back:
// - the floor's top layer of wall particles under the surge (x from 2.0 m to the right wall)
//   carries a pressure within a factor of the water column above it, rho g h_col with h_col the
//   depth of the fluid in the bin (its particle count times dx^2 over the bin's width);
// - along the right wall the fluid's pressure does not fall toward the floor;
// - no fluid particle is ever inside a wall (Simulation::ever_entered, checked at every step).
// Before the fix, dynamic walls read many times the column under the passed surge (their density
// pumped up by the impact and nothing to bring it back) and pushed the water off the floor, so the
// pressure at the wall fell toward the floor (studies/near_wall/results.md, "Near the floor after
// the surge"; the bounds below give the figures they are set from).
#include <catch2/catch.hpp>

#include "cases/dam_break_case.hpp"
#include "framework/runner.hpp"

#include <sph/simulation.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace sph;

namespace {

constexpr double kH = 0.6, kG = 9.81, kRho = 1000, kL = 3.22, kDx = 0.02;

struct NearWall {
  std::vector<double> floor_ratio;  ///< per x bin: wall-layer pressure / (rho g h_col), time mean
  std::vector<double> wall_p;       ///< per height band at the right wall: fluid p*, time mean
  std::size_t ever_inside = 0;
  bool finished = false;
};

const std::vector<std::pair<double, double>> kFloorBins{{2.0, 2.4}, {2.4, 2.8}, {2.8, kL}};
// Bands of the right wall, lowest first: 0-2 dx, 2-4 dx, 4-6 dx, 6-8 dx above the floor.
constexpr int kBands = 4;

NearWall run_near_wall() {
  const auto def = app::dam_break_case();
  app::ParameterSet params = app::case_parameters(def);
  params.set_override("dx=" + std::to_string(kDx));
  auto sim = def.build(params);
  sim->initialize();
  const double t_scale = std::sqrt(kH / kG);
  NearWall out;
  out.floor_ratio.assign(kFloorBins.size(), 0);
  out.wall_p.assign(kBands, 0);
  int samples = 0;
  for (int k = 0; k <= 10; ++k) {
    const double t = (4.0 + 0.1 * k) * t_scale;
    while (sim->time() < t - 1e-12) {
      sim->step();
      if (sim->failure()) return out;
    }
    const auto& P = sim->particles();
    std::vector<double> wall_sum(kFloorBins.size(), 0), fluid_count(kFloorBins.size(), 0);
    std::vector<int> wall_n(kFloorBins.size(), 0);
    std::vector<double> band_sum(kBands, 0);
    std::vector<int> band_n(kBands, 0);
    for (std::size_t i = 0; i < P.size(); ++i) {
      const double xi = P.x[i].x(), yi = P.x[i].y();
      for (std::size_t b = 0; b < kFloorBins.size(); ++b) {
        if (xi < kFloorBins[b].first || xi >= kFloorBins[b].second) continue;
        if (P.kind[i] == Kind::fluid) fluid_count[b] += 1;
        else if (yi < 0 && yi > -kDx) {
          wall_sum[b] += P.p[i];
          ++wall_n[b];
        }
      }
      if (P.kind[i] == Kind::fluid && xi > kL - 2 * kDx && yi >= 0 && yi < 2 * kBands * kDx) {
        const int band = int(yi / (2 * kDx));
        band_sum[band] += P.p[i];
        ++band_n[band];
      }
    }
    for (std::size_t b = 0; b < kFloorBins.size(); ++b) {
      const double h_col = fluid_count[b] * kDx * kDx / (kFloorBins[b].second - kFloorBins[b].first);
      out.floor_ratio[b] += (wall_sum[b] / std::max(wall_n[b], 1)) / (kRho * kG * h_col);
    }
    for (int b = 0; b < kBands; ++b) out.wall_p[b] += band_n[b] ? band_sum[b] / band_n[b] / (kRho * kG * kH) : 0;
    ++samples;
  }
  for (auto& r : out.floor_ratio) r /= samples;
  for (auto& p : out.wall_p) p /= samples;
  out.ever_inside = sim->ever_entered();
  out.finished = true;
  return out;
}

}  // namespace

TEST_CASE("dam break at dx = 0.02 m, default walls: near-wall pressure follows the water above after the surge",
          "[validation][near_wall]") {
  const NearWall r = run_near_wall();
  REQUIRE(r.finished);
  for (std::size_t b = 0; b < kFloorBins.size(); ++b) {
    INFO("floor x " << kFloorBins[b].first << "-" << kFloorBins[b].second << " m: wall layer / rho g h_col = "
                    << r.floor_ratio[b]);
    // A factor of 2 either way: the flow over the floor at t* 4-5 is still 1-2 m/s and not
    // hydrostatic, the plunging jet leaves air under part of the column, and the top layer sits
    // dx/2 below the floor. Measured with the default walls (continuity at the wall's velocity, no
    // wall artificial viscosity): 1.00, 1.01, 1.26; 1.57, 1.51, 1.18 with the no-slip velocity in
    // continuity and the wall's artificial viscosity (the default before); with dynamic walls and
    // KGC (the default before that): 7-14.
    CHECK(r.floor_ratio[b] > 0.5);
    CHECK(r.floor_ratio[b] < 2.0);
  }
  for (int b = 0; b + 1 < kBands; ++b) {
    INFO("right wall, p* over " << 2 * b << "-" << 2 * b + 2 << " dx: " << r.wall_p[b] << ", over " << 2 * b + 2
                                << "-" << 2 * b + 4 << " dx: " << r.wall_p[b + 1]);
    // Does not fall toward the floor, with 0.05 of slack in p* (3 cm of water): measured with the
    // default walls 0.576, 0.463, 0.368, 0.300 from the floor up (0.585, 0.619, 0.566, 0.511 with
    // the no-slip velocity in continuity and the wall's artificial viscosity, the default before:
    // neighbouring bands of 2 x 2 particles scatter by about 0.02 where the profile is flat); the
    // defect this catches fell by 0.3 (dynamic walls with KGC at dx = 0.02 m: 0.26 at 6 mm against
    // 0.54 at 120 mm, studies/near_wall).
    CHECK(r.wall_p[b] > r.wall_p[b + 1] - 0.05);
  }
  // No tolerance: a crossing is a failure of the treatment.
  CHECK(r.ever_inside == 0);
}
