// The water entry app end to end at a very coarse resolution: its outputs, and a restart that
// carries the cylinder's state (Bullet's included) through the checkpoint.
#include <catch2/catch.hpp>

#include "case/water_entry_case.hpp"

#include <sph/io/checkpoint.hpp>
#include <sph/io/time_series.hpp>

#include <omp.h>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

fs::path scratch(const std::string& name) {
  static const auto stamp = std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  auto p = fs::temp_directory_path() / ("sph_water_entry_runner_" + stamp) / name;
  fs::remove_all(p);
  fs::create_directories(p.parent_path());
  return p;
}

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
  const auto pen_split = io::TimeSeries::load(split / "penetration.csv");
  CHECK(pen_split.rows().size() == pen.rows().size());
  CHECK(pen_split.rows().back() == pen.rows().back());
}

TEST_CASE("water entry: Bullet falls with the case's gravity, none leaves a body at rest where it is",
          "[runner][coupling]") {
  // gravity = [0, 0] and a body at rest 5 cm above the water (beyond the kernel's reach, 2h =
  // 2.7 cm): nothing acts on it, so it must not move at all. With Bullet's gravity fixed at
  // -9.81 m/s^2 it would fall 9.81 * 0.03^2 / 2 = 4.4 mm in 0.03 s.
  const auto out = scratch("no_gravity");
  auto args = coarse(out, 0.03);
  args.insert(args.end(), {"--set", "gravity=[0, 0]", "--set", "body.velocity=0", "--set", "body.gap=0.05"});
  REQUIRE(run(args) == 0);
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
