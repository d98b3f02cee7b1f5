#pragma once
/// The .xdmf index that lets ParaView open a run's snapshots (io/snapshot.hpp) as one time series.
///
/// The file is an XDMF 2 temporal collection; each entry is a Polyvertex grid whose geometry and
/// point attributes point into one snapshot HDF5 file. XDMF 2 is used because both of ParaView's
/// XDMF readers (and VisIt) accept a Polyvertex topology without a connectivity array.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

class XdmfSeries {
 public:
  struct Entry {
    std::string file;  ///< snapshot path relative to the .xdmf
    double time = 0;
    std::size_t particle_count = 0;
    std::vector<std::string> extra_fields;  ///< names of the snapshot's extra float64 datasets
  };

  XdmfSeries(std::filesystem::path xdmf_file, int dimension);

  /// Appends a snapshot and rewrites the whole .xdmf atomically, so the file on disk is always
  /// complete. `extra_fields` lists the extra scalar datasets the snapshot was written with.
  void add(const std::string& snapshot_file_relative_to_xdmf, double time,
           std::size_t particle_count, const std::vector<std::string>& extra_fields = {});

  /// Drops entries later than `time` (beyond a 1e-12 tolerance), e.g. those a restarted run is
  /// about to write again. Changes memory only; the next add() or write() updates the file.
  void truncate_after(double time);

  std::size_t size() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }
  int dimension() const { return dimension_; }
  const std::filesystem::path& path() const { return xdmf_file_; }

  void write() const;

  /// Reads back a file written by this class (not general XDMF); throws std::runtime_error naming
  /// the file and line if it is missing or not in that format.
  static XdmfSeries load(const std::filesystem::path& xdmf_file);

 private:
  std::filesystem::path xdmf_file_;
  int dimension_;
  std::vector<Entry> entries_;
};

}  // namespace sph::io
