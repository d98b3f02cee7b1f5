#include "framework/reference_data.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace sph::app {

std::vector<std::pair<double, double>> read_reference_columns(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open '" + file.string() + "'");
  std::vector<std::pair<double, double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream row(line);
    double a, b;
    char comma;
    if (!(row >> a >> comma >> b) || comma != ',')
      throw std::runtime_error("'" + file.string() + "': bad row '" + line + "'");
    rows.emplace_back(a, b);
  }
  return rows;
}

}  // namespace sph::app
