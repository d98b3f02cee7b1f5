#include <sph/particles.hpp>

#include <algorithm>
#include <cassert>

namespace sph {

std::string_view kind_name(Kind k) {
  switch (k) {
    case Kind::fluid: return "fluid";
    case Kind::repulsive: return "repulsive";
    case Kind::ghost: return "ghost";
    case Kind::dynamic: return "dynamic";
  }
  return "unknown";
}

template <int D>
std::size_t ParticleSet<D>::add(const Vec<D>& pos, const Vec<D>& vel, Real density, Real mass,
                                Kind k, std::int32_t owner, const Vec<D>& wall_normal) {
  x.push_back(pos);
  v.push_back(vel);
  rho.push_back(density);
  p.push_back(0);
  m.push_back(mass);
  kind.push_back(k);
  body.push_back(owner);
  id.push_back(static_cast<std::uint32_t>(id.size()));
  normal.push_back(wall_normal);
  normal_body.push_back(wall_normal);
  x_body.push_back(pos);
  v_wall.push_back(k == Kind::fluid ? Vec<D>::Zero() : vel);
  return x.size() - 1;
}

namespace {
template <class T>
void apply_order(std::vector<T>& a, const std::vector<std::uint32_t>& order, std::vector<T>& scratch) {
  scratch.resize(order.size());
  const std::size_t n = order.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) scratch[i] = a[order[i]];
  a.swap(scratch);
}
}  // namespace

template <int D>
void ParticleSet<D>::permute(const std::vector<std::uint32_t>& order) {
  assert(order.size() == size());
  std::vector<Vec<D>> sv;
  std::vector<Real> sr;
  apply_order(x, order, sv);
  apply_order(v, order, sv);
  apply_order(normal, order, sv);
  apply_order(normal_body, order, sv);
  apply_order(x_body, order, sv);
  apply_order(v_wall, order, sv);
  apply_order(rho, order, sr);
  apply_order(p, order, sr);
  apply_order(m, order, sr);
  std::vector<Kind> sk;
  apply_order(kind, order, sk);
  std::vector<std::int32_t> sb;
  apply_order(body, order, sb);
  std::vector<std::uint32_t> si;
  apply_order(id, order, si);
}

template <int D>
std::size_t ParticleSet<D>::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

template struct ParticleSet<2>;
template struct ParticleSet<3>;

}  // namespace sph
