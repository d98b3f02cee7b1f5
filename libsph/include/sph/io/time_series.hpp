#pragma once
/// Per-step scalar histories (probe pressures, forces, body positions) kept in memory and saved as
/// CSV, rewritten whole so a run killed mid-write still leaves a readable file.
///
/// Format: a header line `t,P1,P2,...` then one row per append(); values are printed in the
/// shortest form that reads back to the same double, NaN as `nan`. The first column is time.
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

class TimeSeries {
 public:
  /// Throws std::invalid_argument if the header is empty or a name holds ',', '"' or a newline.
  explicit TimeSeries(std::vector<std::string> header);

  /// Throws std::invalid_argument unless the row has one value per header column.
  void append(std::vector<double> row);

  /// Writes atomically (io/atomic_file.hpp).
  void write(const std::filesystem::path& csv) const;

  /// Reads a file written by write(); throws std::runtime_error naming the file and line on a
  /// missing file, a row of the wrong length or a non-numeric cell.
  static TimeSeries load(const std::filesystem::path& csv);

  /// Drops rows whose time is later than `t` (beyond a 1e-12 tolerance), e.g. before a restarted
  /// run appends those steps again.
  void truncate_after(double t);

  const std::vector<std::string>& header() const { return header_; }
  const std::vector<std::vector<double>>& rows() const { return rows_; }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<double>> rows_;
};

}  // namespace sph::io
