#pragma once
// The peak of a probe's centred running mean, which a one-sample water-hammer spike does not
// dominate (the obstacle and 3D dam-break tests read their impacts with it).
#include <sph/io/time_series.hpp>

#include <utility>

namespace sph::test {

/// Peak of the centred running mean over `window` seconds of column `col`, and its time.
inline std::pair<double, double> mean_peak(const io::TimeSeries& s, std::size_t col, double window) {
  const auto& r = s.rows();
  double best = -1e300, at = 0, sum = 0;
  std::size_t lo = 0, hi = 0;
  for (const auto& row : r) {
    const double t = row[0];
    while (hi < r.size() && r[hi][0] <= t + window / 2) sum += r[hi++][col];
    while (r[lo][0] < t - window / 2) sum -= r[lo++][col];
    const double m = sum / double(hi - lo);
    if (m > best) {
      best = m;
      at = t;
    }
  }
  return {best, at};
}

}  // namespace sph::test
