#pragma once
// Reading the reference data of data/experiments: CSV files that open with '# source:' lines,
// then a header line, then rows of numbers.
#include <filesystem>
#include <utility>
#include <vector>

namespace sph::app {

/// The first two columns of a data/experiments file, row by row, in file order. Lines starting
/// with '#' and the header line are skipped. Throws std::runtime_error naming the file if it
/// cannot be opened or a row does not start with two numbers.
std::vector<std::pair<double, double>> read_reference_columns(const std::filesystem::path& file);

}  // namespace sph::app
