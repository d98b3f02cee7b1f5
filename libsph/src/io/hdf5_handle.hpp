#pragma once
// Private to libsph's io: owns one HDF5 identifier. close() reports failure (a failed file close
// can mean lost data); the destructor only cleans up after an exception.
#include <hdf5.h>

#include <string>

namespace sph::io::detail {

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  bool close() {
    const herr_t rc = closer_(id_);
    id_ = -1;
    return rc >= 0;
  }

 private:
  hid_t id_;
  Closer closer_;
};

/// Writes a dataset of `rows` values (cols == 0) or rows x cols values under `loc`; every HDF5
/// failure goes to fail(what), which must throw.
template <class Fail>
void write_dataset(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* data,
                   hsize_t rows, hsize_t cols, const Fail& fail) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 0 ? 1 : 2, dims, nullptr), H5Sclose);
  if (!space.valid()) fail("cannot create dataspace for dataset '" + name + "'");
  Handle set(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
  if (!set.valid()) fail("cannot create dataset '" + name + "'");
  // HDF5 rejects a null buffer even for zero elements, and there is nothing to write anyway.
  if (rows * (cols == 0 ? 1 : cols) > 0 && H5Dwrite(set.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("cannot write dataset '" + name + "'");
  if (!set.close()) fail("cannot close dataset '" + name + "'");
}

/// Writes a scalar attribute under `loc`; every HDF5 failure goes to fail(what), which must throw.
template <class Fail>
void write_attribute(hid_t loc, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                     const Fail& fail) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!space.valid()) fail("cannot create dataspace for attribute '" + name + "'");
  Handle attr(H5Acreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.valid()) fail("cannot create attribute '" + name + "'");
  if (H5Awrite(attr.get(), mem_type, value) < 0) fail("cannot write attribute '" + name + "'");
  if (!attr.close()) fail("cannot close attribute '" + name + "'");
}

}  // namespace sph::io::detail
