#include <sph/io/atomic_file.hpp>
#include <sph/io/time_series.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace sph::io {

namespace fs = std::filesystem;

namespace {

// Shortest round-trip text; NaN always as `nan` (to_chars may print `-nan`), which numpy,
// pandas and from_chars all read.
void append_number(std::string& out, double value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  out.append(buffer.data(), result.ptr);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) return cells;
    begin = comma + 1;
  }
}

}  // namespace

TimeSeries::TimeSeries(std::vector<std::string> header) : header_(std::move(header)) {
  if (header_.empty()) throw std::invalid_argument("TimeSeries: empty header");
  for (const std::string& name : header_)
    if (name.find_first_of(",\"\r\n") != std::string::npos)
      throw std::invalid_argument("TimeSeries: column name '" + name + "' is not CSV-safe");
}

void TimeSeries::append(std::vector<double> row) {
  if (row.size() != header_.size())
    throw std::invalid_argument("TimeSeries::append: row has " + std::to_string(row.size()) +
                                " values for " + std::to_string(header_.size()) + " columns");
  rows_.push_back(std::move(row));
}

void TimeSeries::write(const fs::path& csv) const {
  std::string out;
  for (std::size_t j = 0; j < header_.size(); ++j) {
    if (j) out += ',';
    out += header_[j];
  }
  out += '\n';
  for (const auto& row : rows_) {
    for (std::size_t j = 0; j < row.size(); ++j) {
      if (j) out += ',';
      append_number(out, row[j]);
    }
    out += '\n';
  }
  write_text_atomically(csv, out);
}

TimeSeries TimeSeries::load(const fs::path& csv) {
  const auto fail = [&](std::size_t line, const std::string& what) {
    throw std::runtime_error("TimeSeries::load " + csv.string() + ":" + std::to_string(line) +
                             ": " + what);
  };
  std::ifstream in(csv, std::ios::binary);
  if (!in) fail(0, "cannot open");

  std::string line;
  std::size_t line_no = 1;
  if (!std::getline(in, line)) fail(line_no, "empty file, no header");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> header = split(line);
  if (std::any_of(header.begin(), header.end(),
                  [](const std::string& name) { return name.find('"') != std::string::npos; }))
    fail(line_no, "quoted header cells are not supported");
  TimeSeries series(std::move(header));

  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = split(line);
    if (cells.size() != series.header_.size())
      fail(line_no, std::to_string(cells.size()) + " cells, header has " +
                        std::to_string(series.header_.size()));
    std::vector<double> row(cells.size());
    for (std::size_t j = 0; j < cells.size(); ++j) {
      const std::string& cell = cells[j];
      const char* first = cell.data();
      const char* last = first + cell.size();
      const auto [ptr, ec] = std::from_chars(first, last, row[j]);
      if (cell.empty() || ec != std::errc() || ptr != last)
        fail(line_no, "column '" + series.header_[j] + "': not a number: '" + cell + "'");
    }
    series.rows_.push_back(std::move(row));
  }
  if (in.bad()) fail(line_no, "read error");
  return series;
}

void TimeSeries::truncate_after(double t) {
  std::erase_if(rows_, [&](const std::vector<double>& row) { return row[0] > t + 1e-12; });
}

}  // namespace sph::io
