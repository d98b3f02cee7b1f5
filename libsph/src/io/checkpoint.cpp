#include <sph/io/atomic_file.hpp>
#include <sph/io/checkpoint.hpp>

#include <hdf5.h>

#include "hdf5_handle.hpp"

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

// Bumped whenever the layout changes, so an old file fails loudly instead of loading wrongly.
// 2: normal_body (body-frame normals) added.
constexpr int checkpoint_version = 2;

using detail::Handle;

hid_t native_real() {
  return sizeof(Real) == sizeof(double) ? H5T_NATIVE_DOUBLE : H5T_NATIVE_FLOAT;
}
hid_t file_real() { return sizeof(Real) == sizeof(double) ? H5T_IEEE_F64LE : H5T_IEEE_F32LE; }

template <int D>
const void* raw(const std::vector<Vec<D>>& a) {
  static_assert(sizeof(Vec<D>) == D * sizeof(Real), "Vec<D> must be D packed Reals");
  return a.data();
}

template <int D>
void* raw(std::vector<Vec<D>>& a) {
  static_assert(sizeof(Vec<D>) == D * sizeof(Real), "Vec<D> must be D packed Reals");
  return a.data();
}

void check_key(const std::string& key) {
  if (key.empty() || key == "." || key.find('/') != std::string::npos)
    throw std::invalid_argument("write_checkpoint: bad meta key '" + key + "'");
}

// Every failure message names the checkpoint and the object that failed.
class Context {
 public:
  Context(const char* operation, const fs::path& file) : operation_(operation), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(std::string(operation_) + " " + file_.string() + ": " + what);
  }

  Handle create_group(hid_t loc, const std::string& name) const {
    Handle g(H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("cannot create group '" + name + "'");
    return g;
  }

  Handle open_group(hid_t loc, const std::string& name) const {
    Handle g(H5Gopen2(loc, name.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) fail("missing group '" + name + "'");
    return g;
  }

  // cols == 0 writes a 1-D dataset of `rows` values.
  void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                     const void* data, hsize_t rows, hsize_t cols = 0) const {
    detail::write_dataset(loc, name, file_type, mem_type, data, rows, cols, [this](const std::string& w) { fail(w); });
  }

  void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type,
                       const void* value) const {
    detail::write_attribute(loc, name, file_type, mem_type, value, [this](const std::string& w) { fail(w); });
  }

  /// Rows of a dataset that must have `cols` columns (cols == 0: a 1-D dataset).
  hsize_t rows(hid_t loc, const std::string& name, hsize_t cols = 0) const {
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail("missing dataset '" + name + "'");
    Handle space(H5Dget_space(set.get()), H5Sclose);
    if (!space.valid()) fail("cannot read the shape of dataset '" + name + "'");
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank != (cols == 0 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        (cols != 0 && dims[1] != cols))
      fail("dataset '" + name + "' has the wrong shape");
    return dims[0];
  }

  void read_dataset(hid_t loc, const std::string& name, hid_t mem_type, void* data,
                    hsize_t expected_rows, hsize_t cols = 0) const {
    if (rows(loc, name, cols) != expected_rows)
      fail("dataset '" + name + "' does not have " + std::to_string(expected_rows) + " rows");
    if (expected_rows == 0) return;
    Handle set(H5Dopen2(loc, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid() || H5Dread(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail("cannot read dataset '" + name + "'");
  }

  void read_attribute(hid_t loc, const std::string& name, hid_t mem_type, void* value) const {
    if (H5Aexists(loc, name.c_str()) <= 0) fail("missing attribute '" + name + "'");
    Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
    if (!attr.valid()) fail("cannot open attribute '" + name + "'");
    Handle space(H5Aget_space(attr.get()), H5Sclose);
    // A non-scalar attribute would overrun `value`.
    if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
      fail("attribute '" + name + "' is not a single value");
    if (H5Aread(attr.get(), mem_type, value) < 0) fail("cannot read attribute '" + name + "'");
  }

  int read_int(hid_t loc, const std::string& name) const {
    int value = 0;
    read_attribute(loc, name, H5T_NATIVE_INT, &value);
    return value;
  }

 private:
  const char* operation_;
  const fs::path& file_;
};

herr_t collect_attribute_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

std::vector<std::string> link_names(const Context& ctx, hid_t group, const std::string& what) {
  H5G_info_t info;
  if (H5Gget_info(group, &info) < 0) ctx.fail("cannot list group '" + what + "'");
  std::vector<std::string> names;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length =
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0) ctx.fail("cannot list group '" + what + "'");
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT) < 0)
      ctx.fail("cannot list group '" + what + "'");
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

}  // namespace

template <int D>
void write_checkpoint(const fs::path& file, const ParticleSet<D>& particles,
                      const CheckpointMeta& meta) {
  const std::size_t n = particles.size();
  const bool same =
      particles.v.size() == n && particles.rho.size() == n && particles.p.size() == n &&
      particles.m.size() == n && particles.kind.size() == n && particles.body.size() == n &&
      particles.id.size() == n && particles.normal.size() == n && particles.normal_body.size() == n &&
      particles.x_body.size() == n &&
      particles.v_wall.size() == n;
  if (!same) throw std::invalid_argument("write_checkpoint: particle fields differ in length");
  for (const auto& entry : meta.scalars) check_key(entry.first);
  for (const auto& entry : meta.arrays) check_key(entry.first);
  // Failures must surface as exceptions, not as HDF5's stack dump on stderr.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);

  const Context ctx("write_checkpoint", file);
  write_atomically(file, [&](const fs::path& temporary) {
    Handle h5(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!h5.valid()) ctx.fail("cannot create " + temporary.string());
    const hid_t root = h5.get();
    const hsize_t rows = n;
    ctx.write_dataset(root, "x", file_real(), native_real(), raw<D>(particles.x), rows, D);
    ctx.write_dataset(root, "v", file_real(), native_real(), raw<D>(particles.v), rows, D);
    ctx.write_dataset(root, "normal", file_real(), native_real(), raw<D>(particles.normal), rows,
                      D);
    ctx.write_dataset(root, "normal_body", file_real(), native_real(), raw<D>(particles.normal_body), rows,
                      D);
    ctx.write_dataset(root, "v_wall", file_real(), native_real(), raw<D>(particles.v_wall), rows,
                      D);
    ctx.write_dataset(root, "x_body", file_real(), native_real(), raw<D>(particles.x_body), rows,
                      D);
    ctx.write_dataset(root, "rho", file_real(), native_real(), particles.rho.data(), rows);
    ctx.write_dataset(root, "p", file_real(), native_real(), particles.p.data(), rows);
    ctx.write_dataset(root, "m", file_real(), native_real(), particles.m.data(), rows);
    static_assert(sizeof(Kind) == sizeof(std::uint8_t));
    ctx.write_dataset(root, "kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, particles.kind.data(), rows);
    ctx.write_dataset(root, "body", H5T_STD_I32LE, H5T_NATIVE_INT32, particles.body.data(), rows);
    ctx.write_dataset(root, "id", H5T_STD_U32LE, H5T_NATIVE_UINT32, particles.id.data(), rows);

    const int version = checkpoint_version;
    const int dimension = D;
    const int real_bytes = static_cast<int>(sizeof(Real));
    ctx.write_attribute(root, "checkpoint_version", H5T_STD_I32LE, H5T_NATIVE_INT, &version);
    ctx.write_attribute(root, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
    ctx.write_attribute(root, "real_bytes", H5T_STD_I32LE, H5T_NATIVE_INT, &real_bytes);
    ctx.write_attribute(root, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &meta.time);
    ctx.write_attribute(root, "step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &meta.step);
    ctx.write_attribute(root, "dt", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &meta.dt);

    Handle scalars = ctx.create_group(root, "scalars");
    for (const auto& [key, value] : meta.scalars)
      ctx.write_attribute(scalars.get(), key, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
    if (!scalars.close()) ctx.fail("cannot close group 'scalars'");
    Handle arrays = ctx.create_group(root, "arrays");
    for (const auto& [key, values] : meta.arrays)
      ctx.write_dataset(arrays.get(), key, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(),
                        values.size());
    if (!arrays.close()) ctx.fail("cannot close group 'arrays'");
    if (!h5.close()) ctx.fail("cannot close " + temporary.string());
  });
}

template <int D>
void read_checkpoint(const fs::path& file, ParticleSet<D>& particles, CheckpointMeta& meta) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Context ctx("read_checkpoint", file);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) ctx.fail("no such file");
  if (H5Fis_hdf5(file.c_str()) <= 0) ctx.fail("not an HDF5 file (truncated or corrupt?)");
  Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.valid()) ctx.fail("cannot open (corrupt?)");
  const hid_t root = h5.get();

  if (H5Aexists(root, "checkpoint_version") <= 0)
    ctx.fail("not a checkpoint (no 'checkpoint_version')");
  const int version = ctx.read_int(root, "checkpoint_version");
  if (version != checkpoint_version)
    ctx.fail("checkpoint version " + std::to_string(version) + ", this build reads version " +
             std::to_string(checkpoint_version));
  const int dimension = ctx.read_int(root, "dimension");
  if (dimension != D)
    ctx.fail("written by a " + std::to_string(dimension) + "D run, cannot load into " +
             std::to_string(D) + "D");
  const int real_bytes = ctx.read_int(root, "real_bytes");
  if (real_bytes != static_cast<int>(sizeof(Real)))
    ctx.fail("stores " + std::to_string(real_bytes) + "-byte Real but this build uses " +
             std::to_string(sizeof(Real)) + "-byte Real (SPH_USE_FLOAT differs)");

  CheckpointMeta m;
  ctx.read_attribute(root, "time", H5T_NATIVE_DOUBLE, &m.time);
  ctx.read_attribute(root, "step", H5T_NATIVE_LLONG, &m.step);
  ctx.read_attribute(root, "dt", H5T_NATIVE_DOUBLE, &m.dt);

  const hsize_t n = ctx.rows(root, "rho");
  const std::size_t count = static_cast<std::size_t>(n);
  ParticleSet<D> ps;
  ps.x.resize(count);
  ps.v.resize(count);
  ps.normal.resize(count);
  ps.normal_body.resize(count);
  ps.x_body.resize(count);
  ps.v_wall.resize(count);
  ps.rho.resize(count);
  ps.p.resize(count);
  ps.m.resize(count);
  ps.body.resize(count);
  ps.id.resize(count);
  std::vector<std::uint8_t> kind(count);
  ctx.read_dataset(root, "x", native_real(), raw<D>(ps.x), n, D);
  ctx.read_dataset(root, "v", native_real(), raw<D>(ps.v), n, D);
  ctx.read_dataset(root, "normal", native_real(), raw<D>(ps.normal), n, D);
  ctx.read_dataset(root, "normal_body", native_real(), raw<D>(ps.normal_body), n, D);
  ctx.read_dataset(root, "x_body", native_real(), raw<D>(ps.x_body), n, D);
  ctx.read_dataset(root, "v_wall", native_real(), raw<D>(ps.v_wall), n, D);
  ctx.read_dataset(root, "rho", native_real(), ps.rho.data(), n);
  ctx.read_dataset(root, "p", native_real(), ps.p.data(), n);
  ctx.read_dataset(root, "m", native_real(), ps.m.data(), n);
  ctx.read_dataset(root, "kind", H5T_NATIVE_UINT8, kind.data(), n);
  ctx.read_dataset(root, "body", H5T_NATIVE_INT32, ps.body.data(), n);
  ctx.read_dataset(root, "id", H5T_NATIVE_UINT32, ps.id.data(), n);
  ps.kind.reserve(count);
  for (const std::uint8_t k : kind) {
    if (kind_name(static_cast<Kind>(k)) == "unknown")
      ctx.fail("dataset 'kind' holds unknown particle kind " + std::to_string(k));
    ps.kind.push_back(static_cast<Kind>(k));
  }

  {
    Handle scalars = ctx.open_group(root, "scalars");
    std::vector<std::string> names;
    hsize_t index = 0;
    if (H5Aiterate2(scalars.get(), H5_INDEX_NAME, H5_ITER_INC, &index, collect_attribute_name,
                    &names) < 0)
      ctx.fail("cannot list group 'scalars'");
    for (const std::string& name : names)
      ctx.read_attribute(scalars.get(), name, H5T_NATIVE_DOUBLE, &m.scalars[name]);
  }
  {
    Handle arrays = ctx.open_group(root, "arrays");
    for (const std::string& name : link_names(ctx, arrays.get(), "arrays")) {
      std::vector<double>& values = m.arrays[name];
      values.resize(static_cast<std::size_t>(ctx.rows(arrays.get(), name)));
      ctx.read_dataset(arrays.get(), name, H5T_NATIVE_DOUBLE, values.data(), values.size());
    }
  }

  particles = std::move(ps);
  meta = std::move(m);
}

template void write_checkpoint<2>(const fs::path&, const ParticleSet<2>&, const CheckpointMeta&);
template void write_checkpoint<3>(const fs::path&, const ParticleSet<3>&, const CheckpointMeta&);
template void read_checkpoint<2>(const fs::path&, ParticleSet<2>&, CheckpointMeta&);
template void read_checkpoint<3>(const fs::path&, ParticleSet<3>&, CheckpointMeta&);

}  // namespace sph::io
