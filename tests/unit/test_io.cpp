#include <sph/io/atomic_file.hpp>
#include <sph/io/checkpoint.hpp>
#include <sph/io/snapshot.hpp>
#include <sph/io/time_series.hpp>
#include <sph/io/xdmf.hpp>

#include <catch2/catch.hpp>

// libsph links HDF5 privately, so its headers reach this test only if unit_tests links
// hdf5::hdf5 itself; without them the checks that open files with the C API report a failure
// instead of breaking the whole unit_tests build.
#if __has_include(<hdf5.h>)
#include <hdf5.h>
#define SPH_TEST_HAVE_HDF5 1
#else
#define SPH_TEST_HAVE_HDF5 0
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>

namespace fs = std::filesystem;
using namespace sph;

namespace {

// A fresh directory per test case, removed afterwards, so parallel ctest runs do not collide.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = fs::temp_directory_path() /
            ("sph_io_test_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool directory_has_only(const fs::path& dir, const std::vector<std::string>& names) {
  std::size_t count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++count;
    if (std::find(names.begin(), names.end(), entry.path().filename().string()) == names.end())
      return false;
  }
  return count == names.size();
}

template <int D>
ParticleSet<D> random_particles(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  const auto vec = [&] {
    Vec<D> v;
    for (int k = 0; k < D; ++k) v[k] = static_cast<Real>(u(rng));
    return v;
  };
  ParticleSet<D> ps;
  for (std::size_t i = 0; i < n; ++i) {
    const Kind kind = static_cast<Kind>(i % 4);
    const std::int32_t owner = kind == Kind::fluid ? fluid_body : static_cast<std::int32_t>(i % 3);
    ps.add(vec(), vec(), static_cast<Real>(1000 + u(rng)), static_cast<Real>(u(rng) + 11), kind,
           owner, vec().normalized());
    ps.p.back() = static_cast<Real>(u(rng) * 1e4);
    ps.x_body.back() = vec();
    ps.normal_body.back() = vec().normalized();
    ps.v_wall.back() = vec();
    ps.id.back() = static_cast<std::uint32_t>(rng());
  }
  return ps;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <int D>
void check_checkpoint_round_trip() {
  TempDir dir;
  const fs::path file = dir / "restart.h5";
  const ParticleSet<D> written = random_particles<D>(37, 1234 + D);
  io::CheckpointMeta meta;
  meta.time = 0.1 + 0.2;  // not exactly representable in decimal
  meta.step = 123456789012LL;
  meta.dt = 1.0 / 3.0;
  meta.scalars = {{"body0.angle", -0.7},
                  {"controller integral", 1e-300},
                  {"not a number", std::numeric_limits<double>::quiet_NaN()}};
  meta.arrays = {{"body0.q", {1.0, 0.0, 0.0, std::nextafter(0.0, 1.0)}}, {"empty", {}}};
  io::write_checkpoint<D>(file, written, meta);
  REQUIRE(directory_has_only(dir.path(), {"restart.h5"}));

  ParticleSet<D> read = random_particles<D>(3, 99);  // must be replaced, not appended to
  io::CheckpointMeta read_meta;
  read_meta.scalars["stale"] = 1;
  io::read_checkpoint<D>(file, read, read_meta);

  REQUIRE(read.size() == written.size());
  CHECK(same_bits(read.x, written.x));
  CHECK(same_bits(read.v, written.v));
  CHECK(same_bits(read.normal, written.normal));
  CHECK(same_bits(read.x_body, written.x_body));
  CHECK(same_bits(read.normal_body, written.normal_body));
  CHECK(same_bits(read.v_wall, written.v_wall));
  CHECK(same_bits(read.rho, written.rho));
  CHECK(same_bits(read.p, written.p));
  CHECK(same_bits(read.m, written.m));
  CHECK(read.kind == written.kind);
  CHECK(read.body == written.body);
  CHECK(read.id == written.id);
  for (int k = 0; k < 4; ++k) CHECK(read.count(static_cast<Kind>(k)) > 0);

  CHECK(std::memcmp(&read_meta.time, &meta.time, sizeof(double)) == 0);
  CHECK(read_meta.step == meta.step);
  CHECK(std::memcmp(&read_meta.dt, &meta.dt, sizeof(double)) == 0);
  REQUIRE(read_meta.scalars.size() == meta.scalars.size());
  CHECK(read_meta.scalars.at("body0.angle") == meta.scalars.at("body0.angle"));
  CHECK(read_meta.scalars.at("controller integral") == meta.scalars.at("controller integral"));
  CHECK(std::isnan(read_meta.scalars.at("not a number")));
  CHECK(read_meta.arrays == meta.arrays);
}

#if SPH_TEST_HAVE_HDF5
// Opens `file` and returns the shape of dataset `name` (empty if missing).
std::vector<hsize_t> dataset_shape(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return {};
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

template <class T>
std::vector<T> read_dataset(hid_t file, const char* name, hid_t mem_type, std::size_t count) {
  std::vector<T> out(count);
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  REQUIRE(H5Dread(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) >= 0);
  H5Dclose(set);
  return out;
}

template <class T>
T read_root_attribute(hid_t file, const char* name, hid_t mem_type) {
  T value{};
  REQUIRE(H5Aexists(file, name) > 0);
  const hid_t attr = H5Aopen(file, name, H5P_DEFAULT);
  REQUIRE(H5Aread(attr, mem_type, &value) >= 0);
  H5Aclose(attr);
  return value;
}
#endif

}  // namespace

TEST_CASE("io: checkpoint round trip is bit-exact in 2D", "[io]") {
  check_checkpoint_round_trip<2>();
}

TEST_CASE("io: checkpoint round trip is bit-exact in 3D", "[io]") {
  check_checkpoint_round_trip<3>();
}

TEST_CASE("io: checkpoint of an empty particle set round trips", "[io]") {
  TempDir dir;
  io::CheckpointMeta meta;
  meta.step = 7;
  io::write_checkpoint<3>(dir / "empty.h5", ParticleSet<3>{}, meta);
  ParticleSet<3> ps = random_particles<3>(5, 1);
  io::CheckpointMeta out;
  io::read_checkpoint<3>(dir / "empty.h5", ps, out);
  CHECK(ps.size() == 0);
  CHECK(ps.kind.empty());
  CHECK(out.step == 7);
}

TEST_CASE("io: read_checkpoint rejects missing, corrupt and mismatched files", "[io]") {
  TempDir dir;
  ParticleSet<2> ps2 = random_particles<2>(4, 2);
  io::CheckpointMeta meta;
  meta.step = 42;

  SECTION("missing file") {
    CHECK_THROWS_AS(io::read_checkpoint<2>(dir / "nope.h5", ps2, meta), std::runtime_error);
    CHECK_THROWS_WITH(io::read_checkpoint<2>(dir / "nope.h5", ps2, meta),
                      Catch::Contains("nope.h5"));
  }
  SECTION("not an HDF5 file") {
    std::ofstream(dir / "junk.h5") << "this is not HDF5";
    CHECK_THROWS_AS(io::read_checkpoint<2>(dir / "junk.h5", ps2, meta), std::runtime_error);
  }
  SECTION("truncated file") {
    io::write_checkpoint<2>(dir / "cut.h5", ps2, meta);
    fs::resize_file(dir / "cut.h5", fs::file_size(dir / "cut.h5") / 2);
    CHECK_THROWS_AS(io::read_checkpoint<2>(dir / "cut.h5", ps2, meta), std::runtime_error);
  }
  SECTION("a snapshot is not a checkpoint") {
    io::write_snapshot<2>(dir / "snap.h5", ps2, 0.0, 0);
    CHECK_THROWS_WITH(io::read_checkpoint<2>(dir / "snap.h5", ps2, meta),
                      Catch::Contains("not a checkpoint"));
  }
  SECTION("other dimension") {
    io::write_checkpoint<2>(dir / "two.h5", ps2, meta);
    ParticleSet<3> ps3 = random_particles<3>(2, 3);
    const ParticleSet<3> before = ps3;
    io::CheckpointMeta meta3;
    CHECK_THROWS_WITH(io::read_checkpoint<3>(dir / "two.h5", ps3, meta3), Catch::Contains("2D"));
    CHECK(ps3.x == before.x);  // untouched on failure
    CHECK(meta3.step == 0);
  }
#if SPH_TEST_HAVE_HDF5
  SECTION("other Real size") {
    io::write_checkpoint<2>(dir / "real.h5", ps2, meta);
    const hid_t f = H5Fopen((dir / "real.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    REQUIRE(f >= 0);
    const hid_t attr = H5Aopen(f, "real_bytes", H5P_DEFAULT);
    const int other = sizeof(Real) == 8 ? 4 : 8;
    REQUIRE(H5Awrite(attr, H5T_NATIVE_INT, &other) >= 0);
    H5Aclose(attr);
    H5Fclose(f);
    CHECK_THROWS_WITH(io::read_checkpoint<2>(dir / "real.h5", ps2, meta), Catch::Contains("Real"));
  }
#endif
}

TEST_CASE("io: write_checkpoint rejects unusable meta keys", "[io]") {
  TempDir dir;
  io::CheckpointMeta meta;
  meta.arrays["a/b"] = {1.0};
  CHECK_THROWS_AS(io::write_checkpoint<2>(dir / "c.h5", ParticleSet<2>{}, meta),
                  std::invalid_argument);
  CHECK(fs::is_empty(dir.path()));
}

#if SPH_TEST_HAVE_HDF5
TEST_CASE("io: snapshot has the documented datasets and attributes", "[io]") {
  TempDir dir;
  const ParticleSet<2> ps = random_particles<2>(11, 5);
  std::vector<double> wall_distance(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) wall_distance[i] = 0.5 * static_cast<double>(i);
  const fs::path file = dir / "snap_000003.h5";
  io::write_snapshot<2>(file, ps, 1.25, 3, {{"wall_distance", wall_distance}});
  REQUIRE(directory_has_only(dir.path(), {"snap_000003.h5"}));

  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hsize_t n = ps.size();
  CHECK(dataset_shape(f, "position") == std::vector<hsize_t>{n, 3});
  CHECK(dataset_shape(f, "velocity") == std::vector<hsize_t>{n, 3});
  for (const char* name : {"density", "pressure", "mass", "kind", "body", "id", "wall_distance"})
    CHECK(dataset_shape(f, name) == std::vector<hsize_t>{n});
  CHECK(dataset_shape(f, "normal").empty());  // only what the brief lists goes to snapshots

  const auto position = read_dataset<double>(f, "position", H5T_NATIVE_DOUBLE, 3 * ps.size());
  const auto velocity = read_dataset<double>(f, "velocity", H5T_NATIVE_DOUBLE, 3 * ps.size());
  const auto density = read_dataset<double>(f, "density", H5T_NATIVE_DOUBLE, ps.size());
  const auto kind = read_dataset<std::uint8_t>(f, "kind", H5T_NATIVE_UINT8, ps.size());
  const auto body = read_dataset<std::int32_t>(f, "body", H5T_NATIVE_INT32, ps.size());
  const auto id = read_dataset<std::uint32_t>(f, "id", H5T_NATIVE_UINT32, ps.size());
  const auto extra = read_dataset<double>(f, "wall_distance", H5T_NATIVE_DOUBLE, ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    CHECK(position[3 * i] == static_cast<double>(ps.x[i][0]));
    CHECK(position[3 * i + 1] == static_cast<double>(ps.x[i][1]));
    CHECK(position[3 * i + 2] == 0.0);
    CHECK(velocity[3 * i + 1] == static_cast<double>(ps.v[i][1]));
    CHECK(velocity[3 * i + 2] == 0.0);
    CHECK(density[i] == static_cast<double>(ps.rho[i]));
    CHECK(kind[i] == static_cast<std::uint8_t>(ps.kind[i]));
    CHECK(body[i] == ps.body[i]);
    CHECK(id[i] == ps.id[i]);
    CHECK(extra[i] == wall_distance[i]);
  }

  // On-disk types are fixed whatever Real is, so readers need no per-build logic.
  const hid_t set = H5Dopen2(f, "density", H5P_DEFAULT);
  const hid_t type = H5Dget_type(set);
  CHECK(H5Tequal(type, H5T_IEEE_F64LE) > 0);
  H5Tclose(type);
  H5Dclose(set);

  CHECK(read_root_attribute<double>(f, "time", H5T_NATIVE_DOUBLE) == 1.25);
  CHECK(read_root_attribute<long long>(f, "step", H5T_NATIVE_LLONG) == 3);
  CHECK(read_root_attribute<int>(f, "dimension", H5T_NATIVE_INT) == 2);
  H5Fclose(f);
}

TEST_CASE("io: 3D snapshot keeps z and rejects a wrongly sized extra field", "[io]") {
  TempDir dir;
  const ParticleSet<3> ps = random_particles<3>(6, 8);
  io::write_snapshot<3>(dir / "s.h5", ps, 0.0, 0);
  const hid_t f = H5Fopen((dir / "s.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const auto position = read_dataset<double>(f, "position", H5T_NATIVE_DOUBLE, 3 * ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i)
    CHECK(position[3 * i + 2] == static_cast<double>(ps.x[i][2]));
  CHECK(read_root_attribute<int>(f, "dimension", H5T_NATIVE_INT) == 3);
  H5Fclose(f);

  CHECK_THROWS_AS(io::write_snapshot<3>(dir / "bad.h5", ps, 0.0, 0, {{"short", {1.0}}}),
                  std::invalid_argument);
  CHECK_THROWS_AS(io::write_snapshot<3>(dir / "bad.h5", ps, 0.0, 0,
                                        {{"density", std::vector<double>(ps.size())}}),
                  std::invalid_argument);
  CHECK(directory_has_only(dir.path(), {"s.h5"}));
}
#else
TEST_CASE("io: snapshot layout checks need the HDF5 headers", "[io]") {
  FAIL("unit_tests is built without hdf5.h on its include path: link it to hdf5::hdf5");
}
#endif

TEST_CASE("io: snapshot into a missing directory throws naming the file", "[io]") {
  TempDir dir;
  CHECK_THROWS_WITH(io::write_snapshot<2>(dir / "no_such_dir/s.h5", ParticleSet<2>{}, 0.0, 0),
                    Catch::Contains("s.h5"));
}

TEST_CASE("io: XDMF series lists every snapshot and survives load and truncate", "[io]") {
  TempDir dir;
  const fs::path xdmf = dir / "run.xdmf";
  io::XdmfSeries series(xdmf, 2);
  const std::vector<double> times{0.0, 0.1, 0.2 + 1e-13, 0.30000000000000004};
  for (std::size_t i = 0; i < times.size(); ++i)
    series.add("snapshots/snap_" + std::to_string(i) + ".h5", times[i], 100 + i,
               i == 3 ? std::vector<std::string>{"wall_distance"} : std::vector<std::string>{});
  REQUIRE(series.size() == 4);
  REQUIRE(directory_has_only(dir.path(), {"run.xdmf"}));

  const std::string text = read_text(xdmf);
  CHECK_THAT(text, Catch::Contains("CollectionType=\"Temporal\""));
  CHECK_THAT(text, Catch::Contains("TopologyType=\"Polyvertex\""));
  CHECK_THAT(text, Catch::Contains("snapshots/snap_3.h5:/position"));
  CHECK_THAT(text, Catch::Contains("snapshots/snap_3.h5:/wall_distance"));
  CHECK_THAT(text, Catch::Contains("NumberType=\"UChar\" Precision=\"1\""));
  for (std::size_t i = 0; i < times.size(); ++i) {
    CHECK_THAT(text, Catch::Contains("snap_" + std::to_string(i) + ".h5:/velocity"));
    CHECK_THAT(text, Catch::Contains("NumberOfElements=\"" + std::to_string(100 + i) + "\""));
  }
  CHECK_THAT(text, Catch::Contains("<Time Value=\"0.1\"/>"));
  CHECK_THAT(text, Catch::Contains("<Time Value=\"0.30000000000000004\"/>"));

  io::XdmfSeries loaded = io::XdmfSeries::load(xdmf);
  REQUIRE(loaded.size() == 4);
  CHECK(loaded.dimension() == 2);
  for (std::size_t i = 0; i < times.size(); ++i) {
    CHECK(loaded.entries()[i].file == series.entries()[i].file);
    CHECK(loaded.entries()[i].time == times[i]);
    CHECK(loaded.entries()[i].particle_count == 100 + i);
    CHECK(loaded.entries()[i].extra_fields == series.entries()[i].extra_fields);
  }

  loaded.truncate_after(0.2);  // keeps 0.2 + 1e-13: within the tolerance
  CHECK(loaded.size() == 3);
  loaded.add("snapshots/snap_3b.h5", 0.3, 7);
  const io::XdmfSeries again = io::XdmfSeries::load(xdmf);
  REQUIRE(again.size() == 4);
  CHECK(again.entries()[3].file == "snapshots/snap_3b.h5");
  CHECK(read_text(xdmf).find("snap_3.h5") == std::string::npos);
}

TEST_CASE("io: XDMF escapes file names and rejects foreign files", "[io]") {
  TempDir dir;
  io::XdmfSeries series(dir / "odd.xdmf", 3);
  series.add("a&b <\"c\">.h5", 1.0, 1);
  const std::string text = read_text(dir / "odd.xdmf");
  CHECK(text.find("a&b") == std::string::npos);
  CHECK(io::XdmfSeries::load(dir / "odd.xdmf").entries().at(0).file == "a&b <\"c\">.h5");

  CHECK_THROWS_AS(io::XdmfSeries::load(dir / "missing.xdmf"), std::runtime_error);
  io::write_text_atomically(dir / "cut.xdmf", text.substr(0, text.find("</Grid>")));
  CHECK_THROWS_AS(io::XdmfSeries::load(dir / "cut.xdmf"), std::runtime_error);
  CHECK_THROWS_AS(io::XdmfSeries(dir / "x.xdmf", 4), std::invalid_argument);
}

TEST_CASE("io: time series CSV round trip including NaN", "[io]") {
  TempDir dir;
  const fs::path csv = dir / "probes.csv";
  io::TimeSeries ts({"t", "P1", "P2"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ts.append({0.0, 1.0 / 3.0, -2.5e-310});
  ts.append({0.1, nan, std::numeric_limits<double>::infinity()});
  ts.append({0.2, -nan, 123456789.123456789});
  ts.write(csv);
  REQUIRE(directory_has_only(dir.path(), {"probes.csv"}));

  const std::string text = read_text(csv);
  CHECK(text.rfind("t,P1,P2\n", 0) == 0);
  CHECK_THAT(text, Catch::Contains("0.1,nan,inf\n"));
  CHECK(text.find("-nan") == std::string::npos);

  io::TimeSeries loaded = io::TimeSeries::load(csv);
  CHECK(loaded.header() == ts.header());
  REQUIRE(loaded.rows().size() == 3);
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const double a = ts.rows()[i][j], b = loaded.rows()[i][j];
      CHECK(((std::isnan(a) && std::isnan(b)) || a == b));
    }

  loaded.truncate_after(0.1);
  CHECK(loaded.rows().size() == 2);
  CHECK_THROWS_AS(loaded.append({1.0}), std::invalid_argument);
}

TEST_CASE("io: time series load reports bad rows with file and line", "[io]") {
  TempDir dir;
  io::write_text_atomically(dir / "short.csv", "t,a,b\n0,1,2\n1,2\n");
  CHECK_THROWS_WITH(io::TimeSeries::load(dir / "short.csv"), Catch::Contains("short.csv:3"));
  io::write_text_atomically(dir / "text.csv", "t,a\n0,1\n1,abc\n");
  CHECK_THROWS_WITH(io::TimeSeries::load(dir / "text.csv"), Catch::Contains("text.csv:3"));
  io::write_text_atomically(dir / "empty_cell.csv", "t,a\n0,\n");
  CHECK_THROWS_AS(io::TimeSeries::load(dir / "empty_cell.csv"), std::runtime_error);
  CHECK_THROWS_AS(io::TimeSeries::load(dir / "missing.csv"), std::runtime_error);
  io::write_text_atomically(dir / "header_only.csv", "t,a\n");
  CHECK(io::TimeSeries::load(dir / "header_only.csv").rows().empty());
}

TEST_CASE("io: write_atomically replaces the target and leaves no temporary", "[io]") {
  TempDir dir;
  const fs::path target = dir / "out.txt";
  io::write_text_atomically(target, "first");
  io::write_text_atomically(target, "second");
  CHECK(read_text(target) == "second");
  CHECK(directory_has_only(dir.path(), {"out.txt"}));
  CHECK(io::temporary_path(target).parent_path() == target.parent_path());
}

TEST_CASE("io: write_atomically leaves the target alone if the writer throws", "[io]") {
  TempDir dir;
  const fs::path target = dir / "out.txt";
  io::write_text_atomically(target, "original");
  fs::path seen;
  CHECK_THROWS_WITH(io::write_atomically(target,
                                         [&](const fs::path& temporary) {
                                           seen = temporary;
                                           std::ofstream(temporary) << "partial";
                                           throw std::runtime_error("writer failed");
                                         }),
                    "writer failed");
  CHECK(seen == io::temporary_path(target));
  CHECK(read_text(target) == "original");
  CHECK(directory_has_only(dir.path(), {"out.txt"}));

  // A writer that throws before creating anything must not leave a target either.
  CHECK_THROWS(io::write_atomically(dir / "new.txt", [](const fs::path&) { throw 42; }));
  CHECK_FALSE(fs::exists(dir / "new.txt"));
}
