// The corpus of malformed inputs under tests/bad_inputs (issue 17, item 2): every file given to
// an app, and every broken checkpoint given to --restart, ends with exit code 2 and one message
// that names the file, the key and the value; no signal, no exception escaping main, no output
// folder created, and a restart folder left as it was. The apps run as separate processes.
#include <catch2/catch.hpp>

#include "test_support.hpp"

#include <sph/io/checkpoint.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sph;

namespace {

const fs::path corpus = SPH_BAD_INPUTS_DIR;

/// The lines of the app's stderr that report an error.
int error_lines(const std::string& err) {
  int n = 0;
  std::size_t at = 0;
  while ((at = err.find("error:", at)) != std::string::npos) {
    if (at == 0 || err[at - 1] == '\n') ++n;
    at += 6;
  }
  return n;
}

struct BadFile {
  std::string app, file;
  std::vector<std::string> fragments;  // what the message must contain besides the file's path
};

}  // namespace

TEST_CASE("bad case files: exit 2, one message naming the file, key and value, nothing written", "[bad_inputs]") {
  const std::string dam_break = SPH_DAM_BREAK_APP, water_entry = SPH_WATER_ENTRY_APP, dam_break_3d = SPH_DAM_BREAK_3D_APP;
  const std::vector<BadFile> cases = {
      {dam_break, "syntax.toml", {"TOML syntax error", "line 1"}},
      {dam_break, "wrong_type.toml", {"'dx'", "'fine'", "line 2"}},
      {dam_break, "nan.toml", {"'end_time'", "nan"}},
      {dam_break, "infinite.toml", {"'alpha'", "inf"}},
      {dam_break, "empty.toml", {"empty"}},
      {dam_break, "garbage.toml", {"TOML syntax error"}},
      {dam_break, "unknown_key.toml", {"unknown key 'unknown_key'", "1"}},
      {dam_break, "column_too_long.toml", {"column.length = 5", "tank.length = 3.22", "line 2"}},
      {dam_break, "probe_outside.toml", {"outside", "(4, 0.1)"}},
      {water_entry, "body_through_floor.toml", {"body.gap = -0.7", "through the floor", "line 2"}},
      {water_entry, "body_through_wall.toml", {"body.x = 1.96", "outside the tank", "line 2"}},
      {dam_break_3d, "box_outside_tank_3d.toml", {"box.lo = [3.1, 0.3, 0]", "leaves the tank", "line 2"}},
      {dam_break_3d, "ghost_mirror_3d.toml", {"'boundary'", "ghost_mirror", "coupled_dynamic", "line 2"}},
  };
  for (const auto& c : cases) {
    const fs::path file = corpus / c.file;
    REQUIRE(fs::exists(file));
    const auto out = test::scratch("bad_inputs", c.file);
    const auto r = test::run_app(c.app, {file.string(), "--out", out.string()});
    INFO(c.file << ": exit " << r.rc << ", stderr:\n" << r.err);
    CHECK(r.rc == 2);  // not a signal (128 + n), not an escaped exception (1)
    CHECK(error_lines(r.err) == 1);
    CHECK(r.err.find(file.string()) != std::string::npos);
    for (const auto& f : c.fragments) CHECK(r.err.find(f) != std::string::npos);
    CHECK_FALSE(fs::exists(out));
  }
}

TEST_CASE("bad checkpoints given to --restart: exit 2 naming the file, the run's folder left as it was",
          "[bad_inputs]") {
  const std::string dam_break = SPH_DAM_BREAK_APP, water_entry = SPH_WATER_ENTRY_APP, dam_break_3d = SPH_DAM_BREAK_3D_APP;
  const std::vector<std::string> coarse = {"--set", "dx=0.05", "--set", "end_time=0.02", "--set",
                                           "output.figures=false", "--set", "output.checkpoint_interval=0.01"};
  // A good run to break, and checkpoints of another case and of another dimension.
  const auto good = test::scratch("bad_restart", "good");
  auto args = coarse;
  args.insert(args.begin(), {"--out", good.string()});
  REQUIRE(test::run_app(dam_break, args).rc == 0);
  const auto other_case = test::scratch("bad_restart", "water_entry");
  REQUIRE(test::run_app(water_entry, {"--out", other_case.string(), "--set", "dx=0.02", "--set", "end_time=0.002",
                                      "--set", "output.figures=false"})
              .rc == 0);
  const auto three_d = test::scratch("bad_restart", "three_d.h5");
  {
    ParticleSet<3> p;
    p.add(Vec<3>(0.1, 0.1, 0.1), Vec<3>::Zero(), 1000, 0.001, Kind::fluid, -1);
    io::CheckpointMeta meta;
    io::write_checkpoint<3>(three_d, p, meta);
  }
  const std::string checkpoint = test::file_bytes(good / "checkpoint.h5");

  struct Broken {
    std::string name, bytes;
    std::string fragment;  // what the message must say besides the file's path
  };
  const std::vector<Broken> broken = {
      {"truncated", checkpoint.substr(0, checkpoint.size() / 2), "checkpoint"},
      {"empty", "", "checkpoint"},
      {"garbage", test::file_bytes(corpus / "garbage.toml"), "checkpoint"},
      {"foreign HDF5 file", test::file_bytes(corpus / "foreign.h5"), "checkpoint"},
      {"another case's checkpoint", test::file_bytes(other_case / "checkpoint.h5"), "is not of this case"},
      {"a 3D checkpoint", test::file_bytes(three_d), "3"},
  };
  for (const auto& b : broken) {
    const auto dir = test::scratch("bad_restart", "run");
    fs::copy(good, dir, fs::copy_options::recursive);
    const fs::path file = dir / "checkpoint.h5";
    { std::ofstream(file, std::ios::binary) << b.bytes; }
    const std::string probes = test::file_bytes(dir / "probes.csv");
    const auto r = test::run_app(dam_break, {"--restart", dir.string()});
    INFO(b.name << ": exit " << r.rc << ", stderr:\n" << r.err);
    CHECK(r.rc == 2);
    CHECK(error_lines(r.err) == 1);
    CHECK(r.err.find(file.string()) != std::string::npos);
    CHECK(r.err.find(b.fragment) != std::string::npos);
    // Nothing lost: the broken file and the time series are as they were.
    CHECK(test::file_bytes(file) == b.bytes);
    CHECK(test::file_bytes(dir / "probes.csv") == probes);
  }
}
