#include <sph/io/atomic_file.hpp>
#include <sph/io/snapshot.hpp>

#include <hdf5.h>

#include "hdf5_handle.hpp"

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

using detail::Handle;

class SnapshotWriter {
 public:
  SnapshotWriter(const fs::path& target, hid_t file) : target_(target), file_(file) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("write_snapshot " + target_.string() + ": " + what);
  }

  void dataset(const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
               hsize_t rows, hsize_t cols = 0) {
    detail::write_dataset(file_, name, file_type, mem_type, data, rows, cols, [this](const std::string& w) { fail(w); });
  }

  void attribute(const std::string& name, hid_t file_type, hid_t mem_type, const void* value) {
    detail::write_attribute(file_, name, file_type, mem_type, value, [this](const std::string& w) { fail(w); });
  }

 private:
  const fs::path& target_;
  hid_t file_;
};

hid_t native_real() {
  return sizeof(Real) == sizeof(double) ? H5T_NATIVE_DOUBLE : H5T_NATIVE_FLOAT;
}

// ParaView wants three coordinates per point whatever the dimension.
template <int D>
std::vector<double> as_xyz(const std::vector<Vec<D>>& a) {
  std::vector<double> out(3 * a.size(), 0.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < D; ++k)
      out[3 * i + static_cast<std::size_t>(k)] = static_cast<double>(a[i][k]);
  return out;
}

const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names{"position", "velocity", "density", "pressure",
                                           "mass",     "kind",     "body",    "id"};
  return names;
}

template <int D>
void check_sizes(const ParticleSet<D>& ps) {
  const std::size_t n = ps.size();
  const bool same = ps.v.size() == n && ps.rho.size() == n && ps.p.size() == n &&
                    ps.m.size() == n && ps.kind.size() == n && ps.body.size() == n &&
                    ps.id.size() == n;
  if (!same) throw std::invalid_argument("write_snapshot: particle fields differ in length");
}

void check_extra_fields(const ExtraFields& extra, std::size_t n) {
  std::set<std::string> seen;
  for (const auto& [name, values] : extra) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
      throw std::invalid_argument("write_snapshot: bad extra field name '" + name + "'");
    if (reserved_names().count(name) || !seen.insert(name).second)
      throw std::invalid_argument("write_snapshot: duplicate field name '" + name + "'");
    if (values.size() != n)
      throw std::invalid_argument("write_snapshot: extra field '" + name + "' has " +
                                  std::to_string(values.size()) + " values for " +
                                  std::to_string(n) + " particles");
  }
}

}  // namespace

template <int D>
void write_snapshot(const fs::path& file, const ParticleSet<D>& particles, double time,
                    long long step, const ExtraFields& extra_fields) {
  const std::size_t n = particles.size();
  check_sizes(particles);
  check_extra_fields(extra_fields, n);
  // Failures must surface as exceptions, not as HDF5's stack dump on stderr.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);

  write_atomically(file, [&](const fs::path& temporary) {
    Handle h5(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!h5.valid())
      throw std::runtime_error("write_snapshot " + file.string() + ": cannot create " +
                               temporary.string());
    SnapshotWriter w(file, h5.get());
    const hsize_t rows = n;
    const std::vector<double> xyz = as_xyz<D>(particles.x);
    const std::vector<double> uvw = as_xyz<D>(particles.v);
    w.dataset("position", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, xyz.data(), rows, 3);
    w.dataset("velocity", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, uvw.data(), rows, 3);
    // HDF5 widens float to float64 itself when Real is float.
    w.dataset("density", H5T_IEEE_F64LE, native_real(), particles.rho.data(), rows);
    w.dataset("pressure", H5T_IEEE_F64LE, native_real(), particles.p.data(), rows);
    w.dataset("mass", H5T_IEEE_F64LE, native_real(), particles.m.data(), rows);
    static_assert(sizeof(Kind) == sizeof(std::uint8_t));
    w.dataset("kind", H5T_STD_U8LE, H5T_NATIVE_UINT8, particles.kind.data(), rows);
    w.dataset("body", H5T_STD_I32LE, H5T_NATIVE_INT32, particles.body.data(), rows);
    w.dataset("id", H5T_STD_U32LE, H5T_NATIVE_UINT32, particles.id.data(), rows);
    for (const auto& [name, values] : extra_fields)
      w.dataset(name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.data(), rows);

    const long long step_value = step;
    const int dimension = D;
    w.attribute("time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
    w.attribute("step", H5T_STD_I64LE, H5T_NATIVE_LLONG, &step_value);
    w.attribute("dimension", H5T_STD_I32LE, H5T_NATIVE_INT, &dimension);
    if (!h5.close()) w.fail("cannot close " + temporary.string());
  });
}

template void write_snapshot<2>(const fs::path&, const ParticleSet<2>&, double, long long,
                                const ExtraFields&);
template void write_snapshot<3>(const fs::path&, const ParticleSet<3>&, double, long long,
                                const ExtraFields&);

}  // namespace sph::io
