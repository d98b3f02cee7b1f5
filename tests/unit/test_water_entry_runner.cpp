// The water entry app end to end at a very coarse resolution: its outputs, and a restart that
// carries the cylinder's state (Bullet's included) through the checkpoint.
#include <catch2/catch.hpp>

#include "test_support.hpp"

#include "cases/water_entry_case.hpp"

#include <sph/io/checkpoint.hpp>
#include <sph/io/time_series.hpp>

#include <omp.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

fs::path scratch(const std::string& name) { return test::scratch("water_entry_runner", name); }

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "water_entry");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return app::run_case(app::water_entry_case(), static_cast<int>(args.size()), argv.data());
}

// D/dx = 5.5 in a 1.0 m x 0.3 m pool: about 750 fluid particles.
std::vector<std::string> coarse(const fs::path& out, double end_time) {
  return {"--out", out.string(), "--set", "dx=0.02", "--set", "water.length=1.0", "--set", "water.depth=0.3",
          "--set", "tank.height=0.6", "--set", "body.x=0.5", "--set", "end_time=" + std::to_string(end_time),
          "--set", "output.figures=false", "--set", "output.checkpoint_interval=0.01",
          "--set", "output.snapshot_interval=0", "--set", "output.snapshot_times=[]"};
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

}  // namespace

TEST_CASE("water entry: outputs, and a restart continues the cylinder exactly", "[runner][coupling]") {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto whole = scratch("whole"), split = scratch("split");
  REQUIRE(run(coarse(whole, 0.04)) == 0);
  REQUIRE(run(coarse(split, 0.02)) == 0);
  REQUIRE(run({"--restart", split.string(), "--set", "end_time=0.04"}) == 0);
  omp_set_num_threads(threads);

  CHECK(first_line(whole / "bodies.csv") == "t,body,x,y,angle,vx,vy,omega,fx,fy,torque");
  CHECK(first_line(whole / "penetration.csv") == "t,depth");
  CHECK(fs::exists(whole / "validation.toml"));
  const auto pen = io::TimeSeries::load(whole / "penetration.csv");
  REQUIRE(pen.rows().size() > 10);
  CHECK(pen.rows().front()[1] == 0);
  CHECK(pen.rows().back()[1] > 0.05);  // it went in (free flight alone: 2.955 * 0.04 = 0.12 m)

  // The body's pose as checkpointed, and the final penetration, bit for bit.
  ParticleSet<2> a, b;
  io::CheckpointMeta ma, mb;
  io::read_checkpoint<2>(whole / "checkpoint.h5", a, ma);
  io::read_checkpoint<2>(split / "checkpoint.h5", b, mb);
  CHECK(ma.step == mb.step);
  REQUIRE(ma.arrays.count("body_1") == 1);
  CHECK(ma.arrays.at("body_1") == mb.arrays.at("body_1"));
  // Bullet's contact cache goes with it (RigidWorld::contact_state; no contact here: no manifold).
  REQUIRE(mb.arrays.count("driver_0") == 1);
  CHECK(mb.arrays.at("driver_0") == ma.arrays.at("driver_0"));
  const auto pen_split = io::TimeSeries::load(split / "penetration.csv");
  CHECK(pen_split.rows().size() == pen.rows().size());
  CHECK(pen_split.rows().back() == pen.rows().back());
}

TEST_CASE("water entry: Bullet falls with the case's gravity, none leaves a body at rest where it is",
          "[runner][coupling]") {
  // gravity = [0, 0] and a body at rest 5 cm above the water (beyond the kernel's reach, 2h =
  // 2.7 cm): nothing acts on it, so it must not move at all. With Bullet's gravity fixed at
  // -9.81 m/s^2 it would fall 9.81 * 0.03^2 / 2 = 4.4 mm in 0.03 s.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto out = scratch("no_gravity");
  auto args = coarse(out, 0.03);
  args.insert(args.end(), {"--set", "gravity=[0, 0]", "--set", "body.velocity=0", "--set", "body.gap=0.05"});
  REQUIRE(run(args) == 0);
  omp_set_num_threads(threads);
  const double y0 = 0.3 + 0.055 + 0.05;  // water.depth + D / 2 + gap
  const auto bodies = io::TimeSeries::load(out / "bodies.csv");
  REQUIRE(bodies.rows().size() > 10);
  for (const auto& row : bodies.rows()) {
    CAPTURE(row[0]);
    CHECK(row[2] == 0.5);  // x
    CHECK(row[3] == y0);   // y
    CHECK(row[6] == 0);    // vy
  }
}

TEST_CASE("water entry: penetration.csv is the lowest point's depth below the surface, from first contact",
          "[runner][coupling]") {
  // Released 2 cm above the water at 2.955 m/s: the depth starts at -gap, and the lowest point
  // reaches the surface a little after free flight would, t_free = (sqrt(V0^2 + 2 g gap) - V0) / g
  // = 6.69 ms: the fluid pushes on the body from 2h = 2.7 cm off (its virtual particles reach
  // that far), and at dx = 2 cm it slows it from 2.955 to 2.36 m/s before contact (measured:
  // contact at 7.28 ms).
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const double gap = 0.02, H = 0.3, r = 0.055, V0 = 2.955, g = 9.81;
  const auto out = scratch("gap");
  auto args = coarse(out, 0.03);
  args.insert(args.end(), {"--set", "body.gap=" + std::to_string(gap)});
  REQUIRE(run(args) == 0);
  omp_set_num_threads(threads);
  const auto pen = io::TimeSeries::load(out / "penetration.csv");
  const auto bodies = io::TimeSeries::load(out / "bodies.csv");
  REQUIRE(pen.rows().size() == bodies.rows().size());
  REQUIRE(pen.rows().size() > 10);
  CHECK(pen.rows().front()[1] == Approx(-gap).margin(1e-15));
  for (std::size_t k = 0; k < pen.rows().size(); ++k)
    CHECK(pen.rows()[k][1] == (H + r) - bodies.rows()[k][3]);  // H - (y_c - r), y from bodies.csv
  std::vector<double> t, depth;
  for (const auto& row : pen.rows()) {
    t.push_back(row[0]);
    depth.push_back(row[1]);
  }
  const double t_free = (std::sqrt(V0 * V0 + 2 * g * gap) - V0) / g;
  const double t_contact = app::contact_time(t, depth);
  INFO("contact at " << t_contact << " s, free flight " << t_free << " s");
  CHECK(t_contact > t_free);
  CHECK(t_contact < t_free + 1e-3);
  // Between the samples around it the lowest point crosses y = H.
  std::size_t k = 0;
  while (t[k] < t_contact) ++k;
  CHECK(bodies.rows()[k - 1][3] - r > H);
  CHECK(bodies.rows()[k][3] - r <= H);
  CHECK(depth.back() > 0.03);  // it went in
}

TEST_CASE("water entry: the RMS against Sun et al. counts time from first contact", "[coupling]") {
  const auto sun = app::sun2018_sph_curve(SPH_TEST_DATA_DIR);
  const double D = 0.11, scale = std::sqrt(9.81 / D);
  // Touching at the start (body.gap = 0): the contact time is 0 and the RMS the plain one over
  // t* = t sqrt(g/D), bit for bit (a penetration 10% deeper than Sun's, sampled every 0.5 ms).
  std::vector<double> t0, depth0;
  for (int k = 0; k * 5e-4 <= 0.21; ++k) {
    t0.push_back(k * 5e-4);
    depth0.push_back(k == 0 ? 0 : 1.1 * D * sun.at(k * 5e-4 * scale));
  }
  CHECK(app::contact_time(t0, depth0) == 0);
  double sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < t0.size(); ++k) {
    const double ts = t0[k] * scale;
    if (ts > 1.9 + 1e-9) continue;
    const double e = depth0[k] / D - sun.at(ts);
    sum += e * e;
    ++n;
  }
  const double rms0 = app::penetration_rms_error(t0, depth0, D, sun, 1.9);
  CHECK(rms0 == std::sqrt(sum / n) / sun.at(1.9));
  // The same entry after 15 samples (7.5 ms) of flight above the water, depth < 0: it is
  // compared from its contact on, so the RMS is the same (to the round-off of shifting t).
  const double t_c = 15 * 5e-4;
  std::vector<double> t, depth;
  for (int k = 0; k < 15; ++k) {
    t.push_back(k * 5e-4);
    depth.push_back(-2.955 * (t_c - k * 5e-4));
  }
  for (std::size_t k = 0; k < t0.size(); ++k) {
    t.push_back(t_c + t0[k]);
    depth.push_back(depth0[k]);
  }
  CHECK(app::contact_time(t, depth) == Approx(t_c).margin(1e-15));
  const double rms = app::penetration_rms_error(t, depth, D, sun, 1.9);
  INFO("RMS from contact " << rms << ", touching at the start " << rms0);
  CHECK(rms == Approx(rms0).epsilon(1e-12));
  // A body that starts under water has no contact in its series.
  CHECK_THROWS_AS(app::contact_time({0, 1e-3}, {0.01, 0.02}), std::invalid_argument);
}
