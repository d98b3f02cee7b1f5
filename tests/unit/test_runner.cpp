// The case runner end to end on a coarse dam break: outputs, restart, and bad input.
#include <catch2/catch.hpp>

#include "test_support.hpp"

#include "cases/dam_break_case.hpp"

#include <sph/io/checkpoint.hpp>

#include <omp.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using namespace sph;

namespace {

fs::path scratch(const std::string& name) { return test::scratch("runner", name); }

int run(std::vector<std::string> args) {
  args.insert(args.begin(), "dam_break");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return app::run_case(app::dam_break_case(), static_cast<int>(args.size()), argv.data());
}

// A coarse, short dam break: 24 x 12 fluid particles.
std::vector<std::string> coarse(const fs::path& out, double end_time) {
  return {"--out", out.string(), "--set", "dx=0.05", "--set", "end_time=" + std::to_string(end_time),
          "--set", "output.figures=false", "--set", "output.checkpoint_interval=0.05",
          "--set", "output.snapshot_interval=0.05"};
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::map<std::uint32_t, std::size_t> by_id(const ParticleSet<2>& p) {
  std::map<std::uint32_t, std::size_t> m;
  for (std::size_t i = 0; i < p.size(); ++i) m[p.id[i]] = i;
  return m;
}

/// The final checkpoints of two runs: their metadata, and the particles (matched by id) whose
/// position, velocity or density differ in any bit.
struct CheckpointComparison {
  io::CheckpointMeta a, b;
  std::size_t sizes_a = 0, sizes_b = 0, differ = 0;
};
CheckpointComparison compare_checkpoints(const fs::path& a_dir, const fs::path& b_dir) {
  CheckpointComparison c;
  ParticleSet<2> a, b;
  io::read_checkpoint<2>(a_dir / "checkpoint.h5", a, c.a);
  io::read_checkpoint<2>(b_dir / "checkpoint.h5", b, c.b);
  c.sizes_a = a.size();
  c.sizes_b = b.size();
  if (a.size() != b.size()) return c;
  const auto ia = by_id(a), ib = by_id(b);
  for (const auto& [id, i] : ia) {
    const std::size_t j = ib.at(id);
    if (a.x[i] != b.x[j] || a.v[i] != b.v[j] || a.rho[i] != b.rho[j]) ++c.differ;
  }
  return c;
}

}  // namespace

TEST_CASE("runner: a dam break writes probes.csv, front.csv, the XDMF series and case.toml", "[runner]") {
  const auto out = scratch("outputs");
  REQUIRE(run(coarse(out, 0.1)) == 0);
  CHECK(first_line(out / "probes.csv") == "t,P1,P2,P1_buchner,W6,W30,W60,P1_face90");
  CHECK(first_line(out / "front.csv") == "t,x_front");
  CHECK(fs::exists(out / "particles.xdmf"));
  CHECK(fs::exists(out / "checkpoint.h5"));
  CHECK(fs::exists(out / "case.toml"));
  // The effective case reads back: it is the case of a restart.
  auto params = app::case_parameters(app::dam_break_case());
  params.load_file(out / "case.toml");
  CHECK(params.real("dx") == 0.05);
  // An existing output folder is not overwritten without --overwrite.
  CHECK(run(coarse(out, 0.1)) == 2);
  auto again = coarse(out, 0.1);
  again.push_back("--overwrite");
  CHECK(run(again) == 0);
}

TEST_CASE("runner: a run restarted from a checkpoint reaches the same state as one without", "[runner]") {
  // The default walls, and ghost_mirror, whose ghosts are regenerated from the fluid every step.
  const std::string boundary = GENERATE(as<std::string>{}, "dynamic", "ghost_mirror");
  CAPTURE(boundary);
  auto with_boundary = [&](std::vector<std::string> args) {
    args.insert(args.end(), {"--set", "boundary=" + boundary});
    return args;
  };
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto whole = scratch("whole_" + boundary), split = scratch("split_" + boundary);
  REQUIRE(run(with_boundary(coarse(whole, 0.2))) == 0);
  REQUIRE(run(with_boundary(coarse(split, 0.1))) == 0);
  REQUIRE(run({"--restart", split.string(), "--set", "end_time=0.2"}) == 0);
  omp_set_num_threads(threads);

  const auto c = compare_checkpoints(whole, split);
  CHECK(c.a.step == c.b.step);
  CHECK(c.a.time == c.b.time);
  REQUIRE(c.sizes_a == c.sizes_b);
  CHECK(c.differ == 0);  // bit for bit
  // The time series continue without a gap or a repeated row.
  std::ifstream in(split / "probes.csv");
  std::string line;
  std::getline(in, line);
  double last = -1;
  bool increasing = true;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    increasing = increasing && t > last;
    last = t;
  }
  CHECK(increasing);
  CHECK(last >= 0.2);
}

TEST_CASE("runner: a run stored before time_scheme existed continues with the predictor-corrector it ran",
          "[runner]") {
  // Its case.toml has no time_scheme line (the key came with velocity Verlet, now the default):
  // the restart takes predictor_corrector, so it ends where the uninterrupted run of that
  // scheme ends, bit for bit.
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto whole = scratch("pc_whole"), split = scratch("pc_split");
  auto pc = [](std::vector<std::string> args) {
    args.insert(args.end(), {"--set", "time_scheme=predictor_corrector"});
    return args;
  };
  REQUIRE(run(pc(coarse(whole, 0.2))) == 0);
  REQUIRE(run(pc(coarse(split, 0.1))) == 0);
  {
    std::ifstream in(split / "case.toml");
    std::ostringstream kept;
    std::string line;
    std::size_t dropped = 0;
    while (std::getline(in, line)) {
      if (line.rfind("time_scheme", 0) == 0) {
        ++dropped;
        continue;
      }
      kept << line << "\n";
    }
    REQUIRE(dropped == 1);
    in.close();
    std::ofstream(split / "case.toml") << kept.str();
  }
  REQUIRE(run({"--restart", split.string(), "--set", "end_time=0.2"}) == 0);
  omp_set_num_threads(threads);
  const auto c = compare_checkpoints(whole, split);
  CHECK(c.a.step == c.b.step);
  REQUIRE(c.sizes_a == c.sizes_b);
  CHECK(c.differ == 0);
}

TEST_CASE("runner: bad input stops before any work with exit code 2", "[runner]") {
  const auto dir = scratch("bad");
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  const auto out = (dir / "out").string();
  CHECK(run({(dir / "missing.toml").string(), "--out", out}) == 2);
  CHECK(run({write("unknown.toml", "dxx = 0.02\n"), "--out", out}) == 2);
  CHECK(run({write("type.toml", "dx = \"fine\"\n"), "--out", out}) == 2);
  CHECK(run({write("range.toml", "dx = -1.0\n"), "--out", out}) == 2);
  CHECK(run({write("syntax.toml", "dx = = 2\n"), "--out", out}) == 2);
  CHECK(run({"--out", out, "--set", "kernel=gaussian"}) == 2);
  CHECK(run({"--out", out, "--set", "column.length=5.0"}) == 2);  // longer than the tank
  CHECK(run({"--out", out, "--set", "probes=[{name=\"X\", at=[9.0, 0.1]}]"}) == 2);   // beyond the tank
  CHECK(run({"--out", out, "--set", "probes=[{name=\"Y\", at=[3.3, 0.1]}]"}) == 2);   // inside its right wall
  CHECK_FALSE(fs::exists(dir / "out"));  // no folder left behind: the input is checked first
  CHECK(run({"--restart", (dir / "nothing").string()}) == 2);
  CHECK_FALSE(fs::exists(dir / "out" / "probes.csv"));  // nothing was run
}

TEST_CASE("runner: a probe with a sensor face samples the face at spacing <= dx", "[runner]") {
  auto params = app::case_parameters<2>(app::dam_break_case());
  params.set_override("dx=0.02");
  params.set_override("probe_offset=1.5");
  params.set_override("probes=[{name=\"S\", at=[3.22, 0.16], normal=[-1.0, 0.0], size=0.09}, {name=\"P\", at=[1.0, 0.5]}]");
  const auto probes = app::probe_points<2>(params);
  REQUIRE(probes.size() == 2);
  const auto& s = probes[0].samples;
  // ceil(0.09 / 0.02) + 1 = 6 points from y = 0.115 to 0.205, all 1.5 dx inside the wall.
  REQUIRE(s.size() == 6);
  CHECK(std::min(s.front().y(), s.back().y()) == Approx(0.115));
  CHECK(std::max(s.front().y(), s.back().y()) == Approx(0.205));
  for (std::size_t k = 0; k < s.size(); ++k) {
    CHECK(s[k].x() == Approx(3.22 - 0.03));
    if (k > 0) CHECK(std::abs(s[k].y() - s[k - 1].y()) <= 0.02 + 1e-12);
  }
  CHECK(probes[1].samples.size() == 1);  // a point probe reads its point
  CHECK(probes[1].samples[0] == probes[1].point);
  params.set_override("probes=[{name=\"S\", at=[3.22, 0.16], size=0.09}]");
  CHECK_THROWS_WITH(app::probe_points<2>(params), Catch::Contains("'S'") && Catch::Contains("normal"));
}

TEST_CASE("runner: the dam break's default probes stay on the right wall, x = tank.length", "[runner]") {
  const auto out = scratch("short_tank");
  auto args = coarse(out, 0.01);
  args.insert(args.end(), {"--set", "tank.length=2.0"});
  REQUIRE(run(args) == 0);
  // The effective case (what a restart reads back) holds the probes where they were read.
  auto params = app::case_parameters(app::dam_break_case());
  params.load_file(out / "case.toml");
  const auto& probes = params.probes("probes");
  REQUIRE(probes.size() == 7);  // P1, P2, P1_buchner, W6, W30, W60, P1_face90
  CHECK(probes[6].size == 0.09);
  CHECK(probes[0].name == "P1");
  CHECK(probes[0].at == std::vector<double>{2.0, 0.16});
  CHECK(probes[1].at == std::vector<double>{2.0, 0.584});
  CHECK(probes[0].normal == std::vector<double>{-1.0, 0.0});
  for (const auto& q : probes) CHECK(q.at[0] == 2.0);
  // Probes given in the case are left where they are.
  const auto own = scratch("own_probes");
  args = coarse(own, 0.01);
  args.insert(args.end(), {"--set", "tank.length=2.0", "--set", "probes=[{name=\"Q\", at=[1.5, 0.1]}]"});
  REQUIRE(run(args) == 0);
  auto own_params = app::case_parameters(app::dam_break_case());
  own_params.load_file(own / "case.toml");
  REQUIRE(own_params.probes("probes").size() == 1);
  CHECK(own_params.probes("probes")[0].at == std::vector<double>{1.5, 0.1});
}

TEST_CASE("runner: an output folder that cannot be created is exit code 2, before any work", "[runner]") {
  // Below a plain file no folder can be made, whoever runs the test (root included).
  const auto dir = scratch("unwritable");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "not a folder\n";
  const fs::path out = dir / "file" / "out";
  std::ostringstream err;
  std::streambuf* saved = std::cerr.rdbuf(err.rdbuf());
  const int rc = run(coarse(out, 0.01));
  std::cerr.rdbuf(saved);
  CHECK(rc == 2);
  INFO(err.str());
  CHECK(err.str().find("--out '" + out.string() + "': cannot create the output folder") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("runner: a full disk stops the run with exit 1 naming the file, the last checkpoint stays readable",
          "[runner]") {
  // A full disk, file by file: the temporary file the next write would create is a link to
  // /dev/full, where every write fails with ENOSPC. For a snapshot that is the first one the
  // resumed run writes, so a snapshot fails half-way (HDF5 has created its file, its data cannot
  // be written): its name is learnt from the same resumed run in a copy of the folder (a restart
  // continues bit for bit, so it takes the same steps).
  const std::string file = GENERATE(as<std::string>{}, "checkpoint.h5", "probes.csv", "snapshot");
  CAPTURE(file);
  const auto dir = scratch("full_" + file);
  REQUIRE(run(coarse(dir, 0.1)) == 0);
  ParticleSet<2> before;
  io::CheckpointMeta meta_before;
  io::read_checkpoint<2>(dir / "checkpoint.h5", before, meta_before);

  fs::path target = dir / file;
  if (file == "snapshot") {
    const auto probe = scratch("full_snapshot_names");
    fs::copy(dir, probe, fs::copy_options::recursive);
    std::set<std::string> old_names, new_names;
    for (const auto& e : fs::directory_iterator(dir / "snapshots")) old_names.insert(e.path().filename().string());
    REQUIRE(run({"--restart", probe.string(), "--set", "end_time=0.2"}) == 0);
    for (const auto& e : fs::directory_iterator(probe / "snapshots"))
      if (!old_names.count(e.path().filename().string())) new_names.insert(e.path().filename().string());
    REQUIRE_FALSE(new_names.empty());
    target = dir / "snapshots" / *new_names.begin();  // the first written (names are step_%09d.h5)
  }
  const std::string xdmf_before = test::file_bytes(dir / "particles.xdmf");
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp");
  fs::create_symlink("/dev/full", temporary);
  std::ostringstream err;
  std::streambuf* saved = std::cerr.rdbuf(err.rdbuf());
  const int rc = run({"--restart", dir.string(), "--set", "end_time=0.2"});
  std::cerr.rdbuf(saved);
  INFO(err.str());
  CHECK(rc == 1);
  CHECK(err.str().find(target.filename().string()) != std::string::npos);
  // The failed write left no temporary behind and the checkpoint of t = 0.1 s as it was; a
  // failed snapshot left no part of its file, and the snapshot index lists only whole ones.
  CHECK_FALSE(fs::exists(fs::symlink_status(temporary)));
  if (file == "snapshot") {
    CHECK_FALSE(fs::exists(target));
    CHECK(test::file_bytes(dir / "particles.xdmf") == xdmf_before);
  }
  ParticleSet<2> after;
  io::CheckpointMeta meta_after;
  REQUIRE_NOTHROW(io::read_checkpoint<2>(dir / "checkpoint.h5", after, meta_after));
  CHECK(meta_after.time == meta_before.time);
  CHECK(after.x == before.x);
  // And the run continues once there is room again.
  CHECK(run({"--restart", dir.string(), "--set", "end_time=0.2"}) == 0);
  if (file == "snapshot") CHECK(fs::exists(target));
}

TEST_CASE("runner: wall_loads.csv of water at rest: the right wall carries rho g H^2 / 2, and so do its probes",
          "[runner]") {
  // A 3.2 m tank (80 dx, so the fluid's lattice fills it flush) filled to H = 0.6 m and left at
  // rest for 0.5 s (dx = 0.04 m, 15 particles deep). The sum of the pair reactions on the right wall must be the hydrostatic thrust
  // rho g H^2 / 2 = 1765.8 N/m, and so must the pressure read along the wall and integrated; 5%
  // allows for the kernel's reach at the free surface and the corner at this coarse dx (measured:
  // generalized_wall -1.7% and +1.9%, dynamic +2.7% and +6.6% for the probes, so the probe
  // integral of dynamic is checked at 8%).
  const std::string boundary = GENERATE(as<std::string>{}, "generalized_wall", "dynamic");
  CAPTURE(boundary);
  const auto dir = scratch("wall_loads_" + boundary);
  REQUIRE(run({"--out", dir.string(), "--set", "dx=0.04", "--set", "tank.length=3.2", "--set", "column.length=3.2", "--set", "end_time=0.5",
               "--set", "boundary=" + boundary, "--set", "wall_loads=true", "--set", "output.figures=false"}) == 0);
  std::ifstream in(dir / "wall_loads.csv");
  std::string line, last;
  std::getline(in, line);
  CHECK(line == "t,Fx_right,Fx_tank,Px_fluid,p_dy_right");
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::vector<double> v;
  std::stringstream s(last);
  for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
  REQUIRE(v.size() == 5);
  const double thrust = 1000 * 9.81 * 0.6 * 0.6 / 2;
  CHECK(v[1] == Approx(thrust).epsilon(0.05));
  CHECK(std::abs(v[2]) < 1e-6 * thrust);  // left and right walls balance at rest
  CHECK(v[4] == Approx(thrust).epsilon(boundary == "dynamic" ? 0.08 : 0.05));
}
