// A run killed with SIGKILL after its first checkpoint and resumed with --restart ends bit for
// bit where an uninterrupted run ends (issue 17, item 1): every array of the final checkpoint,
// and every time series (no row lost or repeated by the kill). The interrupted run is a separate
// process of the installed app, as a user's job on a shared machine would be.
#include <catch2/catch.hpp>

#include "test_support.hpp"

#include <sph/io/checkpoint.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;

namespace {

fs::path scratch(const std::string& name) { return test::scratch("kill", name); }

int run(const std::string& app, const std::vector<std::string>& args) {
  return test::wait_for(test::spawn_app(app, args));
}

/// Every array of two checkpoints, particle by particle in id order: the number that differ.
std::size_t differing(const fs::path& a_file, const fs::path& b_file) {
  ParticleSet<2> a, b;
  io::CheckpointMeta ma, mb;
  io::read_checkpoint<2>(a_file, a, ma);
  io::read_checkpoint<2>(b_file, b, mb);
  if (ma.step != mb.step || ma.time != mb.time || a.size() != b.size()) return a.size() + 1;
  std::map<std::uint32_t, std::size_t> ib;
  for (std::size_t j = 0; j < b.size(); ++j) ib[b.id[j]] = j;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = ib.at(a.id[i]);
    const bool same = a.x[i] == b.x[j] && a.v[i] == b.v[j] && a.rho[i] == b.rho[j] && a.p[i] == b.p[j] &&
                      a.m[i] == b.m[j] && a.kind[i] == b.kind[j] && a.body[i] == b.body[j] &&
                      a.normal[i] == b.normal[j] && a.x_body[i] == b.x_body[j] &&
                      a.normal_body[i] == b.normal_body[j] && a.v_wall[i] == b.v_wall[j];
    if (!same) ++n;
  }
  return n;
}

/// Runs `app` uninterrupted, and again killed (SIGKILL) as soon as its first checkpoint exists,
/// then resumed with --restart; checks the two end the same and the time series agree.
void kill_and_resume(const std::string& app, const std::vector<std::string>& args,
                     const std::vector<std::string>& series) {
  const auto whole = scratch(fs::path(app).filename().string() + "_whole");
  const auto killed = scratch(fs::path(app).filename().string() + "_killed");
  auto with_out = [&](const fs::path& out) {
    std::vector<std::string> a{"--out", out.string()};
    a.insert(a.end(), args.begin(), args.end());
    return a;
  };
  REQUIRE(run(app, with_out(whole)) == 0);

  const pid_t pid = test::spawn_app(app, with_out(killed));
  bool exited_first = false;
  while (!fs::exists(killed / "checkpoint.h5")) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited_first = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  REQUIRE_FALSE(exited_first);  // the run must still be going when its first checkpoint appears
  kill(pid, SIGKILL);
  REQUIRE(test::wait_for(pid) == 128 + SIGKILL);
  // What the kill left: a readable checkpoint (written to a temporary file, then renamed), and no
  // final summary.
  CHECK_FALSE(fs::exists(killed / "summary.toml"));

  REQUIRE(run(app, {"--restart", killed.string()}) == 0);
  CHECK(differing(whole / "checkpoint.h5", killed / "checkpoint.h5") == 0);  // bit for bit
  for (const auto& name : series) {
    INFO(name);
    CHECK(test::file_bytes(whole / name) == test::file_bytes(killed / name));
  }
}

}  // namespace

TEST_CASE("a dam break killed after its first checkpoint resumes to the same end, bit for bit", "[restart][kill]") {
  // 24 x 12 fluid particles; a checkpoint every 0.02 s of simulated time, about 2 s of wall time
  // in all, so the kill lands early in the run.
  kill_and_resume(SPH_DAM_BREAK_APP,
                  {"--set", "dx=0.05", "--set", "end_time=1.0", "--set", "output.figures=false", "--set",
                   "output.checkpoint_interval=0.02", "--set", "output.snapshot_interval=0.25"},
                  {"probes.csv", "front.csv", "walls.csv"});
}

TEST_CASE("a water entry killed after its first checkpoint resumes to the same end, bit for bit, its body too",
          "[restart][kill]") {
  // The cylinder is a Bullet body: its pose, velocities and the solver's cache are in the
  // checkpoint; bodies.csv records its pose and load at every sample.
  kill_and_resume(SPH_WATER_ENTRY_APP,
                  {"--set", "dx=0.02", "--set", "body.diameter=0.11", "--set", "end_time=0.2", "--set",
                   "output.figures=false", "--set", "output.checkpoint_interval=0.01", "--set",
                   "output.snapshot_interval=0.1"},
                  {"bodies.csv", "penetration.csv", "walls.csv"});
}

TEST_CASE("a body resting on the floor, killed mid-contact, resumes to the same end, bit for bit", "[restart][kill]") {
  // A cylinder of density 3000 dropped into 0.12 m of water reaches the tank's floor at about
  // 0.06 s and rests there: the first checkpoint (0.1 s) and so the kill fall during the contact,
  // whose Bullet manifold the checkpoint carries (BodyDriver::state).
  kill_and_resume(SPH_WATER_ENTRY_APP,
                  {"--set", "dx=0.02", "--set", "body.diameter=0.11", "--set", "water.depth=0.12", "--set",
                   "body.density=3000", "--set", "end_time=0.3", "--set", "output.figures=false", "--set",
                   "output.checkpoint_interval=0.1", "--set", "output.snapshot_interval=0.1"},
                  {"bodies.csv", "penetration.csv", "walls.csv"});
}

TEST_CASE("velocity Verlet (both predictors): a body falling onto the floor, killed, resumes to the same end, bit for bit",
          "[restart][kill]") {
  // The one-evaluation schemes start each step from the last one's rates and loads, which the
  // checkpoint carries (Simulation::carries_rates); the Adams-Bashforth predictor also reads the
  // rates of the evaluation before and the step between (TimeIntegrator::save). The case as
  // above, through the contact.
  const std::string scheme = GENERATE(as<std::string>{}, "velocity_verlet", "velocity_verlet_ab2");
  INFO("time scheme " << scheme);
  kill_and_resume(SPH_WATER_ENTRY_APP,
                  {"--set", "dx=0.02", "--set", "body.diameter=0.11", "--set", "water.depth=0.12", "--set",
                   "body.density=3000", "--set", "end_time=0.3", "--set", "output.figures=false", "--set",
                   "output.checkpoint_interval=0.1", "--set", "output.snapshot_interval=0.1", "--set",
                   "time_scheme=" + scheme},
                  {"bodies.csv", "penetration.csv", "walls.csv"});
}
