// Recursive coordinate bisection (sph/decomposition.hpp).
#include <sph/decomposition.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sph {

template <int D>
Decomposition<D>::Decomposition(int ranks) {
  if (ranks < 1) throw std::invalid_argument("Decomposition: at least one rank");
  const Real inf = std::numeric_limits<Real>::infinity();
  // Until the first bisection rank 0 holds everything: the others' regions are empty boxes.
  regions_.assign(static_cast<std::size_t>(ranks), Region{Vec<D>::Constant(inf), Vec<D>::Constant(-inf)});
  regions_[0] = Region{Vec<D>::Constant(-inf), Vec<D>::Constant(inf)};
  nodes_ = {Node{}};
}

template <int D>
int Decomposition<D>::owner(const Vec<D>& x) const {
  int k = 0;
  while (nodes_[static_cast<std::size_t>(k)].axis >= 0) {
    const Node& n = nodes_[static_cast<std::size_t>(k)];
    k = x[n.axis] < n.cut ? n.low : n.high;
  }
  return nodes_[static_cast<std::size_t>(k)].rank;
}

template <int D>
bool Decomposition<D>::near(int r, const Vec<D>& x, Real width) const {
  const Region& g = regions_[static_cast<std::size_t>(r)];
  for (int d = 0; d < D; ++d)
    if (x[d] < g.lo[d] - width || x[d] > g.hi[d] + width) return false;
  return true;
}

template <int D>
void Decomposition<D>::bisect(std::span<const Vec<D>> x, std::span<const double> w, Collective& ranks, int bins) {
  if (x.size() != w.size()) throw std::invalid_argument("Decomposition::bisect: one weight per position");
  if (ranks.size() != this->ranks()) throw std::invalid_argument("Decomposition::bisect: another number of ranks");
  std::vector<std::size_t> all(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) all[i] = i;
  const Real inf = std::numeric_limits<Real>::infinity();
  nodes_.clear();
  split(all, 0, this->ranks(), Region{Vec<D>::Constant(-inf), Vec<D>::Constant(inf)}, x, w, ranks, bins);
}

template <int D>
int Decomposition<D>::split(std::vector<std::size_t>& subset, int first_rank, int count, Region box,
                            std::span<const Vec<D>> x, std::span<const double> w, Collective& ranks, int bins) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  if (count == 1) {
    nodes_[static_cast<std::size_t>(index)].rank = first_rank;
    regions_[static_cast<std::size_t>(first_rank)] = box;
    return index;
  }
  // The extent of every rank's particles in this box: max of -lo and of hi.
  std::vector<double> extent(2 * D, -std::numeric_limits<double>::infinity());
  for (std::size_t i : subset)
    for (int d = 0; d < D; ++d) {
      extent[static_cast<std::size_t>(d)] = std::max(extent[static_cast<std::size_t>(d)], -double(x[i][d]));
      extent[static_cast<std::size_t>(D + d)] = std::max(extent[static_cast<std::size_t>(D + d)], double(x[i][d]));
    }
  ranks.max(extent);
  int axis = 0;
  double longest = -1;
  for (int d = 0; d < D; ++d) {
    const double length = extent[static_cast<std::size_t>(D + d)] + extent[static_cast<std::size_t>(d)];
    if (length > longest) {
      longest = length;
      axis = d;
    }
  }
  const int low_count = count / 2;
  double cut = 0;
  if (!(longest >= 0)) {
    // No particle in this box: any plane, inside the box where it is finite.
    const double lo = box.lo[axis], hi = box.hi[axis];
    cut = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : std::isfinite(lo) ? lo : std::isfinite(hi) ? hi : 0;
  } else {
    const double lo = -extent[static_cast<std::size_t>(axis)], hi = extent[static_cast<std::size_t>(D + axis)];
    const double width = std::max(hi - lo, 1e-300) / bins;
    std::vector<double> histogram(static_cast<std::size_t>(bins), 0.0);
    for (std::size_t i : subset) {
      const auto b = std::clamp(static_cast<long>((double(x[i][axis]) - lo) / width), 0L, long(bins) - 1);
      histogram[static_cast<std::size_t>(b)] += w[i];
    }
    ranks.sum(histogram);
    double total = 0;
    for (double h : histogram) total += h;
    // The plane where the work below is the low half's share, interpolated within its bin.
    const double target = total * low_count / count;
    double below = 0;
    cut = hi;
    for (int b = 0; b < bins; ++b) {
      const double h = histogram[static_cast<std::size_t>(b)];
      if (below + h >= target && h > 0) {
        cut = lo + (b + (target - below) / h) * width;
        break;
      }
      below += h;
    }
  }
  Node& node = nodes_[static_cast<std::size_t>(index)];
  node.axis = axis;
  node.cut = Real(cut);
  std::vector<std::size_t> low, high;
  for (std::size_t i : subset) (x[i][axis] < node.cut ? low : high).push_back(i);
  subset.clear();
  subset.shrink_to_fit();
  Region low_box = box, high_box = box;
  low_box.hi[axis] = Real(cut);
  high_box.lo[axis] = Real(cut);
  const int lo_node = split(low, first_rank, low_count, low_box, x, w, ranks, bins);
  const int hi_node = split(high, first_rank + low_count, count - low_count, high_box, x, w, ranks, bins);
  nodes_[static_cast<std::size_t>(index)].low = lo_node;
  nodes_[static_cast<std::size_t>(index)].high = hi_node;
  return index;
}

template <int D>
double Decomposition<D>::imbalance(std::span<const double> w, Collective& ranks) {
  double mine = 0;
  for (double v : w) mine += v;
  std::vector<double> most = {mine}, total = {mine};
  ranks.max(most);
  ranks.sum(total);
  const double mean = total[0] / ranks.size();
  return mean > 0 ? most[0] / mean : 1.0;
}

template class Decomposition<2>;
template class Decomposition<3>;

}  // namespace sph
